// The exact Boolean-operations oracle and the OGC validity checker
// (oracle/boolean_oracle.hpp): small operations whose results are drawn by
// hand (exact vertex lists and areas, for every operation and fill rule),
// the OGC output form (touching holes and shells as separate rings, islands
// as their own polygons), agreement with CGAL's own Boolean set operations on
// valid inputs (hand-made, and random self-overlapping rings normalized by
// the oracle), and the validity checker naming each defect.
#include "clipkit/oracle/boolean_oracle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <initializer_list>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "clipkit/clip/boolean.hpp"
#include "clipkit/oracle/polygon_oracle.hpp"

namespace clipkit::oracle {
namespace {

using P = Point2<Rational>;
using Rings = std::vector<Ring<Rational>>;
using MP = MultiPolygon<Rational>;

constexpr BooleanOp kInter = BooleanOp::intersection;
constexpr BooleanOp kUnion = BooleanOp::union_;
constexpr BooleanOp kDiff = BooleanOp::difference;
constexpr BooleanOp kXor = BooleanOp::xor_;
constexpr std::array<BooleanOp, 4> kOps = {kInter, kUnion, kDiff, kXor};
constexpr FillRule kEvenOdd = FillRule::even_odd;
constexpr FillRule kNonzero = FillRule::nonzero;
constexpr FillRule kPositive = FillRule::positive;
constexpr FillRule kNegative = FillRule::negative;
constexpr FillRule kAbsGeqTwo = FillRule::abs_geq_two;

std::string op_name(BooleanOp op) {
  return std::string(clipkit::to_string(op));
}

Ring<Rational> R(std::initializer_list<std::array<int, 2>> pts) {
  Ring<Rational> r;
  for (const auto& p : pts) r.push_back(P{p[0], p[1]});
  return r;
}

Ring<Rational> reversed(Ring<Rational> r) {
  std::reverse(r.begin(), r.end());
  return r;
}

// The axis-aligned square [x0, x1] x [y0, y1], counter-clockwise.
Ring<Rational> box(int x0, int y0, int x1, int y1) {
  return R({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

Polygon<Rational> poly(Ring<Rational> outer, Rings holes = {}) {
  return Polygon<Rational>(std::move(outer), std::move(holes));
}

// "[(x y, x y, ...) (hole) ...] [next polygon]": every vertex, in order.
std::string str(const MP& mp) {
  std::string s;
  for (const auto& p : mp) {
    if (!s.empty()) s += ' ';
    s += '[';
    for (std::size_t i = 0; i < p.num_rings(); ++i) {
      if (i > 0) s += ' ';
      s += '(';
      const Ring<Rational>& r = p.ring(i);
      for (std::size_t k = 0; k < r.size(); ++k) {
        if (k > 0) s += ", ";
        s += r[k].x.get_str();
        s += ' ';
        s += r[k].y.get_str();
      }
      s += ')';
    }
    s += ']';
  }
  return s;
}

Rational Q(long num, long den = 1) {
  Rational q(num, den);
  q.canonicalize();
  return q;
}

// The reference result as a string, after checking that it is OGC-valid
// and that its area is reference_boolean_area's.
std::string ref(BooleanOp op, const Rings& a, const Rings& b, FillRule fa = kEvenOdd,
                FillRule fb = kEvenOdd) {
  const MP out = reference_boolean(op, a, b, fa, fb);
  EXPECT_EQ(ogc_invalidity(out), "") << op_name(op) << ": " << str(out);
  EXPECT_EQ(area<ExactKernel>(out), reference_boolean_area(op, a, b, fa, fb)) << op_name(op);
  return str(out);
}

struct Expected {
  BooleanOp op;
  const char* result;
  Rational area;
};

void expect_all(const Rings& a, const Rings& b, const std::vector<Expected>& cases) {
  for (const auto& c : cases) {
    EXPECT_EQ(ref(c.op, a, b), c.result) << op_name(c.op);
    EXPECT_EQ(reference_boolean_area(c.op, a, b, kEvenOdd, kEvenOdd), c.area) << op_name(c.op);
  }
}

// ---------------------------------------------------------------------------
// Hand-drawn operations
// ---------------------------------------------------------------------------

TEST(BooleanOracle, OverlappingSquares) {
  const Rings a = {box(0, 0, 2, 2)}, b = {box(1, 1, 3, 3)};
  expect_all(a, b,
             {{kInter, "[(1 1, 2 1, 2 2, 1 2)]", Q(1)},
              {kUnion, "[(0 0, 2 0, 2 1, 3 1, 3 3, 1 3, 1 2, 0 2)]", Q(7)},
              {kDiff, "[(0 0, 2 0, 2 1, 1 1, 1 2, 0 2)]", Q(3)},
              {kXor, "[(0 0, 2 0, 2 1, 1 1, 1 2, 0 2)] [(1 2, 2 2, 2 1, 3 1, 3 3, 1 3)]", Q(6)}});
  // The other difference, and clockwise input (even-odd: orientation free).
  EXPECT_EQ(ref(kDiff, b, a), "[(1 2, 2 2, 2 1, 3 1, 3 3, 1 3)]");
  EXPECT_EQ(ref(kUnion, {reversed(a[0])}, {reversed(b[0])}),
            "[(0 0, 2 0, 2 1, 3 1, 3 3, 1 3, 1 2, 0 2)]");
  // Non-integer crossings.
  EXPECT_EQ(ref(kInter, {R({{0, 0}, {3, 0}, {0, 3}})}, {R({{0, 0}, {2, 0}, {2, 2}, {0, 2}})}),
            "[(0 0, 2 0, 2 1, 1 2, 0 2)]");
  EXPECT_EQ(ref(kInter, {R({{0, 0}, {3, 0}, {0, 1}})}, {R({{0, 0}, {1, 0}, {1, 3}})}),
            "[(0 0, 1 0, 1 2/3, 3/10 9/10)]");
  EXPECT_EQ(reference_boolean_area(kInter, {R({{0, 0}, {3, 0}, {0, 1}})},
                                   {R({{0, 0}, {1, 0}, {1, 3}})}, kEvenOdd, kEvenOdd),
            Q(41, 60));
}

TEST(BooleanOracle, SquareWithHoleAgainstCoveringSquare) {
  const Rings a = {box(0, 0, 6, 6), reversed(box(2, 2, 4, 4))}, b = {box(1, 1, 5, 5)};
  expect_all(a, b,
             {{kInter, "[(1 1, 5 1, 5 5, 1 5) (2 2, 2 4, 4 4, 4 2)]", Q(12)},
              {kUnion, "[(0 0, 6 0, 6 6, 0 6)]", Q(36)},
              {kDiff, "[(0 0, 6 0, 6 6, 0 6) (1 1, 1 5, 5 5, 5 1)]", Q(20)},
              {kXor, "[(0 0, 6 0, 6 6, 0 6) (1 1, 1 5, 5 5, 5 1)] [(2 2, 4 2, 4 4, 2 4)]", Q(24)}});
  EXPECT_EQ(ref(kDiff, b, a), "[(2 2, 4 2, 4 4, 2 4)]");
}

TEST(BooleanOracle, IdenticalInputs) {
  const Rings a = {box(0, 0, 6, 6), box(2, 2, 4, 4)};
  const char* self = "[(0 0, 6 0, 6 6, 0 6) (2 2, 2 4, 4 4, 4 2)]";
  expect_all(a, a,
             {{kInter, self, Q(32)}, {kUnion, self, Q(32)}, {kDiff, "", Q(0)}, {kXor, "", Q(0)}});
  // The same region written differently (clockwise, from another vertex).
  const Rings a2 = {R({{6, 0}, {0, 0}, {0, 6}, {6, 6}}), R({{4, 4}, {2, 4}, {2, 2}, {4, 2}})};
  expect_all(a, a2,
             {{kInter, self, Q(32)}, {kUnion, self, Q(32)}, {kDiff, "", Q(0)}, {kXor, "", Q(0)}});
}

TEST(BooleanOracle, SquaresTouchingAtAVertex) {
  const Rings a = {box(0, 0, 1, 1)}, b = {box(1, 1, 2, 2)};
  const char* both = "[(0 0, 1 0, 1 1, 0 1)] [(1 1, 2 1, 2 2, 1 2)]";
  expect_all(a, b,
             {{kInter, "", Q(0)},
              {kUnion, both, Q(2)},
              {kDiff, "[(0 0, 1 0, 1 1, 0 1)]", Q(1)},
              {kXor, both, Q(2)}});
}

TEST(BooleanOracle, SquaresSharingAnEdge) {
  const Rings a = {box(0, 0, 1, 1)}, b = {box(1, 0, 2, 1)};
  expect_all(a, b,
             {{kInter, "", Q(0)},
              {kUnion, "[(0 0, 2 0, 2 1, 0 1)]", Q(2)},
              {kDiff, "[(0 0, 1 0, 1 1, 0 1)]", Q(1)},
              {kXor, "[(0 0, 2 0, 2 1, 0 1)]", Q(2)}});
  // Sharing part of an edge, and an edge shared inside one operand (two
  // rings side by side: their segments on the shared edge cancel).
  EXPECT_EQ(ref(kUnion, {box(0, 0, 4, 2)}, {box(1, 0, 3, 3)}),
            "[(0 0, 4 0, 4 2, 3 2, 3 3, 1 3, 1 2, 0 2)]");
  EXPECT_EQ(ref(kInter, {box(0, 0, 4, 2)}, {box(1, 0, 3, 3)}), "[(1 0, 3 0, 3 2, 1 2)]");
  EXPECT_EQ(ref(kUnion, {box(0, 0, 1, 1), box(1, 0, 2, 1)}, {}), "[(0 0, 2 0, 2 1, 0 1)]");
}

TEST(BooleanOracle, BowTieUnderEachFillRule) {
  // Left triangle winds +1, right triangle -1 (crossing at (1, 1)).
  const Ring<Rational> t = R({{0, 0}, {2, 2}, {2, 0}, {0, 2}});
  const char* left = "[(0 0, 1 1, 0 2)]";
  const char* right = "[(1 1, 2 0, 2 2)]";
  const std::string both = std::string(left) + " " + right;
  const Rings big = {box(-1, -1, 3, 3)};
  for (const bool flip : {false, true}) {
    const Rings bt = {flip ? reversed(t) : t};
    const char* pos = flip ? right : left;
    const char* neg = flip ? left : right;
    // As the subject (alone), and as the clip operand of a covering square.
    EXPECT_EQ(ref(kUnion, bt, {}, kEvenOdd), both) << flip;
    EXPECT_EQ(ref(kUnion, bt, {}, kNonzero), both) << flip;
    EXPECT_EQ(ref(kUnion, bt, {}, kPositive), pos) << flip;
    EXPECT_EQ(ref(kUnion, bt, {}, kNegative), neg) << flip;
    EXPECT_EQ(ref(kUnion, bt, {}, kAbsGeqTwo), "") << flip;
    EXPECT_EQ(ref(kInter, big, bt, kEvenOdd, kPositive), pos) << flip;
    EXPECT_EQ(ref(kInter, big, bt, kEvenOdd, kNegative), neg) << flip;
    EXPECT_EQ(ref(kInter, big, bt, kEvenOdd, kNonzero), both) << flip;
    EXPECT_EQ(reference_boolean_area(kUnion, bt, {}, kPositive, kEvenOdd), Q(1)) << flip;
    EXPECT_EQ(reference_boolean_area(kXor, big, bt, kEvenOdd, kEvenOdd), Q(14)) << flip;
  }
  // The difference leaves the square with the two triangles as holes that
  // touch at the crossing: two separate hole rings.
  EXPECT_EQ(ref(kDiff, big, {t}), "[(-1 -1, 3 -1, 3 3, -1 3) (0 0, 0 2, 1 1) (1 1, 2 2, 2 0)]");
}

TEST(BooleanOracle, NestedIslands) {
  // Square, hole, island in the hole: three overlapping counter-clockwise
  // rings (winding numbers 1, 2, 3 from outside in).
  const Rings a = {box(0, 0, 6, 6), box(1, 1, 5, 5), box(2, 2, 4, 4)};
  EXPECT_EQ(ref(kUnion, a, {}, kEvenOdd),
            "[(0 0, 6 0, 6 6, 0 6) (1 1, 1 5, 5 5, 5 1)] [(2 2, 4 2, 4 4, 2 4)]");
  EXPECT_EQ(reference_boolean_area(kUnion, a, {}, kEvenOdd, kEvenOdd), Q(24));
  EXPECT_EQ(ref(kUnion, a, {}, kNonzero), "[(0 0, 6 0, 6 6, 0 6)]");
  EXPECT_EQ(ref(kUnion, a, {}, kPositive), "[(0 0, 6 0, 6 6, 0 6)]");
  EXPECT_EQ(ref(kUnion, a, {}, kNegative), "");
  EXPECT_EQ(ref(kUnion, a, {}, kAbsGeqTwo), "[(1 1, 5 1, 5 5, 1 5)]");
  // Cut by the right half plane x >= 3: a C shape and half the island.
  const Rings half = {box(3, -1, 7, 7)};
  EXPECT_EQ(ref(kInter, a, half),
            "[(3 0, 6 0, 6 6, 3 6, 3 5, 5 5, 5 1, 3 1)] [(3 2, 4 2, 4 4, 3 4)]");
  EXPECT_EQ(reference_boolean_area(kInter, a, half, kEvenOdd, kEvenOdd), Q(12));
  // Islands two levels deep are their own polygons too.
  const Rings deep = {box(0, 0, 10, 10), box(1, 1, 9, 9), box(2, 2, 8, 8), box(3, 3, 7, 7),
                      box(4, 4, 6, 6)};
  EXPECT_EQ(ref(kUnion, deep, {}),
            "[(0 0, 10 0, 10 10, 0 10) (1 1, 1 9, 9 9, 9 1)] [(2 2, 8 2, 8 8, 2 8) (3 3, 3 7, 7 7, "
            "7 3)] [(4 4, 6 4, 6 6, 4 6)]");
}

TEST(BooleanOracle, HoleTouchingShellIsSeparateRing) {
  const char* expected = "[(0 0, 4 0, 4 4, 0 4) (1 2, 3 2, 2 0)]";
  // A triangular hole touching the bottom edge at (2, 0).
  const Rings two = {box(0, 0, 4, 4), R({{2, 0}, {3, 2}, {1, 2}})};
  EXPECT_EQ(ref(kUnion, two, {}), expected);
  EXPECT_EQ(reference_boolean_area(kUnion, two, {}, kEvenOdd, kEvenOdd), Q(14));
  // The same region as one ring passing (2, 0) twice (the loop winds -1).
  const Rings one = {R({{2, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}, {2, 0}, {1, 2}, {3, 2}})};
  EXPECT_EQ(ref(kUnion, one, {}, kEvenOdd), expected);
  EXPECT_EQ(ref(kUnion, one, {}, kNonzero), expected);
  EXPECT_EQ(ref(kUnion, one, {}, kPositive), expected);
  EXPECT_EQ(ref(kUnion, one, {}, kNegative), "");
  // ... and as a difference.
  EXPECT_EQ(ref(kDiff, {box(0, 0, 4, 4)}, {R({{2, 0}, {3, 2}, {1, 2}})}), expected);
  // Touching at a corner of the shell.
  EXPECT_EQ(ref(kUnion, {box(0, 0, 4, 4), R({{0, 0}, {2, 1}, {1, 2}})}, {}),
            "[(0 0, 4 0, 4 4, 0 4) (0 0, 1 2, 2 1)]");
  EXPECT_EQ(reference_boolean_area(kUnion, {box(0, 0, 4, 4), R({{0, 0}, {2, 1}, {1, 2}})}, {},
                                   kEvenOdd, kEvenOdd),
            Q(29, 2));
  // Two holes touching each other at one point: two hole rings.
  EXPECT_EQ(ref(kUnion, {box(0, 0, 6, 6), box(1, 1, 3, 3), box(3, 3, 5, 5)}, {}),
            "[(0 0, 6 0, 6 6, 0 6) (1 1, 1 3, 3 3, 3 1) (3 3, 3 5, 5 5, 5 3)]");
  // An island touching its hole at a point is its own polygon.
  EXPECT_EQ(ref(kUnion, {box(0, 0, 6, 6), box(1, 1, 5, 5), R({{1, 1}, {3, 2}, {2, 3}})}, {}),
            "[(0 0, 6 0, 6 6, 0 6) (1 1, 1 5, 5 5, 5 1)] [(1 1, 3 2, 2 3)]");
  // One ring passing (2, 3) twice: its loop is a hole touching the shell.
  EXPECT_EQ(ref(kUnion, {R({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 2}, {2, 3}, {0, 3}})}, {}),
            "[(0 0, 3 0, 3 3, 0 3) (1 2, 2 3, 2 1)]");
}

// ---------------------------------------------------------------------------
// Against CGAL's Boolean set operations
// ---------------------------------------------------------------------------

void expect_cgal_agrees(const MP& a, const MP& b, const std::string& what) {
  ASSERT_EQ(ogc_invalidity(a), "") << what;
  ASSERT_EQ(ogc_invalidity(b), "") << what;
  for (BooleanOp op : kOps) {
    for (const bool swap : {false, true}) {
      const MP& x = swap ? b : a;
      const MP& y = swap ? a : b;
      const std::optional<MP> cgal = cgal_boolean_set_operation(op, x, y);
      ASSERT_TRUE(cgal.has_value()) << what << " " << op_name(op);
      const MP mine = reference_boolean(op, rings_of(x), rings_of(y), kEvenOdd, kEvenOdd);
      EXPECT_EQ(str(mine), str(*cgal)) << what << " " << op_name(op) << " swap " << swap;
      EXPECT_EQ(ogc_invalidity(*cgal), "") << what << " " << op_name(op);
      // The canonical orientations (shells ccw, holes cw) under nonzero too.
      const MP ca = canonicalize<ExactKernel>(x), cb = canonicalize<ExactKernel>(y);
      EXPECT_EQ(str(reference_boolean(op, rings_of(ca), rings_of(cb), kNonzero, kNonzero)),
                str(*cgal))
          << what << " " << op_name(op) << " swap " << swap << " (nonzero)";
    }
  }
}

// A ring folding back and forth along y = x / 2 (overlaps that begin inside
// other segments, which CGAL 5.5's sweep mishandles; the oracle cuts them
// apart first, oracle/src/overlap_free.hpp). Net, the folds cover the line
// from (64, 32) to (106, 53) once, so the region is that triangle with
// (-64, 128); its edge (0, 0)-(128, 64) is the line itself.
TEST(BooleanOracle, RingFoldingAlongALine) {
  const Ring<Rational> folds =
      R({{64, 32}, {128, 64}, {96, 48}, {112, 56}, {104, 52}, {108, 54}, {106, 53}, {-64, 128}});
  const Ring<Rational> triangle = R({{64, 32}, {106, 53}, {-64, 128}});
  const Ring<Rational> window = R({{-64, 128}, {0, 0}, {128, 64}});
  for (FillRule rule : {kEvenOdd, kNonzero, kPositive}) {
    for (BooleanOp op : kOps) {
      EXPECT_EQ(str(reference_boolean(op, {folds}, {window}, rule, rule)),
                str(reference_boolean(op, {triangle}, {window}, rule, rule)))
          << op_name(op);
      EXPECT_EQ(str(reference_boolean(op, {folds}, {}, rule, rule)),
                str(reference_boolean(op, {triangle}, {}, rule, rule)))
          << op_name(op);
    }
  }
  EXPECT_EQ(reference_boolean_area(kInter, {folds}, {window}, kEvenOdd, kEvenOdd), 3360);
  EXPECT_EQ(ref(kUnion, {folds}, {}), "[(-64 128, 64 32, 106 53)]");
}

TEST(BooleanOracle, AgreesWithCgalOnValidInputs) {
  expect_cgal_agrees({poly(box(0, 0, 2, 2))}, {poly(box(1, 1, 3, 3))}, "overlapping squares");
  expect_cgal_agrees({poly(box(0, 0, 6, 6), {box(2, 2, 4, 4)})}, {poly(box(1, 1, 5, 5))},
                     "hole vs covering square");
  expect_cgal_agrees({poly(box(0, 0, 6, 6), {box(2, 2, 4, 4)})},
                     {poly(box(0, 0, 6, 6), {box(2, 2, 4, 4)})}, "identical");
  expect_cgal_agrees({poly(box(0, 0, 1, 1))}, {poly(box(1, 1, 2, 2))}, "touching at a vertex");
  expect_cgal_agrees({poly(box(0, 0, 1, 1))}, {poly(box(1, 0, 2, 1))}, "shared edge");
  expect_cgal_agrees({poly(box(0, 0, 4, 2))}, {poly(box(1, 0, 3, 3))}, "partly shared edge");
  expect_cgal_agrees({poly(box(0, 0, 2, 2))}, {poly(R({{2, 1}, {4, 0}, {4, 2}}))},
                     "vertex on an edge");
  expect_cgal_agrees({poly(box(0, 0, 4, 4), {R({{2, 0}, {3, 2}, {1, 2}})})},
                     {poly(box(2, -1, 5, 5))}, "hole touching the shell, cut through");
  expect_cgal_agrees({poly(box(0, 0, 4, 4), {R({{2, 0}, {3, 2}, {1, 2}})})},
                     {poly(R({{1, 2}, {3, 2}, {2, 5}}))}, "hole touching the shell, shared edge");
  expect_cgal_agrees({poly(box(0, 0, 1, 1)), poly(box(1, 1, 2, 2))},
                     {poly(R({{0, 1}, {2, 0}, {2, 2}}))}, "two polygons touching at a point");
  expect_cgal_agrees({poly(box(0, 0, 6, 6), {box(1, 1, 5, 5)}), poly(box(2, 2, 4, 4))},
                     {poly(box(3, -1, 7, 7))}, "island in a hole");
  expect_cgal_agrees({poly(box(0, 0, 6, 6), {box(1, 1, 3, 3), box(3, 3, 5, 5)})},
                     {poly(R({{3, 0}, {6, 3}, {3, 6}, {0, 3}}))}, "holes touching at a point");
  expect_cgal_agrees({poly(box(0, 0, 6, 6), {box(1, 1, 3, 3), box(3, 3, 5, 5)})},
                     {poly(box(1, 3, 3, 5)), poly(box(3, 1, 5, 3))}, "filling the gaps");
  expect_cgal_agrees({poly(R({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}))},
                     {poly(R({{1, 0}, {3, -1}, {3, 1}}))}, "collinear vertex");
}

TEST(BooleanOracle, CgalRejectsInvalidOperands) {
  const MP bowtie = {poly(R({{0, 0}, {2, 2}, {2, 0}, {0, 2}}))};
  const MP square = {poly(box(0, 0, 2, 2))};
  EXPECT_FALSE(cgal_boolean_set_operation(kUnion, bowtie, square).has_value());
  EXPECT_FALSE(cgal_boolean_set_operation(kUnion, square, bowtie).has_value());
  EXPECT_FALSE(
      cgal_boolean_set_operation(kUnion, {poly(box(0, 0, 2, 2)), poly(box(1, 1, 3, 3))}, square)
          .has_value());
  EXPECT_TRUE(cgal_boolean_set_operation(kUnion, square, square).has_value());
  EXPECT_TRUE(cgal_boolean_set_operation(kUnion, {}, {}).has_value());
}

// Random rings on a small grid (many touching, collinear and overlapping
// edges): each operand normalized by the oracle itself (its even-odd
// region as valid polygons, checked against the arrangement areas of
// polygon_oracle), then every operation on the raw rings, on the
// normalized rings, and by CGAL on the normalized polygons.
TEST(BooleanOracle, RandomRingsAgreeWithCgal) {
  std::mt19937 rng(20261217);
  std::uniform_int_distribution<int> coord(0, 6), count(3, 6), rings(1, 2);
  const auto random_rings = [&] {
    Rings rs(static_cast<std::size_t>(rings(rng)));
    for (auto& r : rs) {
      const int n = count(rng);
      for (int i = 0; i < n; ++i) r.push_back(P{coord(rng), coord(rng)});
    }
    return rs;
  };
  for (int iter = 0; iter < 25; ++iter) {
    const Rings a = random_rings(), b = random_rings();
    const MP va = reference_boolean(kUnion, a, {}, kEvenOdd, kEvenOdd);
    const MP vb = reference_boolean(kUnion, b, {}, kEvenOdd, kEvenOdd);
    ASSERT_EQ(ogc_invalidity(va), "") << iter << ": " << str(va);
    ASSERT_EQ(ogc_invalidity(vb), "") << iter << ": " << str(vb);
    EXPECT_EQ(area<ExactKernel>(va), even_odd_area(a)) << iter;
    EXPECT_EQ(area<ExactKernel>(reference_boolean(kUnion, a, {}, kNonzero, kNonzero)),
              nonzero_area(a))
        << iter;
    for (BooleanOp op : kOps) {
      const std::string raw = ref(op, a, b);
      EXPECT_EQ(ref(op, rings_of(va), rings_of(vb)), raw) << iter << " " << op_name(op);
      const std::optional<MP> cgal = cgal_boolean_set_operation(op, va, vb);
      ASSERT_TRUE(cgal.has_value()) << iter;
      EXPECT_EQ(str(*cgal), raw) << iter << " " << op_name(op) << "\nA " << str(va) << "\nB "
                                 << str(vb);
    }
  }
}

// ---------------------------------------------------------------------------
// OGC validity
// ---------------------------------------------------------------------------

TEST(BooleanOracle, OgcAcceptsValidPolygons) {
  EXPECT_EQ(ogc_invalidity({}), "");
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 2, 2))}), "");
  EXPECT_EQ(ogc_invalidity({poly(reversed(box(0, 0, 2, 2)))}), "");
  EXPECT_EQ(ogc_invalidity({poly(R({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}))}), "");
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 6, 6), {box(2, 2, 4, 4)})}), "");
  // A hole touching the shell at one point (an edge's interior, a corner).
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 4, 4), {R({{2, 0}, {3, 2}, {1, 2}})})}), "");
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 4, 4), {R({{0, 0}, {2, 1}, {1, 2}})})}), "");
  // Two holes touching at one point.
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 6, 6), {box(1, 1, 3, 3), box(3, 3, 5, 5)})}), "");
  // Two polygons touching at a point, at two points.
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 1, 1)), poly(box(1, 1, 2, 2))}), "");
  EXPECT_EQ(ogc_invalidity({poly(R({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}})),
                            poly(R({{1, 2}, {2, 2}, {2, 1}, {3, 1}, {3, 3}, {1, 3}}))}),
            "");
  // An island in a hole, touching it at a point.
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 6, 6), {box(1, 1, 5, 5)}), poly(box(2, 2, 4, 4))}), "");
  EXPECT_EQ(
      ogc_invalidity({poly(box(0, 0, 6, 6), {box(1, 1, 5, 5)}), poly(R({{1, 1}, {3, 2}, {2, 3}}))}),
      "");
}

