// The seed chapter's line-clipping figures (Angel, sec. 7.4), pinned for every
// algorithm and kernel, plus the degenerate cases and bad-input errors.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "clipkit/clipkit.hpp"
#include "clipkit/oracle/line_oracle.hpp"

namespace ck = clipkit;
using ck::ClipStatus;
using ck::LineAlgorithm;

namespace {

// Window [1, 5] x [1, 4] of Figure 7.5/7.7, integer coordinates so every kernel
// represents the inputs exactly.
template <class FT>
ck::Box2<FT> window() {
  return {FT(1), FT(1), FT(5), FT(4)};
}

struct Case {
  const char* name;
  double ax, ay, bx, by;
  ClipStatus status;
  double cax, cay, cbx, cby;  // expected clipped endpoints (exact in all kernels)
};

// AB inside; CD one endpoint outside; EF both outside on one side (left);
// GH both outside on different sides, crossing; IJ on different sides, missing.
const Case kFigureCases[] = {
    {"AB", 2, 2, 4, 3, ClipStatus::accepted, 2, 2, 4, 3},
    {"CD", 3, 2, 7, 4, ClipStatus::clipped, 3, 2, 5, 3},
    {"EF", -2, 0, 0, 5, ClipStatus::rejected, 0, 0, 0, 0},
    {"GH", 0, 2, 3, 5, ClipStatus::clipped, 1, 3, 2, 4},
    {"IJ", -1, 3, 2, 6, ClipStatus::rejected, 0, 0, 0, 0},
};

template <ck::Kernel K>
typename K::FT v(double d) {
  return K::from_double(d, 0);
}

template <ck::Kernel K>
void check_figure_cases() {
  for (const auto& c : kFigureCases) {
    const ck::Segment2<typename K::FT> s{{v<K>(c.ax), v<K>(c.ay)}, {v<K>(c.bx), v<K>(c.by)}};
    for (auto a : {LineAlgorithm::cohen_sutherland, LineAlgorithm::liang_barsky,
                   LineAlgorithm::cyrus_beck}) {
      const auto r = ck::clip<typename K::FT, K>(s, window<typename K::FT>(), a);
      SCOPED_TRACE(std::string(c.name) + " " + std::string(ck::to_string(a)) + " " +
                   std::string(K::name));
      EXPECT_EQ(r.status, c.status);
      if (c.status == ClipStatus::rejected) continue;
      EXPECT_TRUE(r.segment.a == (typename K::Point{v<K>(c.cax), v<K>(c.cay)}));
      EXPECT_TRUE(r.segment.b == (typename K::Point{v<K>(c.cbx), v<K>(c.cby)}));
    }
  }
}

}  // namespace

TEST(CohenSutherlandFigure, SegmentsABtoIJ_Float) {
  check_figure_cases<ck::FloatKernel>();
}
TEST(CohenSutherlandFigure, SegmentsABtoIJ_Fixed) {
  check_figure_cases<ck::FixedKernel>();
}
TEST(CohenSutherlandFigure, SegmentsABtoIJ_Exact) {
  check_figure_cases<ck::ExactKernel>();
}

TEST(CohenSutherland, OutcodesFollowTheSeedsBitOrder) {
  const auto w = window<double>();
  using K = ck::FloatKernel;
  EXPECT_EQ(ck::outcode<K>({3, 2}, w), ck::kInside);
  EXPECT_EQ(ck::outcode<K>({3, 5}, w), ck::kAbove);
  EXPECT_EQ(ck::outcode<K>({3, 0}, w), ck::kBelow);
  EXPECT_EQ(ck::outcode<K>({6, 2}, w), ck::kRight);
  EXPECT_EQ(ck::outcode<K>({0, 2}, w), ck::kLeft);
  EXPECT_EQ(ck::outcode<K>({0, 5}, w), ck::kAbove | ck::kLeft);
  EXPECT_EQ(ck::outcode<K>({6, 0}, w), ck::kBelow | ck::kRight);
  EXPECT_EQ(ck::outcode<K>({1, 4}, w), ck::kInside);  // the closed window includes its corner
}

