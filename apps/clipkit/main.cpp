// clipkit <verb> [options]: the command-line front end of the library.
//
// Output contract: a verb builds its whole stdout in memory; main writes it
// only if the verb succeeded. Errors go to stderr as
//   clipkit: error: <where>: <what>
// with exit status 2, and then stdout stays empty.
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "cli.hpp"
#include "clipkit/core/error.hpp"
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
  throw CliError{"usage", "unknown verb '" + verb + "' (see 'clipkit --help')"};
}

int fail(const std::string& where, const std::string& what) {
  std::fprintf(stderr, "clipkit: error: %s: %s\n", where.c_str(), what.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  int status = 0;
  try {
    status = dispatch(std::vector<std::string>(argv + 1, argv + argc), out);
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