TEST(BooleanOracle, OgcNamesEachDefect) {
  const Ring<Rational> shell = box(0, 0, 4, 4);
  const Ring<Rational> bowtie = R({{0, 0}, {2, 2}, {2, 0}, {0, 2}});
  // Rings on their own.
  EXPECT_EQ(ogc_invalidity({poly(R({{0, 0}, {1, 0}}))}), "polygon 0 shell: fewer than 3 vertices");
  EXPECT_EQ(ogc_invalidity({poly(R({{0, 0}, {2, 0}, {2, 0}, {2, 2}, {0, 2}}))}),
            "polygon 0 shell: repeated vertex");
  EXPECT_EQ(ogc_invalidity({poly(R({{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 1}}))}),
            "polygon 0 shell: repeated vertex");
  EXPECT_EQ(ogc_invalidity({poly(R({{0, 0}, {1, 0}, {2, 0}}))}), "polygon 0 shell: zero area");
  EXPECT_EQ(ogc_invalidity({poly(bowtie)}), "polygon 0 shell: self-intersecting");
  EXPECT_EQ(ogc_invalidity(
                {poly(box(10, 10, 11, 11)),
                 poly(box(0, 0, 6, 6), {box(1, 1, 2, 2), R({{3, 3}, {5, 5}, {5, 3}, {3, 5}})})}),
            "polygon 1 hole 1: self-intersecting");
  EXPECT_EQ(ogc_invalidity({poly(R({{0, 0}, {4, 0}, {4, 4}, {2, 4}, {2, 6}, {2, 5}, {0, 4}}))}),
            "polygon 0 shell: self-intersecting");  // a spike back along itself
  // Holes against their shell.
  EXPECT_EQ(ogc_invalidity({poly(shell, {box(5, 5, 6, 6)})}),
            "polygon 0 hole 0: not inside its shell");
  EXPECT_EQ(ogc_invalidity({poly(shell, {box(3, 1, 5, 3)})}),
            "polygon 0 hole 0: crosses its shell");
  EXPECT_EQ(ogc_invalidity({poly(shell, {box(0, 1, 1, 2)})}),
            "polygon 0 hole 0: shares an edge with its shell");
  EXPECT_EQ(ogc_invalidity({poly(shell, {box(-1, -1, 5, 5)})}),
            "polygon 0 hole 0: not inside its shell");  // the shell inside its hole
  // Holes against each other.
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 6, 6), {box(1, 1, 5, 5), box(2, 2, 4, 4)})}),
            "polygon 0 hole 1: inside hole 0");
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 6, 6), {box(1, 1, 3, 3), box(2, 2, 4, 4)})}),
            "polygon 0 hole 1: crosses hole 0");
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 6, 6), {box(1, 1, 2, 2), box(2, 1, 3, 2)})}),
            "polygon 0 hole 1: shares an edge with hole 0");
  // Disconnected interiors: two holes touching at two points enclose a
  // triangle; a hole touching the shell at two points cuts it in two.
  EXPECT_EQ(ogc_invalidity(
                {poly(box(0, 0, 6, 6), {box(1, 1, 3, 5), R({{3, 1}, {5, 3}, {3, 5}, {4, 3}})})}),
            "polygon 0: interior is disconnected");
  EXPECT_EQ(ogc_invalidity({poly(shell, {R({{2, 0}, {3, 2}, {2, 4}, {1, 2}})})}),
            "polygon 0: interior is disconnected");
  // Polygons against each other.
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 2, 2)), poly(box(1, 1, 3, 3))}),
            "polygons 0 and 1 overlap (boundaries cross)");
  EXPECT_EQ(ogc_invalidity({poly(box(1, 1, 2, 2)), poly(box(0, 0, 4, 4))}),
            "polygons 0 and 1 overlap");
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 4, 4)), poly(box(1, 1, 2, 2))}),
            "polygons 0 and 1 overlap");
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 1, 1)), poly(box(1, 0, 2, 1))}),
            "polygons 0 and 1 share an edge");
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 1, 1)), poly(box(5, 5, 6, 6)), poly(box(0, 0, 1, 1))}),
            "polygons 0 and 2 share an edge");
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 6, 6), {box(1, 1, 5, 5)}), poly(box(1, 2, 3, 4))}),
            "polygons 0 and 1 share an edge");  // an island along its hole
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 6, 6), {box(1, 1, 5, 5)}), poly(box(0, 2, 3, 4))}),
            "polygons 0 and 1 share an edge");
  EXPECT_EQ(ogc_invalidity({poly(box(0, 0, 6, 6), {box(1, 1, 5, 5)}), poly(box(2, 2, 7, 4))}),
            "polygons 0 and 1 overlap (boundaries cross)");
}