// Figure 7.8(a): the line meets the extended sides at 1 > a4 > a3 > a2 > a1 > 0
// and the clipped segment runs from a2 to a3. Figure 7.8(b): the order is
// 1 > a4 > a2 > a3 > a1 > 0: both y-crossings come before either x-crossing ends,
// so the segment misses the window and is rejected.
TEST(LiangBarskyOrdering, A1A2A3A4_AcceptsBetweenA2andA3) {
  // Window [0,4] x [0,2], segment (-2,-1) -> (7,3): x = 0 at a1 = 2/9, y = 0 at
  // a2 = 1/4, x = 4 at a3 = 2/3, y = 2 at a4 = 3/4. Entry is max(a1, a2) = a2,
  // exit min(a3, a4) = a3.
  using K = ck::ExactKernel;
  const ck::Box2<ck::Rational> w{0, 0, 4, 2};
  const ck::Segment2<ck::Rational> s2{{-2, -1}, {7, 3}};
  const auto r = ck::liang_barsky<K>(s2, w);
  ASSERT_EQ(r.status, ClipStatus::clipped);
  EXPECT_EQ(r.t0, ck::Rational(1, 4));
  EXPECT_EQ(r.t1, ck::Rational(2, 3));
  EXPECT_EQ(r.segment.a, (ck::Point2<ck::Rational>{ck::Rational(1, 4), 0}));
  EXPECT_EQ(r.segment.b, (ck::Point2<ck::Rational>{4, ck::Rational(5, 3)}));
}

TEST(LiangBarskyOrdering, A1A2A3A4_RejectsWhenBothYCrossingsComeFirst) {
  // Window [0,4] x [0,1], segment (-3,-1) -> (5,7): y = 0 at 1/8, y = 1 at 2/8,
  // x = 0 at 3/8, x = 4 at 7/8. Both y-crossings come before the x-entry: the
  // entry max(1/8, 3/8) lies after the exit min(2/8, 7/8), so it is rejected —
  // the seed's case (b), where the inner pair is in the other order.
  using K = ck::ExactKernel;
  const ck::Box2<ck::Rational> w{0, 0, 4, 1};
  const ck::Segment2<ck::Rational> s{{-3, -1}, {5, 7}};
  for (auto a :
       {LineAlgorithm::cohen_sutherland, LineAlgorithm::liang_barsky, LineAlgorithm::cyrus_beck})
    EXPECT_EQ(ck::clip_unchecked<K>(s, w, a).status, ClipStatus::rejected);
  // The same line shifted right so the entry (x=0) comes before the exit: clipped.
  const ck::Segment2<ck::Rational> t{{-1, -1}, {7, 7}};
  EXPECT_EQ(ck::liang_barsky<K>(t, w).status, ClipStatus::clipped);
}

TEST(LineClipDegenerate, ZeroLengthSegments) {
  const auto w = window<double>();
  for (auto a :
       {LineAlgorithm::cohen_sutherland, LineAlgorithm::liang_barsky, LineAlgorithm::cyrus_beck}) {
    EXPECT_EQ(ck::clip(ck::Segment2<double>{{2, 2}, {2, 2}}, w, a).status, ClipStatus::accepted);
    EXPECT_EQ(ck::clip(ck::Segment2<double>{{1, 4}, {1, 4}}, w, a).status, ClipStatus::accepted);
    EXPECT_EQ(ck::clip(ck::Segment2<double>{{0, 4}, {0, 4}}, w, a).status, ClipStatus::rejected);
  }
}

TEST(LineClipDegenerate, AlongAnEdgeAndThroughACorner) {
  const auto w = window<double>();
  for (auto a :
       {LineAlgorithm::cohen_sutherland, LineAlgorithm::liang_barsky, LineAlgorithm::cyrus_beck}) {
    SCOPED_TRACE(std::string(ck::to_string(a)));
    // Along the bottom edge, overhanging both ends: clipped to the edge itself.
    auto r = ck::clip(ck::Segment2<double>{{0, 1}, {7, 1}}, w, a);
    EXPECT_EQ(r.status, ClipStatus::clipped);
    EXPECT_EQ(r.segment, (ck::Segment2<double>{{1, 1}, {5, 1}}));
    // Touching the window only at the corner (5, 4): a single point.
    r = ck::clip(ck::Segment2<double>{{4, 5}, {6, 3}}, w, a);
    EXPECT_EQ(r.status, ClipStatus::clipped);
    EXPECT_EQ(r.segment, (ck::Segment2<double>{{5, 4}, {5, 4}}));
    EXPECT_EQ(r.t0, 0.5);
    EXPECT_EQ(r.t1, 0.5);
    // Passing just outside that corner: rejected, decided exactly.
    r = ck::clip(ck::Segment2<double>{{4, 5}, {6, 3 + 1e-15}}, w, a);
    EXPECT_EQ(r.status, ClipStatus::rejected);
    // Diagonal through two opposite corners.
    r = ck::clip(ck::Segment2<double>{{-3, -2}, {9, 7}}, w, a);
    EXPECT_EQ(r.status, ClipStatus::clipped);
    EXPECT_EQ(r.segment, (ck::Segment2<double>{{1, 1}, {5, 4}}));
    // Endpoint exactly on an edge, pointing out: one point.
    r = ck::clip(ck::Segment2<double>{{5, 2}, {8, 2}}, w, a);
    EXPECT_EQ(r.status, ClipStatus::clipped);
    EXPECT_EQ(r.segment, (ck::Segment2<double>{{5, 2}, {5, 2}}));
  }
}

