// clipkit demo --out DIR: the report.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "cli.hpp"
#include "clipkit/core/error.hpp"
#include "commands.hpp"
#include "report.hpp"

namespace clipkit::cli {
namespace {

constexpr const char* kDemoHelp =
    R"(usage: clipkit demo --out DIR [--cases N] [--seed S] [--frac-bits F]

Writes DIR/index.html (creating DIR and its parents if needed): a
self-contained report (inline CSS and SVG) that walks the pipeline of the
seed chapter with figures computed in all three kernels, and a table of how
each kernel and algorithm agreed with the exact CGAL oracle on N random,
degenerate-biased cases per family. Chapters: 1. Line clipping, 2. Polygon
clipping, 3. Tessellation (triangles and convex pieces under each fill rule),
4. Boolean operations (the seed's shadow example, every operation under
every fill rule, the kernels against the oracle), 5. Bitmaps (the seed's
program; also writes DIR/bitmap-0.png, bitmap-1.png and bitmap-2.png),
6. Rasterization (DDA and Bresenham, fill rules, the tie rule, a triangle
mesh, agreement with the coverage oracle), 7. The 3D pipeline and
hidden-surface removal.

options:
  --out DIR      output directory (required)
  --cases N      random cases per checked family, 1..10000000 (default 2000)
  --seed S       generator seed, an unsigned integer (default 1); the same
                 seed gives the same cases and the same page
  --frac-bits F  fractional bits of the fixed kernel's grid, 0..24 (default 8);
                 every kernel is always shown, so there is no --kernel here
  -h, --help     this text

Prints one summary line (the path written, cases, mismatches) to stdout.
Disagreements are listed in the report and on stderr, each with a command
that reproduces it.

exit status: 0 every kernel agreed with the oracle; 1 at least one
disagreement (the report is still written); 2 bad usage or a file error.
)";

using Chapter = void (*)(Report&, const DemoOptions&);
constexpr Chapter kChapters[] = {
    chapter_line_clipping, chapter_polygon_clipping, chapter_tessellation, chapter_boolean,
    chapter_bitmaps,       chapter_rasterization,    chapter_pipeline};

void write_file(const std::filesystem::path& path, const std::string& text) {
  // Write a sibling temporary and rename it over the target: never half-written.
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw CliError{tmp.string(), "cannot open for writing"};
    f.write(text.data(), static_cast<std::streamsize>(text.size()));
    f.close();
    if (!f) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw CliError{tmp.string(), "write failed"};
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw CliError{path.string(), "cannot write: " + ec.message()};
  }
}

}  // namespace

int run_demo(const std::vector<std::string>& args, std::string& out) {
  const ParsedArgs a = parse_args(
      "demo", args, {{"out", true}, {"cases", true}, {"seed", true}, {"frac-bits", true}});
  if (a.help) {
    out = kDemoHelp;
    return 0;
  }
  if (!a.positional.empty())
    throw CliError{"demo", "unexpected argument '" + excerpt(a.positional.front()) +
                               "' (see 'clipkit demo --help')"};
  if (!a.has("out")) throw CliError{"demo", "--out DIR is required (see 'clipkit demo --help')"};
  DemoOptions opt;
  opt.out_dir = a.get("out", "");
  if (opt.out_dir.empty()) throw CliError{"--out", "empty directory name"};
  if (a.has("frac-bits")) opt.frac_bits = parse_frac_bits(a.get("frac-bits", ""));
  if (a.has("cases")) opt.cases = parse_count("--cases", a.get("cases", ""), 1, 10000000);
  if (a.has("seed")) {
    const std::string s = a.get("seed", "");
    unsigned long long v = 0;
    std::size_t used = 0;
    bool ok = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
    if (ok) {
      try {
        v = std::stoull(s, &used);
      } catch (const std::exception&) {
        ok = false;
      }
    }
    if (!ok || used != s.size())
      throw CliError{"--seed", "expected an unsigned 64-bit integer, got '" + excerpt(s) + "'"};
    opt.seed = v;
  }
  const std::filesystem::path dir(opt.out_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw CliError{opt.out_dir, "cannot create directory" + (ec ? ": " + ec.message() : "")};

  Report report;
  for (const Chapter chapter : kChapters) chapter(report, opt);
  const std::filesystem::path index = dir / "index.html";
  write_file(index, report.page(opt));

  long rows_bad = 0;
  for (const auto& row : report.agreement()) {
    const long bad = row.mismatches() + (row.max_ulps > 4 ? 1 : 0);
    if (bad == 0) continue;
    ++rows_bad;
    std::fprintf(stderr, "clipkit: demo: %s, %s, %s: %ld disagreements\n", row.check.c_str(),
                 row.kernel.c_str(), row.algorithm.c_str(), bad);
    for (const auto& e : row.examples) std::fprintf(stderr, "clipkit: demo:   %s\n", e.c_str());
  }
  const long mismatches = report.total_mismatches();
  out = "wrote " + index.string() + ": " + std::to_string(std::size(kChapters)) + " chapter" +
        (std::size(kChapters) == 1 ? "" : "s") + ", " + std::to_string(opt.cases) + " cases x " +
        std::to_string(report.agreement().size()) + " checks (" +
        std::to_string(report.total_checked()) + " compared), " + std::to_string(mismatches) +
        " mismatches\n";
  return mismatches == 0 ? 0 : 1;
}

}  // namespace clipkit::cli
