// clipkit <verb> [options]: the command-line front end of the library.
//
// Output contract: a verb builds its whole stdout in memory; main writes it
// only if the verb succeeded. Errors go to stderr as
//   clipkit: error: <where>: <what>
// with exit status 2, and then stdout stays empty.
#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "cli.hpp"
#include "clipkit/core/error.hpp"
#include "clipkit/core/gmp_memory.hpp"
#include "commands.hpp"

#ifndef CLIPKIT_VERSION
#define CLIPKIT_VERSION "unknown"
#endif

namespace {

constexpr const char* kHelp = R"(usage: clipkit <verb> [options]

Robust clipping and rasterization in three number kernels (float, fixed,
exact). Geometry is read and written as WKT, one geometry per line; numbers
are exact decimals or p/q rationals.

verbs:
  clip               clip WKT line segments against a box or convex polygon
  clip-homogeneous   clip segments in homogeneous clip coordinates (x y z w)
  raster             fill polygons and draw lines into an image (PNG, netpbm)
  render             shade and render an OBJ mesh or the built-in 3D scene
  tessellate         triangulate polygons under a fill rule (or convex pieces)
  boolean            intersection, union, difference, xor of polygon sets
  demo               write an HTML report with figures and an oracle check

Run 'clipkit <verb> --help' for the options of a verb.

options:
  -h, --help         this text
  --version          print the version

exit status: 0 ok, 1 'demo' found a disagreement with the exact oracle,
2 bad input or usage (an error message on stderr, nothing on stdout).
)";

int dispatch(const std::vector<std::string>& argv, std::string& out) {
  using namespace clipkit::cli;
  if (argv.empty()) throw CliError{"usage", "missing verb (see 'clipkit --help')"};
  const std::string& verb = argv.front();
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (verb == "--help" || verb == "-h" || verb == "help") {
    out = kHelp;
    return 0;
  }
  if (verb == "--version") {
    out = std::string("clipkit ") + CLIPKIT_VERSION + "\n";
    return 0;
  }
  if (verb == "clip") return run_clip(rest, out);
  if (verb == "clip-homogeneous") return run_clip_homogeneous(rest, out);
  if (verb == "raster") return run_raster(rest, out);
  if (verb == "render") return run_render(rest, out);
  if (verb == "tessellate") return run_tessellate(rest, out);
  if (verb == "boolean") return run_boolean(rest, out);
  if (verb == "demo") {
#ifdef CLIPKIT_HAVE_ORACLE
    return run_demo(rest, out);
#else
    throw CliError{"demo", "this clipkit was built without the oracle (CLIPKIT_BUILD_ORACLE=OFF)"};
#endif
  }
  throw CliError{"usage", "unknown verb '" + clipkit::excerpt(verb) + "' (see 'clipkit --help')"};
}

// The message as one printable line: a control byte that reached it (a NUL
// would cut printf's %s short, a newline would start another line) is
// written as \xNN. Input quoted in messages is escaped already (excerpt).
std::string printable(const std::string& s) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += ch;
    }
  }
  return out;
}

// GMP's last resort (core/gmp_memory.hpp): GMP needed more memory after a
// failure than the emergency reserve holds. Nothing has been written to
// stdout (main writes it only after the command), so report as for any
// out of memory and exit.
void gmp_out_of_memory(std::size_t /*request*/) noexcept {
  static constexpr char kMsg[] = "clipkit: error: memory: out of memory\n";
  const ssize_t ignored = ::write(2, kMsg, sizeof kMsg - 1);
  (void)ignored;
  ::_exit(2);
}

int fail(const std::string& where, const std::string& what) {
  const std::string line = "clipkit: error: " + printable(where) + ": " + printable(what) + "\n";
  std::fwrite(line.data(), 1, line.size(), stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  clipkit::gmp_memory::set_last_resort(&gmp_out_of_memory);
  std::string out;
  int status = 0;
  try {
    status = dispatch(std::vector<std::string>(argv + 1, argv + argc), out);
    // GMP reports running out of memory through this flag (its allocation
    // functions cannot fail): nothing is written after such a failure.
    clipkit::gmp_memory::check();
  } catch (const clipkit::cli::CliError& e) {
    return fail(e.where, e.what);
  } catch (const clipkit::InvalidInput& e) {
    return fail("input", e.what());
  } catch (const std::bad_alloc&) {
    return fail("memory", "out of memory");
  } catch (const std::exception& e) {
    return fail("internal", e.what());
  }
  if (!out.empty() && std::fwrite(out.data(), 1, out.size(), stdout) != out.size())
    return fail("stdout", "write failed");
  if (std::fflush(stdout) != 0) return fail("stdout", "write failed");
  return status;
}