// The re-test after a cut must use the exact outcode of the cut point: here the
// line meets x = 1 at y = 4 + 2^-50, one ulp above the corner (1, 4), so the
// cut point is "above" and the segment is rejected; one ulp lower, it touches.
TEST(CohenSutherlandRegression, RetestIsExactNotRounded) {
  const auto w = window<double>();
  const double up = 6 + 3 * std::ldexp(1.0, -50);
  for (auto a :
       {LineAlgorithm::cohen_sutherland, LineAlgorithm::liang_barsky, LineAlgorithm::cyrus_beck}) {
    SCOPED_TRACE(std::string(ck::to_string(a)));
    EXPECT_EQ(ck::clip(ck::Segment2<double>{{0, 3}, {3, up}}, w, a).status, ClipStatus::rejected);
    const auto r = ck::clip(ck::Segment2<double>{{0, 3}, {3, 6}}, w, a);
    EXPECT_EQ(r.status, ClipStatus::clipped);
    EXPECT_EQ(r.segment, (ck::Segment2<double>{{1, 4}, {1, 4}}));
  }
}

TEST(ConvexWindow, EitherOrientationSameAnswer) {
  using K = ck::ExactKernel;
  std::vector<K::Point> tri{{0, 0}, {4, 0}, {0, 4}};
  auto ccw = ck::ConvexWindow<K>::make(tri);
  std::reverse(tri.begin(), tri.end());
  auto cw = ck::ConvexWindow<K>::make(tri);
  const ck::Segment2<ck::Rational> s{{-1, 1}, {5, 1}};
  const auto a = ck::cyrus_beck<K>(s, ccw), b = ck::cyrus_beck<K>(s, cw);
  EXPECT_EQ(a.status, ClipStatus::clipped);
  EXPECT_EQ(a.segment, b.segment);
  EXPECT_EQ(a.segment, (ck::Segment2<ck::Rational>{{0, 1}, {3, 1}}));
}

TEST(ConvexWindow, DropsRepeatedAndCollinearVertices) {
  using K = ck::FloatKernel;
  auto w = ck::ConvexWindow<K>::make({{0, 0}, {2, 0}, {4, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}});
  EXPECT_EQ(w.size(), 4u);
}

TEST(BadInput, WindowsAreValidated) {
  EXPECT_THROW(ck::clip(ck::Segment2<double>{{0, 0}, {1, 1}}, ck::Box2<double>{2, 0, 1, 1}),
               ck::InvalidInput);  // inverted
  EXPECT_THROW(ck::clip(ck::Segment2<double>{{0, 0}, {1, 1}}, ck::Box2<double>{0, 0, 0, 1}),
               ck::InvalidInput);  // zero width
  using K = ck::FloatKernel;
  EXPECT_THROW(ck::ConvexWindow<K>::make({{0, 0}, {1, 1}, {2, 2}}), ck::InvalidInput);
  EXPECT_THROW(ck::ConvexWindow<K>::make({{0, 0}, {4, 0}, {1, 1}, {0, 4}}), ck::InvalidInput);
  // A pentagram: every turn is left, but it winds twice.
  std::vector<K::Point> star;
  for (int i = 0; i < 5; ++i) {
    const double a = 2 * 3.141592653589793 * (2 * i) / 5;
    star.push_back({std::round(100 * std::cos(a)), std::round(100 * std::sin(a))});
  }
  EXPECT_THROW(ck::ConvexWindow<K>::make(star), ck::InvalidInput);
}

// Found by `clipkit demo` at 100,000 cases: a ring that reverses along a line
// (0,1) -> (0,-1) -> ... -> (0,0) -> (0,1) was silently treated as a triangle.
TEST(ConvexWindowRegression, RingThatDoublesBackIsRejected) {
  using K = ck::ExactKernel;
  try {
    ck::ConvexWindow<K>::make({{0, 1}, {0, -1}, {1, 0}, {0, 0}, {0, 1}});
    ADD_FAILURE();
  } catch (const ck::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("doubles back"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ck::ConvexWindow<K>::make({{0, 2}, {0, -2}, {2, 0}, {0, 0}}), ck::InvalidInput);
  EXPECT_THROW(ck::ConvexWindow<K>::make({{0, 0}, {4, 0}, {2, 0}, {2, 3}}), ck::InvalidInput);
}

TEST(BadInput, HugeValuesAreAbbreviatedInMessages) {
  try {
    ck::FixedKernel::from_rational(ck::parse_rational("1e300"), 8, "line 1");
    ADD_FAILURE();
  } catch (const ck::InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              "line 1: coordinate ~1e+300 exceeds the fixed kernel limit (2^31 - 1) * 2^-8");
  }
}