// Random multipolygons (shells and holes of 3 to 6 random vertices on a small
// grid, in canonical form already: no repeated or collinear vertices): valid
// exactly when the oracle's even-odd normalization of the rings gives them
// back unchanged (the OGC form of a region is unique); and then CGAL's union
// with nothing gives them back too.
TEST(BooleanOracle, OgcAgreesWithNormalizationOnRandomPolygons) {
  std::mt19937 rng(20261218);
  std::uniform_int_distribution<int> coord(0, 6), count(3, 6), members(1, 3), rings(1, 3);
  int valid = 0, invalid = 0;
  for (int iter = 0; iter < 1500; ++iter) {
    MP mp;
    for (int p = members(rng); p > 0; --p) {
      Rings rs(static_cast<std::size_t>(rings(rng)));
      for (auto& r : rs)
        for (int i = count(rng); i > 0; --i) r.push_back(P{coord(rng), coord(rng)});
      Ring<Rational> outer = rs.front();
      rs.erase(rs.begin());
      mp.emplace_back(std::move(outer), std::move(rs));
    }
    const MP canon = canonicalize<ExactKernel>(mp);
    std::size_t n0 = 0, n1 = 0;
    for (const auto& p : mp) n0 += p.num_vertices() + p.num_rings();
    for (const auto& p : canon) n1 += p.num_vertices() + p.num_rings();
    if (n0 != n1) continue;
    const std::string why = ogc_invalidity(mp);
    const MP norm = reference_boolean(kUnion, rings_of(mp), {}, kEvenOdd, kEvenOdd);
    (why.empty() ? valid : invalid)++;
    EXPECT_EQ(why.empty(), norm == canon) << iter << " '" << why << "'\n"
                                          << str(mp) << "\n"
                                          << str(norm);
    if (why.empty()) {
      const std::optional<MP> same = cgal_boolean_set_operation(kUnion, mp, {});
      ASSERT_TRUE(same.has_value());
      EXPECT_EQ(str(*same), str(canon)) << iter;
    }
  }
  // Both outcomes are exercised.
  EXPECT_GT(valid, 20);
  EXPECT_GT(invalid, 100);
}

