#include "line_agreement.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "cases.hpp"
#include "cli.hpp"
#include "clipkit/clip/line_clip.hpp"
#include "clipkit/oracle/line_oracle.hpp"

namespace clipkit::cli {
namespace {

constexpr std::size_t kMaxExamples = 3;
constexpr double kMaxUlps = 4;

template <Kernel K>
std::optional<typename K::FT> convert(const Rational& v, int F) {
  try {
    return K::from_rational(v, F);
  } catch (const InvalidInput&) {
    return std::nullopt;
  }
}

ClipStatus oracle_status(bool empty, const Rational& t0, const Rational& t1) {
  if (empty) return ClipStatus::rejected;
  return (t0 == 0 && t1 == 1) ? ClipStatus::accepted : ClipStatus::clipped;
}

// An oracle value (in kernel units) in the units the CLI prints.
template <Kernel K>
std::string show_units(const Rational& u, int F) {
  if constexpr (std::is_same_v<K, FixedKernel>) {
    Rational v(u.get_num(), mpz_class(u.get_den() << F));
    v.canonicalize();
    return to_string(v);
  } else {
    (void)F;
    return to_string(u);
  }
}

template <Kernel K>
std::string show_kernel(const std::vector<typename K::FT>& v, int F) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s += ' ';
    s += format_coord<K>(v[i], F, io::NumberStyle::exact);
  }
  return s;
}

template <Kernel K>
std::string show_oracle(const std::vector<Rational>& v, int F) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s += ' ';
    s += show_units<K>(v[i], F);
  }
  return s;
}

// What the kernel returned and what the oracle says, flattened.
template <Kernel K>
struct Outcome {
  ClipStatus status;
  std::vector<typename K::FT> coords;
  typename K::Param t0, t1;
};
struct OracleOutcome {
  ClipStatus status;
  std::vector<Rational> coords;  // in kernel units
  Rational t0, t1;
};