TEST(BadInput, SegmentsAreValidated) {
  const auto w = window<double>();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  try {
    ck::clip(ck::Segment2<double>{{0, nan}, {1, 1}}, w);
    ADD_FAILURE();
  } catch (const ck::InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "segment: coordinate nan is not a number");
  }
  EXPECT_THROW(ck::clip(ck::Segment2<double>{{0, INFINITY}, {1, 1}}, w), ck::InvalidInput);
  EXPECT_THROW(ck::clip(ck::Segment2<double>{{0, 1e100}, {1, 1}}, w), ck::InvalidInput);
  const ck::HSegment<double> origin{{0, 0, 0, 0}, {1, 1, 1, 1}};
  EXPECT_THROW(ck::clip(origin), ck::InvalidInput);
}

TEST(BatchClip, MatchesSingleClipsAndValidatesFirst) {
  const auto w = window<double>();
  std::vector<ck::Segment2<double>> in;
  for (const auto& c : kFigureCases) in.push_back({{c.ax, c.ay}, {c.bx, c.by}});
  std::vector<ck::Segment2<double>> out(in.size());
  std::vector<std::uint32_t> idx(in.size());
  const std::size_t n =
      ck::clip(std::span<const ck::Segment2<double>>(in), w, std::span<ck::Segment2<double>>(out),
               std::span<std::uint32_t>(idx));
  ASSERT_EQ(n, 3u);
  EXPECT_EQ(idx[0], 0u);
  EXPECT_EQ(idx[1], 1u);
  EXPECT_EQ(idx[2], 3u);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(out[i], ck::clip(in[idx[i]], w).segment);
  in[2].b.x = std::numeric_limits<double>::quiet_NaN();
  std::fill(out.begin(), out.end(), ck::Segment2<double>{});
  try {
    ck::clip(std::span<const ck::Segment2<double>>(in), w, std::span<ck::Segment2<double>>(out));
    ADD_FAILURE();
  } catch (const ck::InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "segment 3: coordinate nan is not a number");
  }
  for (const auto& s : out) EXPECT_EQ(s, ck::Segment2<double>{});  // nothing half-written
}