// Coordinates beyond what CGAL's double-interval filters take (the fuzz
// finding fuzz_polygon_clip-crash-0eeba442: one near 3.2e178 next to others
// of 1e12 made CGAL's arrangement assert or crash): the oracle scales by a
// power of two and back. Its answer equals clipkit's exact Boolean operation,
// and scaling every input by 2^600 or 2^-600 scales the answer exactly.
TEST(BooleanOracle, HugeCoordinatesAreScaledAndTheAnswerIsExact) {
  const Rational huge(mpz_class(
      "32418090321499858970447478002660091728354488615906005064872581207318525089253032731812300"
      "35597240026735830046115060848620050304690386284127325489848665781102913045834690465890304"
      "0"));
  Rational x3(mpz_class("322678000000000000"), mpz_class(322681));
  Rational y3(mpz_class("-933695000000000000"), mpz_class(262153));
  x3.canonicalize();
  y3.canonicalize();
  const Rings a{Ring<Rational>{P{0, -2}, P{0, -2}, P{-3, huge}, P{x3, y3}},
                R({{0, 3}, {-3, 3}, {3, -2}})};
  const Rings b{box(-3, -2, 3, 3)};
  const MP ref = reference_boolean(kInter, a, b, kEvenOdd, kEvenOdd);
  ASSERT_FALSE(ref.empty());
  const auto mine = boolean_op<ExactKernel>(kInter, std::span<const Ring<Rational>>(a),
                                            std::span<const Ring<Rational>>(b), BooleanOptions{});
  EXPECT_EQ(ref, mine.polygons);
  EXPECT_EQ(reference_boolean_area(kInter, a, b, kEvenOdd, kEvenOdd),
            area<ExactKernel>(mine.polygons));
  for (const long s : {600L, -600L}) {
    const Rational f = s > 0 ? Rational(mpz_class(1) << s) : 1 / Rational(mpz_class(1) << -s);
    auto scale_rings = [&f](Rings rs) {
      for (auto& r : rs)
        for (auto& q : r) q.x *= f, q.y *= f;
      return rs;
    };
    const MP big = reference_boolean(kInter, scale_rings(a), scale_rings(b), kEvenOdd, kEvenOdd);
    EXPECT_EQ(oracle::rings_of(big), scale_rings(oracle::rings_of(ref))) << "scale 2^" << s;
  }
}

}  // namespace
}  // namespace clipkit::oracle