// Compares one case and records any disagreement in `row`. M: the float
// kernel's magnitude scale (max |input coordinate|).
template <Kernel K>
void compare(AgreementRow& row, int F, double M, const Outcome<K>& got, const OracleOutcome& want,
             const std::string& reproducer) {
  ++row.checked;
  std::string problem;
  if (got.status != want.status) {
    ++row.status_mismatches;
    problem = "status";
  } else if (got.status != ClipStatus::rejected) {
    bool endpoints_ok = true;
    for (std::size_t i = 0; i < got.coords.size(); ++i) {
      const auto& g = got.coords[i];
      const Rational& w = want.coords[i];
      if constexpr (std::is_same_v<K, ExactKernel>) {
        endpoints_ok &= g == w;
      } else if constexpr (std::is_same_v<K, FixedKernel>) {
        endpoints_ok &= mpz_class(static_cast<long>(g)) == round_to_grid_mpz(w, 0);
      } else {
        Rational err = abs(Rational(rational_from_double(g) - w));
        const int e = std::ilogb(M) - 52;  // ulp(M) = 2^e
        if (e >= 0)
          mpq_div_2exp(err.get_mpq_t(), err.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
        else
          mpq_mul_2exp(err.get_mpq_t(), err.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
        const double ulps = err.get_d();
        row.max_ulps = std::max(row.max_ulps, ulps);
        endpoints_ok &= ulps <= kMaxUlps;
      }
    }
    if (!endpoints_ok) {
      ++row.endpoint_mismatches;
      problem = "endpoint";
    }
    if constexpr (std::is_same_v<K, ExactKernel>) {
      if (got.t0 != want.t0 || got.t1 != want.t1) {
        ++row.param_mismatches;
        if (problem.empty()) problem = "parameter";
      }
    }
  }
  if (problem.empty() || row.examples.size() >= kMaxExamples) return;
  std::string e =
      problem + " mismatch: " + reproducer + "  ->  clipkit: " + std::string(to_string(got.status));
  if (got.status != ClipStatus::rejected) {
    e += " [" + show_kernel<K>(got.coords, F) + "] t = [" +
         format_param<K>(got.t0, io::NumberStyle::exact) + ", " +
         format_param<K>(got.t1, io::NumberStyle::exact) + "]";
  }
  e += "; oracle: " + std::string(to_string(want.status));
  if (want.status != ClipStatus::rejected)
    e += " [" + show_oracle<K>(want.coords, F) + "] t = [" + to_string(want.t0) + ", " +
         to_string(want.t1) + "]";
  row.examples.push_back(std::move(e));
}

template <Kernel K>
std::string kernel_flags(int F) {
  std::string s = "--kernel " + std::string(K::name);
  if constexpr (std::is_same_v<K, FixedKernel>) s += " --frac-bits " + std::to_string(F);
  return s;
}

template <Kernel K>
double magnitude(const std::vector<typename K::FT>& v) {
  double m = 0;
  if constexpr (std::is_same_v<K, FloatKernel>)
    for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

template <Kernel K>
OracleOutcome from_oracle(const oracle::SegmentClip& o) {
  return {oracle_status(o.empty, o.t0, o.t1), {o.a.x, o.a.y, o.b.x, o.b.y}, o.t0, o.t1};
}

template <Kernel K>
Outcome<K> from_result(const LineClipResult<K>& r) {
  return {r.status, {r.segment.a.x, r.segment.a.y, r.segment.b.x, r.segment.b.y}, r.t0, r.t1};
}

template <Kernel K>
void check_rect(const RectCase& c, LineAlgorithm alg, int F, AgreementRow& row) {
  using FT = typename K::FT;
  const Rational* in[8] = {&c.window.xmin, &c.window.ymin, &c.window.xmax, &c.window.ymax,
                           &c.segment.a.x, &c.segment.a.y, &c.segment.b.x, &c.segment.b.y};
  std::vector<FT> v;
  for (const Rational* x : in) {
    auto o = convert<K>(*x, F);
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
  auto u = [&](int i) { return kernel_value_units<K>(v[static_cast<std::size_t>(i)]); };
  const Box2<Rational> ew{u(0), u(1), u(2), u(3)};
  const Segment2<Rational> es{{u(4), u(5)}, {u(6), u(7)}};
  const auto want = from_oracle<K>(oracle::clip_segment_rect(es, ew));
  const auto got = from_result<K>(clip<FT, K>(s, w, alg));
  auto f = [&](int i) {
    return format_coord<K>(v[static_cast<std::size_t>(i)], F, io::NumberStyle::exact);
  };
  const std::string repro = "echo 'LINESTRING(" + f(4) + " " + f(5) + ", " + f(6) + " " + f(7) +
                            ")' | clipkit clip " + kernel_flags<K>(F) + " --algorithm " +
                            std::string(to_string(alg)) + " --window " + f(0) + "," + f(1) + "," +
                            f(2) + "," + f(3);
  compare<K>(row, F, magnitude<K>(v), got, want, repro);
}

template <Kernel K>
void check_convex(const ConvexCase& c, int F, AgreementRow& row) {
  using FT = typename K::FT;
  std::vector<typename K::Point> ring;
  std::vector<FT> v;  // all coordinates: segment first, then the ring
  for (const Rational* x : {&c.segment.a.x, &c.segment.a.y, &c.segment.b.x, &c.segment.b.y}) {
    auto o = convert<K>(*x, F);
    if (!o) {
      ++row.skipped;
      return;
    }
    v.push_back(*o);
  }
  for (const auto& p : c.window) {
    auto x = convert<K>(p.x, F), y = convert<K>(p.y, F);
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
  auto u = [&](const FT& x) { return kernel_value_units<K>(x); };
  std::vector<Point2<Rational>> ering;
  for (const auto& p : ring) ering.push_back({u(p.x), u(p.y)});
  const Segment2<Rational> es{{u(v[0]), u(v[1])}, {u(v[2]), u(v[3])}};
  const auto want = from_oracle<K>(oracle::clip_segment_convex(es, ering));
  const auto got = from_result<K>(clip<FT, K>(s, *w));
  auto f = [&](const FT& x) { return format_coord<K>(x, F, io::NumberStyle::exact); };
  std::string poly = "POLYGON((";
  std::vector<typename K::Point> closed = ring;
  if (!(closed.front() == closed.back())) closed.push_back(closed.front());
  for (std::size_t i = 0; i < closed.size(); ++i)
    poly += (i ? ", " : "") + f(closed[i].x) + " " + f(closed[i].y);
  poly += "))";
  const std::string repro = "echo 'LINESTRING(" + f(v[0]) + " " + f(v[1]) + ", " + f(v[2]) + " " +
                            f(v[3]) + ")' | clipkit clip " + kernel_flags<K>(F) + " --window '" +
                            poly + "'";
  compare<K>(row, F, magnitude<K>(v), got, want, repro);
}

template <Kernel K>
void check_homogeneous(const HomogeneousCase& c, int F, AgreementRow& row) {
  using FT = typename K::FT;
  std::vector<FT> v;
  for (const auto* p : {&c.segment.a, &c.segment.b})
    for (int i = 0; i < 4; ++i) {
      auto o = convert<K>((*p)[i], F);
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
  HSegment<Rational> es;
  for (int i = 0; i < 4; ++i) {
    es.a[i] = kernel_value_units<K>(v[static_cast<std::size_t>(i)]);
    es.b[i] = kernel_value_units<K>(v[static_cast<std::size_t>(i) + 4]);
  }
  const oracle::HSegmentClip o = oracle::clip_segment_homogeneous(es);
  OracleOutcome want{oracle_status(o.empty, o.t0, o.t1), {}, o.t0, o.t1};
  Outcome<K> got{r->status, {}, r->t0, r->t1};
  for (const auto* p : {&o.a, &o.b})
    for (int i = 0; i < 4; ++i) want.coords.push_back((*p)[i]);
  for (const auto* p : {&r->segment.a, &r->segment.b})
    for (int i = 0; i < 4; ++i) got.coords.push_back((*p)[i]);
  std::string repro = "echo '";
  for (std::size_t i = 0; i < v.size(); ++i)
    repro += (i ? " " : "") + format_coord<K>(v[i], F, io::NumberStyle::exact);
  repro += "' | clipkit clip-homogeneous " + kernel_flags<K>(F);
  compare<K>(row, F, magnitude<K>(v), got, want, repro);
}

template <Kernel K>
AgreementRow make_row(std::string check, std::string algorithm) {
  AgreementRow row;
  row.check = std::move(check);
  row.kernel = std::string(K::name);
  row.algorithm = std::move(algorithm);
  if constexpr (std::is_same_v<K, ExactKernel>) row.param_mismatches = 0;
  if constexpr (std::is_same_v<K, FloatKernel>) row.max_ulps = 0;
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
    for (const KernelId k : kKernels)
      with_kernel(k, [&]<Kernel K>() {
        AgreementRow row = make_row<K>("segment / rectangle", std::string(to_string(alg)));
        CaseRng rng(rect_seed);
        for (long i = 0; i < n; ++i) check_rect<K>(random_rect_case(rng), alg, F, row);
        rows.push_back(std::move(row));
      });
  for (const KernelId k : kKernels)
    with_kernel(k, [&]<Kernel K>() {
      AgreementRow row = make_row<K>("segment / convex polygon", "cyrus-beck");
      CaseRng rng(convex_seed);
      for (long i = 0; i < n; ++i) check_convex<K>(random_convex_case(rng), F, row);
      rows.push_back(std::move(row));
    });
  for (const KernelId k : kKernels)
    with_kernel(k, [&]<Kernel K>() {
      AgreementRow row = make_row<K>("homogeneous segment / clip volume", "clip_homogeneous");
      CaseRng rng(h_seed);
      for (long i = 0; i < n; ++i) check_homogeneous<K>(random_homogeneous_case(rng), F, row);
      rows.push_back(std::move(row));
    });
  return rows;
}

}  // namespace clipkit::cli