// The float batch clip decides four segments at a time in vector registers;
// on every instruction set the processor has, its output must be the scalar
// Liang-Barsky clipper's, bit for bit (signed zeros included), with the same
// survivors and indices. The inputs mix uniform data, half-integer grid
// points (endpoints on the window's edges and corners, axis-parallel and
// point segments: the lanes the scalar clipper must take over) and scales
// from 2^-60 to 2^60 (where the interpolation's certificate fails).
TEST(BatchClip, EveryInstructionSetEqualsTheScalarClipperBitForBit) {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::uniform_int_distribution<int> grid(-3, 3), pick(0, 9);
  const double special[] = {-1, 1, 0, -0.0, 0.5, -2, 2, 0x1p-150, 3, -0x1p-199};
  std::vector<ck::Segment2<double>> in;
  for (int i = 0; i < 200003; ++i) {  // not a multiple of 4: the scalar tail too
    ck::Segment2<double> g;
    for (double* c : {&g.a.x, &g.a.y, &g.b.x, &g.b.y}) {
      switch (i % 4) {
        case 0:
          *c = u(rng);
          break;
        case 1:
          *c = grid(rng) * 0.5;
          break;
        case 2:
          *c = pick(rng) < 4 ? special[pick(rng)] : u(rng);
          break;
        default:
          *c = std::ldexp(u(rng), grid(rng) * 20);
      }
    }
    if (i % 7 == 0) g.b = g.a;
    if (i % 11 == 0) g.b.y = g.a.y;
    in.push_back(g);
  }
  auto bits = [](const ck::Segment2<double>& s) {
    std::array<std::uint64_t, 4> b{};
    std::memcpy(b.data(), &s, sizeof b);
    return b;
  };
  struct Isa {
    ck::detail::LineBatchIsa isa;
    bool present;
  };
  const Isa isas[] = {{ck::detail::LineBatchIsa::scalar, true},
                      {ck::detail::LineBatchIsa::avx2, __builtin_cpu_supports("avx2") != 0},
                      {ck::detail::LineBatchIsa::avx512,
                       __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq")}};
  const ck::Box2<double> windows[] = {{-1, -1, 1, 1}, {0, 0, 1, 0.5}, {-1e-50, -1, 1e50, 1e-10}};
  int tested = 0;
  for (const auto& [isa, present] : isas) {
    if (!present) continue;
    ++tested;
    ck::detail::set_line_batch_isa(isa);
    for (const auto& w : windows) {
      std::vector<ck::Segment2<double>> out(in.size());
      std::vector<std::uint32_t> idx(in.size());
      const std::size_t n =
          ck::clip(std::span<const ck::Segment2<double>>(in), w,
                   std::span<ck::Segment2<double>>(out), std::span<std::uint32_t>(idx));
      std::size_t m = 0, mismatches = 0;
      for (std::size_t i = 0; i < in.size(); ++i) {
        const auto r = ck::liang_barsky<ck::FloatKernel>(in[i], w);
        if (r.status == ClipStatus::rejected) continue;
        if (m < n && (idx[m] != i || bits(out[m]) != bits(r.segment)) && ++mismatches <= 3)
          ADD_FAILURE() << "isa " << int(isa) << ": segment " << i << " differs";
        ++m;
      }
      EXPECT_EQ(n, m) << "isa " << int(isa);
      EXPECT_EQ(mismatches, 0u) << "isa " << int(isa);
    }
    // An empty batch, and the vectorized validation: a bad value anywhere in
    // a block of four, or in the tail, is found and named.
    EXPECT_EQ(ck::clip(std::span<const ck::Segment2<double>>(), windows[0],
                       std::span<ck::Segment2<double>>()),
              0u);
    for (const double bad : {std::numeric_limits<double>::quiet_NaN(), 0x1p-201, -0x1p201,
                             std::numeric_limits<double>::infinity()}) {
      for (const std::size_t at : {std::size_t(0), std::size_t(5), in.size() - 1}) {
        auto copy = in;
        copy[at].b.y = bad;
        std::vector<ck::Segment2<double>> out(copy.size());
        EXPECT_THROW(ck::clip(std::span<const ck::Segment2<double>>(copy), windows[0],
                              std::span<ck::Segment2<double>>(out)),
                     ck::InvalidInput)
            << bad << " at " << at;
      }
    }
  }
  ck::detail::set_line_batch_isa(ck::detail::LineBatchIsa::automatic);
  EXPECT_GE(tested, 1);
}

TEST(Homogeneous, ClipsBeforeDivision) {
  using K = ck::ExactKernel;
  using R = ck::Rational;
  // From inside (0,0,0,1) to (4,0,0,2): x <= w is violated beyond t = 1/3.
  const ck::HSegment<R> s{{0, 0, 0, 1}, {4, 0, 0, 2}};
  const auto r = ck::clip_homogeneous<K>(s);
  ASSERT_EQ(r.status, ClipStatus::clipped);
  EXPECT_EQ(r.t0, R(0));
  EXPECT_EQ(r.t1, R(1, 3));
  EXPECT_EQ(r.segment.b, (ck::HPoint<R>{R(4, 3), 0, 0, R(4, 3)}));
  // A segment crossing w = 0 (behind the eye): only the w > 0 part survives.
  const ck::HSegment<R> behind{{0, 0, 0, 1}, {0, 0, -2, -1}};
  const auto b = ck::clip_homogeneous<K>(behind);
  ASSERT_EQ(b.status, ClipStatus::clipped);
  EXPECT_GT(b.segment.b.w, 0);
  // Antipodal endpoints meet only at the 4D origin: rejected (the w > 0 guard).
  const ck::HSegment<R> through{{2, 0, 0, 1}, {-2, 0, 0, -1}};
  EXPECT_EQ(ck::clip_homogeneous<K>(through).status, ClipStatus::rejected);
}

TEST(Homogeneous, FloatAndFixedAgreeWithExactOnGridInput) {
  const ck::HSegment<double> s{{-3, 1, 2, 2}, {3, -1, -2, 2}};
  const auto f = ck::clip(s);
  const auto x = ck::clip(ck::HSegment<std::int32_t>{{-3, 1, 2, 2}, {3, -1, -2, 2}});
  EXPECT_EQ(f.status, ClipStatus::clipped);
  EXPECT_EQ(x.status, ClipStatus::clipped);
  EXPECT_EQ(f.segment.a, (ck::HPoint<double>{-2, 2.0 / 3, 4.0 / 3, 2}));
  EXPECT_EQ(f.t0, 1.0 / 6);
  EXPECT_EQ(x.t0, 1.0 / 6);
}
