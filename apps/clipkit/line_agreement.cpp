#include "line_agreement.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "cases.hpp"
#include "cli.hpp"
#include "clipkit/clip/line_clip.hpp"
#include "clipkit/testing/contracts.hpp"

namespace clipkit::cli {
namespace {

constexpr std::size_t kMaxExamples = 3;

template <Kernel K>
std::optional<typename K::FT> convert(const K& k, const Rational& v) {
  try {
    return k.read(v);
  } catch (const InvalidInput&) {
    return std::nullopt;
  }
}

// Records one case's verdict in `row`. The verdict comes from
// clipkit::testing's contract checkers, the same ones the property tests and
// the fuzzer apply, so the report and the tests cannot disagree on the contract.
void record(AgreementRow& row, const std::optional<std::string>& bad, testing::Violation kind,
            const std::string& reproducer) {
  ++row.checked;
  if (!bad) return;
  switch (kind) {
    case testing::Violation::status:
      ++row.status_mismatches;
      break;
    case testing::Violation::parameter:
      ++row.param_mismatches;
      break;
    default:
      ++row.endpoint_mismatches;
      break;
  }
  if (row.examples.size() < kMaxExamples) row.examples.push_back(*bad + ": " + reproducer);
}

// Where the worst construction error in ulps is accumulated: a kernel whose
// constructions carry an error bound (float); none for correctly rounded ones.
template <Kernel K>
double* ulps_of(AgreementRow& row) {
  return K::kNearestConstructions ? nullptr : &row.max_ulps;
}

template <Kernel K>
void check_rect(const K& k, const RectCase& c, LineAlgorithm alg, AgreementRow& row) {
  using FT = typename K::FT;
  const Rational* in[8] = {&c.window.xmin, &c.window.ymin, &c.window.xmax, &c.window.ymax,
                           &c.segment.a.x, &c.segment.a.y, &c.segment.b.x, &c.segment.b.y};
  std::vector<FT> v;
  for (const Rational* x : in) {
    auto o = convert(k, *x);
    if (!o) {
      ++row.skipped;
      return;
    }
    v.push_back(*o);
  }
  const Box2<FT> w{v[0], v[1], v[2], v[3]};
  if (K::compare(w.xmin, w.xmax) >= 0 || K::compare(w.ymin, w.ymax) >= 0) {
    ++row.skipped;  // the window collapsed on the fixed grid
    return;
  }
  const Segment2<FT> s{{v[4], v[5]}, {v[6], v[7]}};
  testing::Violation kind{};
  const auto bad =
      testing::check_rect_clip<K>(s, w, clip<FT, K>(s, w, alg), ulps_of<K>(row), &kind);
  auto f = [&](int i) {
    return io::format(k, v[static_cast<std::size_t>(i)], io::NumberStyle::exact);
  };
  const std::string repro = "echo 'LINESTRING(" + f(4) + " " + f(5) + ", " + f(6) + " " + f(7) +
                            ")' | clipkit clip " + io::kernel_flags(k) + " --algorithm " +
                            std::string(to_string(alg)) + " --window " + f(0) + "," + f(1) + "," +
                            f(2) + "," + f(3);
  record(row, bad, kind, repro);
}

template <Kernel K>
void check_convex(const K& k, const ConvexCase& c, AgreementRow& row) {
  using FT = typename K::FT;
  std::vector<typename K::Point> ring;
  std::vector<FT> v;  // all coordinates: segment first, then the ring
  for (const Rational* x : {&c.segment.a.x, &c.segment.a.y, &c.segment.b.x, &c.segment.b.y}) {
    auto o = convert(k, *x);
    if (!o) {
      ++row.skipped;
      return;
    }
    v.push_back(*o);
  }
  for (const auto& p : c.window) {
    auto x = convert(k, p.x), y = convert(k, p.y);
    if (!x || !y) {
      ++row.skipped;
      return;
    }
    ring.push_back({*x, *y});
    v.push_back(*x);
    v.push_back(*y);
  }
  std::optional<ConvexWindow<K>> w;
  try {
    w = ConvexWindow<K>::make(ring);
  } catch (const InvalidInput&) {
    ++row.skipped;  // rounding to the grid made it degenerate or reflex
    return;
  }
  const Segment2<FT> s{{v[0], v[1]}, {v[2], v[3]}};
  testing::Violation kind{};
  const auto bad = testing::check_convex_clip<K>(s, *w, clip<FT, K>(s, *w), ulps_of<K>(row), &kind);
  auto f = [&](const FT& x) { return io::format(k, x, io::NumberStyle::exact); };
  std::string poly = "POLYGON((";
  std::vector<typename K::Point> closed = ring;
  if (!(closed.front() == closed.back())) closed.push_back(closed.front());
  for (std::size_t i = 0; i < closed.size(); ++i)
    poly += (i ? ", " : "") + f(closed[i].x) + " " + f(closed[i].y);
  poly += "))";
  const std::string repro = "echo 'LINESTRING(" + f(v[0]) + " " + f(v[1]) + ", " + f(v[2]) + " " +
                            f(v[3]) + ")' | clipkit clip " + io::kernel_flags(k) + " --window '" +
                            poly + "'";
  record(row, bad, kind, repro);
}

template <Kernel K>
void check_homogeneous(const K& k, const HomogeneousCase& c, AgreementRow& row) {
  using FT = typename K::FT;
  std::vector<FT> v;
  for (const auto* p : {&c.segment.a, &c.segment.b})
    for (int i = 0; i < 4; ++i) {
      auto o = convert(k, (*p)[i]);
      if (!o) {
        ++row.skipped;
        return;
      }
      v.push_back(*o);
    }
  const HSegment<FT> s{{v[0], v[1], v[2], v[3]}, {v[4], v[5], v[6], v[7]}};
  std::optional<HClipResult<K>> r;
  try {
    r = clip<FT, K>(s);
  } catch (const InvalidInput&) {
    ++row.skipped;  // an endpoint rounded to (0, 0, 0, 0)
    return;
  }
  testing::Violation kind{};
  const auto bad = testing::check_hclip<K>(s, *r, ulps_of<K>(row), &kind);
  std::string repro = "echo '";
  for (std::size_t i = 0; i < v.size(); ++i)
    repro += (i ? " " : "") + io::format(k, v[i], io::NumberStyle::exact);
  repro += "' | clipkit clip-homogeneous " + io::kernel_flags(k);
  record(row, bad, kind, repro);
}

template <Kernel K>
AgreementRow make_row(std::string check, std::string algorithm) {
  AgreementRow row;
  row.check = std::move(check);
  row.kernel = std::string(K::name);
  row.algorithm = std::move(algorithm);
  row.param_mismatches = 0;
  if (ulps_of<K>(row)) row.max_ulps = 0;
  return row;
}

constexpr KernelId kKernels[] = {KernelId::float_kernel, KernelId::fixed_kernel,
                                 KernelId::exact_kernel};

}  // namespace

std::vector<AgreementRow> line_agreement(const DemoOptions& opt) {
  const long n = opt.cases;
  const int F = opt.frac_bits;
  // One seed-derived stream per family, replayed from the start for every
  // kernel and algorithm: all rows see the same cases, and nothing is stored.
  const std::uint64_t rect_seed = opt.seed * 0x9E3779B97F4A7C15ull + 1;
  const std::uint64_t convex_seed = opt.seed * 0x9E3779B97F4A7C15ull + 2;
  const std::uint64_t h_seed = opt.seed * 0x9E3779B97F4A7C15ull + 3;

  std::vector<AgreementRow> rows;
  for (const LineAlgorithm alg :
       {LineAlgorithm::cohen_sutherland, LineAlgorithm::liang_barsky, LineAlgorithm::cyrus_beck})
    for (const KernelId id : kKernels)
      with_kernel(id, F, [&]<Kernel K>(const K& k) {
        AgreementRow row = make_row<K>("segment / rectangle", std::string(to_string(alg)));
        CaseRng rng(rect_seed);
        for (long i = 0; i < n; ++i) check_rect(k, random_rect_case(rng), alg, row);
        rows.push_back(std::move(row));
      });
  for (const KernelId id : kKernels)
    with_kernel(id, F, [&]<Kernel K>(const K& k) {
      AgreementRow row = make_row<K>("segment / convex polygon", "cyrus-beck");
      CaseRng rng(convex_seed);
      for (long i = 0; i < n; ++i) check_convex(k, random_convex_case(rng), row);
      rows.push_back(std::move(row));
    });
  for (const KernelId id : kKernels)
    with_kernel(id, F, [&]<Kernel K>(const K& k) {
      AgreementRow row = make_row<K>("homogeneous segment / clip volume", "clip_homogeneous");
      CaseRng rng(h_seed);
      for (long i = 0; i < n; ++i) check_homogeneous(k, random_homogeneous_case(rng), row);
      rows.push_back(std::move(row));
    });
  return rows;
}

}  // namespace clipkit::cli
