#include "polygon_agreement.hpp"

#include <array>
#include <string>

#include "cases.hpp"
#include "cli.hpp"
#include "clipkit/clip/polygon_clip.hpp"
#include "clipkit/testing/hull.hpp"
#include "clipkit/testing/polygon_contracts.hpp"

namespace clipkit::cli {
namespace {

constexpr std::size_t kMaxExamples = 3;

struct PolygonCase {
  Box2<Rational> box;
  std::vector<Point2<Rational>> convex;  // counter-clockwise, strictly convex
  MultiPolygon<Rational> input;
};

// Sixteen directions in counter-clockwise order: a star-shaped polygon picks
// some of them, with an integer radius each, around a centre.
constexpr std::array<std::array<int, 2>, 16> kDirs = {{{2, 0},
                                                       {2, 1},
                                                       {1, 1},
                                                       {1, 2},
                                                       {0, 2},
                                                       {-1, 2},
                                                       {-1, 1},
                                                       {-2, 1},
                                                       {-2, 0},
                                                       {-2, -1},
                                                       {-1, -1},
                                                       {-1, -2},
                                                       {0, -2},
                                                       {1, -2},
                                                       {1, -1},
                                                       {2, -1}}};

Ring<Rational> star(CaseRng& rng, long cx, long cy, long rmin, long rmax) {
  Ring<Rational> r;
  for (std::size_t d = 0; d < kDirs.size(); ++d) {
    if (!rng.percent(45)) continue;
    const long k = rng.uniform(rmin, rmax);
    r.push_back({Rational(cx + k * kDirs[d][0]), Rational(cy + k * kDirs[d][1])});
  }
  if (r.size() < 3) {  // at least a triangle
    r = {{Rational(cx + 2 * rmin), Rational(cy)},
         {Rational(cx - rmin), Rational(cy + 2 * rmin)},
         {Rational(cx - rmin), Rational(cy - 2 * rmin)}};
  }
  return r;
}

PolygonCase random_polygon_case(CaseRng& rng) {
  PolygonCase c;
  const long x0 = rng.uniform(-6, 2), y0 = rng.uniform(-6, 2);
  c.box = {Rational(x0), Rational(y0), Rational(x0 + rng.uniform(1, 10)),
           Rational(y0 + rng.uniform(1, 10))};
  std::vector<Point2<Rational>> pts;
  const long nw = rng.uniform(3, 7);
  for (long i = 0; i < nw; ++i)
    pts.push_back({Rational(rng.uniform(-8, 8)), Rational(rng.uniform(-8, 8))});
  c.convex = testing::convex_hull<ExactKernel>(pts);
  if (c.convex.size() < 3)
    c.convex = {
        {Rational(-4), Rational(-4)}, {Rational(5), Rational(-3)}, {Rational(0), Rational(6)}};
  const long members = rng.percent(20) ? 2 : 1;
  for (long m = 0; m < members; ++m) {
    const long cx = rng.uniform(-6, 6) + 12 * m, cy = rng.uniform(-6, 6);
    const bool hole = rng.percent(30);
    Ring<Rational> outer = star(rng, cx, cy, hole ? 2 : 1, 5);
    // Degeneracies: a repeated vertex, a vertex snapped onto a window edge,
    // the other orientation.
    if (rng.percent(15)) outer.insert(outer.begin() + 1, outer[1]);
    if (rng.percent(25)) outer[0].x = rng.percent(50) ? c.box.xmin : c.box.xmax;
    if (rng.percent(25)) outer[outer.size() - 1].y = rng.percent(50) ? c.box.ymin : c.box.ymax;
    if (rng.percent(30)) std::reverse(outer.begin(), outer.end());
    std::vector<Ring<Rational>> holes;
    if (hole)
      holes.push_back({{Rational(cx + 1), Rational(cy)},
                       {Rational(cx - 1), Rational(cy - 1)},
                       {Rational(cx), Rational(cy + 1)}});
    c.input.emplace_back(std::move(outer), std::move(holes));
  }
  return c;
}

// "(x y, ..., x y)", closed.
std::string ring_wkt(const Ring<Rational>& ring) {
  std::string s = "(";
  for (std::size_t i = 0; i <= ring.size(); ++i)
    s += (i ? ", " : "") + to_string(ring[i % ring.size()].x) + " " +
         to_string(ring[i % ring.size()].y);
  return s + ")";
}

std::string wkt_of(const MultiPolygon<Rational>& mp) {
  std::string s;
  for (const auto& p : mp) {
    s += s.empty() ? "(" : ", (";
    for (std::size_t r = 0; r < p.num_rings(); ++r) s += (r ? ", " : "") + ring_wkt(p.ring(r));
    s += ")";
  }
  return "MULTIPOLYGON(" + s + ")";
}

}  // namespace

std::vector<AgreementRow> polygon_agreement(const DemoOptions& opt) {
  const int F = opt.frac_bits;
  // rows: [window: box, convex][mode: split, raw][kernel]
  std::vector<AgreementRow> rows;
  const char* windows[] = {"polygon / rectangle", "polygon / convex window"};
  const PolygonClipMode modes[] = {PolygonClipMode::split, PolygonClipMode::raw};
  const KernelId kernels[] = {KernelId::float_kernel, KernelId::fixed_kernel,
                              KernelId::exact_kernel};
  for (const char* w : windows)
    for (const auto m : modes)
      for (const auto k : kernels) {
        AgreementRow row;
        row.check = std::string(w) + " (" + std::string(to_string(m)) + ")";
        row.kernel = kernel_label(k, F);
        row.algorithm = "sutherland-hodgman";
        rows.push_back(row);
      }
  CaseRng rng(opt.seed ^ 0x706f6c79676f6eULL);
  for (long i = 0; i < opt.cases; ++i) {
    const PolygonCase c = random_polygon_case(rng);
    std::size_t idx = 0;
    for (int w = 0; w < 2; ++w)
      for (const auto m : modes)
        for (const auto k : kernels) {
          AgreementRow& row = rows[idx++];
          with_kernel(k, F, [&]<Kernel K>(const K& kv) {
            using FT = typename K::FT;
            const MultiPolygon<FT> in = io::to_kernel(kv, c.input);
            const PolygonClipOptions o{.mode = m};
            std::optional<std::string> bad;
            std::string window_arg;
            if (w == 0) {
              const Box2<FT> b = io::to_kernel(kv, c.box);
              bad = testing::check_polygon_clip<K>(in, b, clip<FT, K>(in, b, o), m);
              window_arg = to_string(c.box.xmin) + "," + to_string(c.box.ymin) + "," +
                           to_string(c.box.xmax) + "," + to_string(c.box.ymax);
            } else {
              const ConvexWindow<K> cw = ConvexWindow<K>::make(io::to_kernel(kv, c.convex));
              bad = testing::check_polygon_clip<K>(in, cw, clip<FT, K>(in, cw, o), m);
              window_arg = "'POLYGON(" + ring_wkt(c.convex) + ")'";
            }
            ++row.checked;
            if (!bad) return;
            ++row.endpoint_mismatches;
            if (row.examples.size() < kMaxExamples) {
              std::string flags = io::kernel_flags(kv);
              if (m == PolygonClipMode::raw) flags += " --raw";
              row.examples.push_back(*bad + ": echo '" + wkt_of(c.input) +
                                     "' | clipkit clip --window " + window_arg + " " + flags);
            }
          });
        }
  }
  return rows;
}

}  // namespace clipkit::cli
