// The exact raster-coverage oracle (oracle/raster_oracle.hpp): pictures small
// enough to check by hand that pin the tie rule of raster/fill.hpp, and a
// cross-check against the crossing count that the perturbation implies.
//
// Reading the perturbation. s' = s + (eps, sigma * eps^2), sigma = +1 for
// bottom_left and -1 for top_left. Against an edge through s, s' sits on the
// side that d = (1, sigma * eps) points to: to the right of a non-horizontal
// edge (eps dominates eps^2), above a horizontal one for bottom_left and below
// it for top_left. At a vertex, s' is in the wedge holding the direction just
// above (bottom_left) or just below (top_left) the +x axis.
#include <gtest/gtest.h>

#include <algorithm>

#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "clipkit/oracle/raster_oracle.hpp"

namespace clipkit::oracle {
namespace {

using raster::CoverageMask;
using raster::FillRule;
using raster::TieRule;
using Rings = std::vector<Ring<Rational>>;

constexpr TieRule kBL = TieRule::bottom_left;
constexpr TieRule kTL = TieRule::top_left;

// Coordinates given as doubles are dyadic (1.5, 3.75, ...), so exact.
Ring<Rational> ring(std::initializer_list<std::pair<double, double>> pts) {
  Ring<Rational> r;
  for (auto [x, y] : pts) r.push_back({Rational(x), Rational(y)});
  return r;
}
// k / 2, canonical (mpq_class(k, 2) alone is not reduced).
Rational half(int k) {
  Rational r(k, 2);
  r.canonicalize();
  return r;
}
Point2<Rational> pt(double x, double y) {
  return {Rational(x), Rational(y)};
}
Ring<Rational> box(double x0, double y0, double x1, double y1) {  // counter-clockwise
  return ring({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

// The mask as text, top row first ('#' covered, '.' not), rows joined by '\n'.
std::string picture(const CoverageMask& m, int width, int height) {
  std::string s;
  for (int j = height - 1; j >= 0; --j) {
    for (int i = 0; i < width; ++i)
      s += m[static_cast<std::size_t>(j * width + i)] != 0 ? '#' : '.';
    if (j > 0) s += '\n';
  }
  return s;
}
std::string picture_of(const Rings& rings, int width, int height, FillRule rule, TieRule tie) {
  return picture(exact_coverage(rings, width, height, rule, tie), width, height);
}
bool covered(const CoverageMask& m, int width, int i, int j) {
  return m[static_cast<std::size_t>(j * width + i)] != 0;
}

// The square [1.5, 5.5]^2: its edges run through the pixel centres of
// columns 1 and 5 and rows 1 and 5.
const Rings kSquare{box(1.5, 1.5, 5.5, 5.5)};

// bottom_left: s' = (x + eps, y + eps^2) is inside iff 1.5 <= x < 5.5 and
// 1.5 <= y < 5.5: left and bottom edges in, right and top edges out, so
// pixels i, j in 1..4.
TEST(RasterOracle, SquareBottomLeft) {
  EXPECT_EQ(picture_of(kSquare, 8, 8, FillRule::nonzero, kBL),
            "........\n"
            "........\n"
            "........\n"
            ".####...\n"
            ".####...\n"
            ".####...\n"
            ".####...\n"
            "........");
}

// top_left: s' = (x + eps, y - eps^2) is inside iff 1.5 <= x < 5.5 and
// 1.5 < y <= 5.5: i in 1..4, j in 2..5.
TEST(RasterOracle, SquareTopLeft) {
  EXPECT_EQ(picture_of(kSquare, 8, 8, FillRule::nonzero, kTL),
            "........\n"
            "........\n"
            ".####...\n"
            ".####...\n"
            ".####...\n"
            ".####...\n"
            "........\n"
            "........");
}

// Samples on the square's boundary, one by one (walking point location).
TEST(RasterOracle, PerturbedWindingOnHorizontalEdges) {
  // Bottom edge y = 1.5: s' moves up (inside) for bottom_left, down for top_left.
  EXPECT_EQ(perturbed_winding(kSquare, pt(3.5, 1.5), kBL), 1);
  EXPECT_EQ(perturbed_winding(kSquare, pt(3.5, 1.5), kTL), 0);
  // Top edge y = 5.5: the other way round.
  EXPECT_EQ(perturbed_winding(kSquare, pt(3.5, 5.5), kBL), 0);
  EXPECT_EQ(perturbed_winding(kSquare, pt(3.5, 5.5), kTL), 1);
  // Off-centre points of the edges behave the same (the rule is about the
  // point, not about pixel centres).
  EXPECT_EQ(perturbed_winding(kSquare, pt(1.75, 1.5), kBL), 1);
  EXPECT_EQ(perturbed_winding(kSquare, pt(5.25, 5.5), kTL), 1);
}

TEST(RasterOracle, PerturbedWindingOnVerticalEdges) {
  // s' moves right by eps under both rules: the left edge x = 1.5 is in and
  // the right edge x = 5.5 is out.
  for (TieRule tie : {kBL, kTL}) {
    EXPECT_EQ(perturbed_winding(kSquare, pt(1.5, 3.5), tie), 1);
    EXPECT_EQ(perturbed_winding(kSquare, pt(5.5, 3.5), tie), 0);
    EXPECT_EQ(perturbed_winding(kSquare, pt(1.5, 2.25), tie), 1);
  }
}

TEST(RasterOracle, PerturbedWindingAtVertices) {
  // Only the corner whose interior wedge holds the direction just above +x
  // (bottom_left: the lower-left corner, wedge [0, 90 degrees]) or just
  // below it (top_left: the upper-left corner, wedge [270, 360 degrees]).
  EXPECT_EQ(perturbed_winding(kSquare, pt(1.5, 1.5), kBL), 1);
  EXPECT_EQ(perturbed_winding(kSquare, pt(5.5, 1.5), kBL), 0);
  EXPECT_EQ(perturbed_winding(kSquare, pt(5.5, 5.5), kBL), 0);
  EXPECT_EQ(perturbed_winding(kSquare, pt(1.5, 5.5), kBL), 0);
  EXPECT_EQ(perturbed_winding(kSquare, pt(1.5, 1.5), kTL), 0);
  EXPECT_EQ(perturbed_winding(kSquare, pt(5.5, 1.5), kTL), 0);
  EXPECT_EQ(perturbed_winding(kSquare, pt(5.5, 5.5), kTL), 0);
  EXPECT_EQ(perturbed_winding(kSquare, pt(1.5, 5.5), kTL), 1);
  // Strictly inside and outside, far from every edge.
  EXPECT_EQ(perturbed_winding(kSquare, pt(3, 3), kBL), 1);
  EXPECT_EQ(perturbed_winding(kSquare, pt(0, 3), kBL), 0);
  EXPECT_EQ(perturbed_winding(kSquare, pt(100, -7), kTL), 0);
}

// A slanted edge sends s' to its right whichever way it runs, and a vertex
// whose edges leave at 45 and 135 degrees (an apex pointing down) keeps the
// directions around +x outside.
TEST(RasterOracle, PerturbedWindingOnSlantedEdgesAndApex) {
  // Triangle (2, 0), (4, 2), (0, 2): the edge (2, 0)-(4, 2) is a right edge,
  // (0, 2)-(2, 0) a left edge.
  const Rings tri{ring({{2, 0}, {4, 2}, {0, 2}})};
  for (TieRule tie : {kBL, kTL}) {
    EXPECT_EQ(perturbed_winding(tri, pt(3, 1), tie), 0);  // on the right edge
    EXPECT_EQ(perturbed_winding(tri, pt(1, 1), tie), 1);  // on the left edge
    EXPECT_EQ(perturbed_winding(tri, pt(2, 0), tie), 0);  // apex: wedge (45, 135)
  }
  // The top edge y = 2 (horizontal, interior below) is a top edge.
  EXPECT_EQ(perturbed_winding(tri, pt(2, 2), kBL), 0);
  EXPECT_EQ(perturbed_winding(tri, pt(2, 2), kTL), 1);
  // Its left end (0, 2) has edges along +x and towards (2, 0) at -45
  // degrees: the interior wedge is (-45, 0), just below +x.
  EXPECT_EQ(perturbed_winding(tri, pt(0, 2), kBL), 0);
  EXPECT_EQ(perturbed_winding(tri, pt(0, 2), kTL), 1);
  // Its right end (4, 2): edges along -x and towards (2, 0) at 225 degrees;
  // the interior wedge (180, 225) is nowhere near +x.
  EXPECT_EQ(perturbed_winding(tri, pt(4, 2), kBL), 0);
  EXPECT_EQ(perturbed_winding(tri, pt(4, 2), kTL), 0);
}

// Two counter-clockwise triangles tiling the square along the diagonal
// y = x. On the diagonal, s' = (x + eps, x + sigma * eps^2) has y' - x' =
// -eps + sigma * eps^2 < 0: below the diagonal, in the lower-right triangle,
// under both rules. Pixel (3, 3) has its centre on the diagonal; pixel (1, 1)
// has it at the shared vertex (1.5, 1.5), where s' is above the bottom edge
// only for bottom_left.
TEST(RasterOracle, TwoTrianglesShareTheDiagonal) {
  const Rings lower_right{ring({{1.5, 1.5}, {5.5, 1.5}, {5.5, 5.5}})};
  const Rings upper_left{ring({{1.5, 1.5}, {5.5, 5.5}, {1.5, 5.5}})};
  EXPECT_EQ(picture_of(lower_right, 8, 8, FillRule::nonzero, kBL),
            "........\n"
            "........\n"
            "........\n"
            "....#...\n"
            "...##...\n"
            "..###...\n"
            ".####...\n"
            "........");
  EXPECT_EQ(picture_of(upper_left, 8, 8, FillRule::nonzero, kBL),
            "........\n"
            "........\n"
            "........\n"
            ".###....\n"
            ".##.....\n"
            ".#......\n"
            "........\n"
            "........");
  EXPECT_EQ(perturbed_winding(lower_right, pt(3.5, 3.5), kBL), 1);
  EXPECT_EQ(perturbed_winding(upper_left, pt(3.5, 3.5), kBL), 0);
  EXPECT_EQ(perturbed_winding(lower_right, pt(1.5, 1.5), kBL), 1);
  EXPECT_EQ(perturbed_winding(upper_left, pt(1.5, 1.5), kBL), 0);
  EXPECT_EQ(perturbed_winding(lower_right, pt(3.5, 3.5), kTL), 1);
  EXPECT_EQ(perturbed_winding(upper_left, pt(3.5, 3.5), kTL), 0);
  EXPECT_EQ(perturbed_winding(lower_right, pt(1.5, 1.5), kTL), 0);
  EXPECT_EQ(perturbed_winding(upper_left, pt(1.5, 1.5), kTL), 0);
  // Abutting polygons: the coverages are disjoint and their union is the
  // square's (the winding numbers add), under both rules.
  for (TieRule tie : {kBL, kTL}) {
    const CoverageMask a = exact_coverage(lower_right, 8, 8, FillRule::nonzero, tie);
    const CoverageMask b = exact_coverage(upper_left, 8, 8, FillRule::nonzero, tie);
    const CoverageMask sq = exact_coverage(kSquare, 8, 8, FillRule::nonzero, tie);
    for (std::size_t k = 0; k < sq.size(); ++k) {
      EXPECT_FALSE(a[k] != 0 && b[k] != 0) << "pixel " << k;
      EXPECT_EQ(a[k] != 0 || b[k] != 0, sq[k] != 0) << "pixel " << k;
    }
    Rings both = lower_right;
    both.push_back(upper_left[0]);
    EXPECT_EQ(exact_coverage(both, 8, 8, FillRule::even_odd, tie), sq);
  }
}

// Pentagram: the five vertices of a pentagon (centre (8.5, 8.5), radius
// about 8, rounded to quarters) visited 0, 2, 4, 1, 3. The ring turns twice
// counter-clockwise: the inner pentagon winds 2, the five tips wind 1. Along
// row y = 8.5 the edges cross at x ~ 4.40 and 5.88 (both running down, +1
// each when left of the sample) and at 11.12 and 12.60 (running up), so the
// centre pixel (8, 8) has winding 2; the tip sample (8.5, 14.5) is only
// right of the edge 0 -> 2 (x ~ 7.84, down): winding 1.
TEST(RasterOracle, PentagramCentre) {
  const Rings star{ring({{8.5, 16.5}, {3.75, 2}, {16, 11}, {1, 11}, {13.25, 2}})};
  EXPECT_EQ(perturbed_winding(star, pt(8.5, 8.5), kBL), 2);
  EXPECT_EQ(perturbed_winding(star, pt(8.5, 14.5), kBL), 1);
  const CoverageMask eo = exact_coverage(star, 17, 17, FillRule::even_odd, kBL);
  const CoverageMask nz = exact_coverage(star, 17, 17, FillRule::nonzero, kBL);
  const CoverageMask pos = exact_coverage(star, 17, 17, FillRule::positive, kBL);
  const CoverageMask neg = exact_coverage(star, 17, 17, FillRule::negative, kBL);
  EXPECT_FALSE(covered(eo, 17, 8, 8));
  EXPECT_TRUE(covered(nz, 17, 8, 8));
  EXPECT_TRUE(covered(eo, 17, 8, 14));
  EXPECT_TRUE(covered(nz, 17, 8, 14));
  EXPECT_EQ(pos, nz);  // nothing winds negatively
  EXPECT_EQ(neg, CoverageMask(17 * 17, 0));
}

// A clockwise square winds -1 inside: covered under negative, nonzero and
// even_odd, not under positive. The tie rule does not depend on orientation.
TEST(RasterOracle, ClockwiseSquareWindsMinusOne) {
  const Rings cw{ring({{1.5, 1.5}, {1.5, 5.5}, {5.5, 5.5}, {5.5, 1.5}})};
  EXPECT_EQ(perturbed_winding(cw, pt(3.5, 3.5), kBL), -1);
  EXPECT_EQ(perturbed_winding(cw, pt(1.5, 1.5), kBL), -1);  // lower-left corner
  EXPECT_EQ(perturbed_winding(cw, pt(3.5, 5.5), kTL), -1);  // top edge
  EXPECT_EQ(perturbed_winding(cw, pt(5.5, 3.5), kTL), 0);   // right edge
  for (TieRule tie : {kBL, kTL}) {
    const CoverageMask ccw = exact_coverage(kSquare, 8, 8, FillRule::nonzero, tie);
    EXPECT_EQ(exact_coverage(cw, 8, 8, FillRule::negative, tie), ccw);
    EXPECT_EQ(exact_coverage(cw, 8, 8, FillRule::nonzero, tie), ccw);
    EXPECT_EQ(exact_coverage(cw, 8, 8, FillRule::even_odd, tie), ccw);
    EXPECT_EQ(exact_coverage(cw, 8, 8, FillRule::positive, tie), CoverageMask(64, 0));
    EXPECT_EQ(exact_coverage(kSquare, 8, 8, FillRule::negative, tie), CoverageMask(64, 0));
  }
}

// The square again with consecutive repeats, a repeated closing vertex and
// collinear vertices on pixel centres ((3.5, 1.5) on the bottom edge, (5.5,
// 3.5) on the right edge): the same region and the same coverage. The
// collinear vertex (3.5, 1.5) has edges along -x and +x and the interior
// above: bottom_left takes it (d just above +x), top_left does not;
// (5.5, 3.5) has edges along -y and +y and the interior on the left: out.
TEST(RasterOracle, RepeatedAndCollinearVertices) {
  const Rings messy{ring({{1.5, 1.5},
                          {1.5, 1.5},
                          {3.5, 1.5},
                          {5.5, 1.5},
                          {5.5, 3.5},
                          {5.5, 3.5},
                          {5.5, 5.5},
                          {1.5, 5.5},
                          {1.5, 1.5}})};
  for (TieRule tie : {kBL, kTL})
    for (FillRule rule : {FillRule::even_odd, FillRule::nonzero, FillRule::positive})
      EXPECT_EQ(exact_coverage(messy, 8, 8, rule, tie), exact_coverage(kSquare, 8, 8, rule, tie));
  EXPECT_EQ(perturbed_winding(messy, pt(3.5, 1.5), kBL), 1);
  EXPECT_EQ(perturbed_winding(messy, pt(3.5, 1.5), kTL), 0);
  EXPECT_EQ(perturbed_winding(messy, pt(5.5, 3.5), kBL), 0);
  EXPECT_EQ(perturbed_winding(messy, pt(5.5, 3.5), kTL), 0);
}

// A ring folding back and forth along y = x / 2, in the edge (4, 2)-(8, 4)
// of a triangle ring given first: overlaps that begin inside other segments,
// which CGAL 5.5's sweep mishandles (it aborts with assertions on); the
// oracle cuts them apart first (oracle/src/overlap_free.hpp). The folds net
// cover the line from (6, 3) to E = (7.3125, 3.65625) once, so they wind like
// the triangle (6, 3), E, (2, 6), on the line too.
TEST(RasterOracle, RingFoldingAlongAnotherRingsEdge) {
  const Ring<Rational> base = ring({{2, 6}, {4, 2}, {8, 4}});
  const Rings folds{base, ring({{6, 3},
                                {8, 4},
                                {7, 3.5},
                                {7.5, 3.75},
                                {7.25, 3.625},
                                {7.375, 3.6875},
                                {7.3125, 3.65625},
                                {2, 6}})};
  const Rings triangle{base, ring({{6, 3}, {7.3125, 3.65625}, {2, 6}})};
  for (TieRule tie : {kBL, kTL})
    for (FillRule rule : {FillRule::even_odd, FillRule::nonzero, FillRule::positive})
      EXPECT_EQ(exact_coverage(folds, 10, 8, rule, tie),
                exact_coverage(triangle, 10, 8, rule, tie));
  const CoverageMask odd = exact_coverage(folds, 10, 8, FillRule::even_odd, kBL);
  EXPECT_GT(std::count_if(odd.begin(), odd.end(), [](auto c) { return c != 0; }), 3);
  for (TieRule tie : {kBL, kTL})
    for (const auto& on_line : {pt(7.75, 3.875), pt(6.5, 3.25), pt(5, 2.5)})
      EXPECT_EQ(perturbed_winding(folds, on_line, tie), perturbed_winding(triangle, on_line, tie));
  // Both perturbations leave the line (slope 1/2) below it, outside both.
  EXPECT_EQ(perturbed_winding(folds, pt(7.75, 3.875), kTL), 0);
  EXPECT_EQ(perturbed_winding(folds, pt(7.75, 4), kTL), 1);
}

// Zero-area rings wind 0 everywhere, on their edges and vertices included:
// each edge is covered by segments running both ways, which cancel. Empty
// rings and rings of one (possibly repeated) vertex have no edges at all.
TEST(RasterOracle, ZeroAreaAndTinyRings) {
  const Rings flat{
      ring({{1.5, 1.5}, {5.5, 5.5}}),                          // there and back
      ring({{1.5, 3.5}, {3.5, 3.5}, {6.5, 3.5}}),              // collinear triangle
      ring({{2.5, 0.5}, {2.5, 6.5}, {2.5, 2.5}, {2.5, 6.5}}),  // back and forth on x = 2.5
      ring({}),                                                // empty
      ring({{4.5, 4.5}}),                                      // a single vertex
      ring({{0.5, 6.5}, {0.5, 6.5}, {0.5, 6.5}}),              // one repeated vertex
  };
  for (TieRule tie : {kBL, kTL}) {
    for (FillRule rule :
         {FillRule::even_odd, FillRule::nonzero, FillRule::positive, FillRule::negative})
      EXPECT_EQ(exact_coverage(flat, 8, 8, rule, tie), CoverageMask(64, 0));
    EXPECT_EQ(perturbed_winding(flat, pt(3.5, 3.5), tie), 0);  // where two rings cross
    EXPECT_EQ(perturbed_winding(flat, pt(1.5, 1.5), tie), 0);  // antenna end (degree 1)
    EXPECT_EQ(perturbed_winding(flat, pt(2.5, 4.5), tie), 0);  // on a doubled edge
  }
  // Added to the square, they change nothing.
  Rings sq_and_flat = flat;
  sq_and_flat.push_back(kSquare[0]);
  for (TieRule tie : {kBL, kTL})
    EXPECT_EQ(exact_coverage(sq_and_flat, 8, 8, FillRule::even_odd, tie),
              exact_coverage(kSquare, 8, 8, FillRule::even_odd, tie));
  EXPECT_EQ(exact_coverage({}, 3, 2, FillRule::nonzero, kBL), CoverageMask(6, 0));
  EXPECT_EQ(perturbed_winding({}, pt(0, 0), kBL), 0);
}

// Four unit-ish squares [1.5, 3.5] / [3.5, 5.5] in x and y meet at (3.5,
// 3.5), the centre of pixel (3, 3): there eight segments (two per direction,
// four directions) meet. s' = (3.5 + eps, 3.5 + sigma eps^2) lies in the
// upper-right square for bottom_left and in the lower-right one for top_left,
// so pixel (3, 3) goes to exactly one of the four.
TEST(RasterOracle, FourSquaresMeetAtAPixelCentre) {
  const Ring<Rational> ll = box(1.5, 1.5, 3.5, 3.5), lr = box(3.5, 1.5, 5.5, 3.5),
                       ul = box(1.5, 3.5, 3.5, 5.5), ur = box(3.5, 3.5, 5.5, 5.5);
  EXPECT_EQ(perturbed_winding({ur}, pt(3.5, 3.5), kBL), 1);
  EXPECT_EQ(perturbed_winding({ll}, pt(3.5, 3.5), kBL), 0);
  EXPECT_EQ(perturbed_winding({lr}, pt(3.5, 3.5), kBL), 0);
  EXPECT_EQ(perturbed_winding({ul}, pt(3.5, 3.5), kBL), 0);
  EXPECT_EQ(perturbed_winding({lr}, pt(3.5, 3.5), kTL), 1);
  EXPECT_EQ(perturbed_winding({ur}, pt(3.5, 3.5), kTL), 0);
  EXPECT_EQ(perturbed_winding({ll}, pt(3.5, 3.5), kTL), 0);
  EXPECT_EQ(perturbed_winding({ul}, pt(3.5, 3.5), kTL), 0);
  for (TieRule tie : {kBL, kTL}) {
    // All four together tile the big square: each pixel once, winding 1.
    const std::vector<int> w = perturbed_windings({ll, lr, ul, ur}, 8, 8, tie);
    const CoverageMask sq = exact_coverage(kSquare, 8, 8, FillRule::nonzero, tie);
    for (std::size_t k = 0; k < w.size(); ++k) EXPECT_EQ(w[k], sq[k] != 0 ? 1 : 0);
    int owners = 0;
    for (const auto& r : {ll, lr, ul, ur})
      owners += covered(exact_coverage({r}, 8, 8, FillRule::nonzero, tie), 8, 3, 3) ? 1 : 0;
    EXPECT_EQ(owners, 1);
  }
  // Two squares touching only at the corner (3.5, 3.5): the lower-left and
  // upper-right pair owns pixel (3, 3) under bottom_left (through the
  // upper-right square) but not under top_left (s' is then in the empty
  // lower-right quadrant); the other diagonal pair the other way round.
  EXPECT_TRUE(covered(exact_coverage({ll, ur}, 8, 8, FillRule::nonzero, kBL), 8, 3, 3));
  EXPECT_FALSE(covered(exact_coverage({ll, ur}, 8, 8, FillRule::nonzero, kTL), 8, 3, 3));
  EXPECT_FALSE(covered(exact_coverage({lr, ul}, 8, 8, FillRule::nonzero, kBL), 8, 3, 3));
  EXPECT_TRUE(covered(exact_coverage({lr, ul}, 8, 8, FillRule::nonzero, kTL), 8, 3, 3));
}

// A bow tie (1.5, 1.5), (5.5, 5.5), (5.5, 1.5), (1.5, 5.5) crosses itself at
// (3.5, 3.5), a vertex of the arrangement that is no input vertex. The right
// lobe is traversed clockwise (winding -1), the left one counter-clockwise
// (+1). The four edges leave the crossing at 45, 135, 225 and 315 degrees;
// the directions around +x are in the wedge (315, 45): the right lobe.
TEST(RasterOracle, BowTieCrossingAtAPixelCentre) {
  const Rings bow{ring({{1.5, 1.5}, {5.5, 5.5}, {5.5, 1.5}, {1.5, 5.5}})};
  EXPECT_EQ(perturbed_winding(bow, pt(3.5, 3.5), kBL), -1);
  EXPECT_EQ(perturbed_winding(bow, pt(3.5, 3.5), kTL), -1);
  EXPECT_EQ(perturbed_winding(bow, pt(2.5, 3.5), kBL), 1);
  EXPECT_EQ(perturbed_winding(bow, pt(4.5, 3.5), kBL), -1);
  EXPECT_EQ(picture_of(bow, 8, 8, FillRule::positive, kBL),
            "........\n"
            "........\n"
            "........\n"
            ".#......\n"
            ".##.....\n"
            ".#......\n"
            "........\n"
            "........");
  EXPECT_EQ(picture_of(bow, 8, 8, FillRule::negative, kBL),
            "........\n"
            "........\n"
            "........\n"
            "....#...\n"
            "...##...\n"
            "....#...\n"
            "........\n"
            "........");
}

TEST(RasterOracle, FramebufferSizeLimits) {
  EXPECT_THROW(exact_coverage(kSquare, 0, 8, FillRule::nonzero, kBL), std::invalid_argument);
  EXPECT_THROW(exact_coverage(kSquare, 8, 0, FillRule::nonzero, kBL), std::invalid_argument);
  EXPECT_THROW(exact_coverage(kSquare, 4097, 1, FillRule::nonzero, kBL), std::invalid_argument);
  EXPECT_THROW(perturbed_windings(kSquare, 1, -3, kBL), std::invalid_argument);
  EXPECT_EQ(exact_coverage(kSquare, 4096, 1, FillRule::nonzero, kBL).size(), 4096u);
  EXPECT_EQ(exact_coverage(kSquare, 1, 1, FillRule::nonzero, kBL), CoverageMask(1, 0));
}

// Geometry crossing the framebuffer's border: only the samples inside count.
TEST(RasterOracle, RingsBeyondTheFramebuffer) {
  const Rings big{box(-10, -10, 2.5, 1.5)};
  EXPECT_EQ(picture_of(big, 4, 3, FillRule::nonzero, kBL),
            "....\n"
            "....\n"
            "##..");
  EXPECT_EQ(picture_of(big, 4, 3, FillRule::nonzero, kTL),
            "....\n"
            "##..\n"
            "##..");
}

// An independent reference: with s' = (sx + eps, sy + sigma eps^2), the
// horizontal ray from s' towards -x meets a non-horizontal edge iff the edge
// spans sy half-open (y_lo <= sy < y_hi for bottom_left, y_lo < sy <= y_hi
// for top_left) and the edge's x at sy is <= sx (eps beats the eps^2 tilt);
// an edge running down adds +1, one running up -1. Horizontal edges never
// count.
int crossing_count_winding(const Rings& rings, const Point2<Rational>& s, TieRule tie) {
  int w = 0;
  for (const auto& r : rings) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      const Point2<Rational>& a = r[k];
      const Point2<Rational>& b = r[(k + 1) % r.size()];
      if (a.y == b.y) continue;
      const bool down = a.y > b.y;
      const Rational& lo = down ? b.y : a.y;
      const Rational& hi = down ? a.y : b.y;
      const bool spans =
          tie == TieRule::bottom_left ? (lo <= s.y && s.y < hi) : (lo < s.y && s.y <= hi);
      if (!spans) continue;
      const Rational x = a.x + (s.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (x <= s.x) w += down ? 1 : -1;
    }
  }
  return w;
}

// Random rings on the half-integer grid of an 8 x 8 framebuffer: vertices on
// pixel centres and pixel corners, horizontal, vertical and overlapping
// edges, repeats, self-intersections and crossings at pixel centres galore.
TEST(RasterOracle, MatchesCrossingCountOnRandomGridRings) {
  std::mt19937 rng(20261216);
  std::uniform_int_distribution<int> coord(0, 16), nrings(1, 3), nverts(0, 7);
  for (int c = 0; c < 150; ++c) {
    Rings rings(static_cast<std::size_t>(nrings(rng)));
    for (auto& r : rings) {
      const int n = nverts(rng);
      for (int k = 0; k < n; ++k) r.push_back({half(coord(rng)), half(coord(rng))});
    }
    for (TieRule tie : {kBL, kTL}) {
      const std::vector<int> w = perturbed_windings(rings, 8, 8, tie);
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) {
          const Point2<Rational> s{half(2 * i + 1), half(2 * j + 1)};
          const int want = crossing_count_winding(rings, s, tie);
          ASSERT_EQ(w[static_cast<std::size_t>(j * 8 + i)], want)
              << "case " << c << " pixel " << i << "," << j;
          if (c < 10) {
            ASSERT_EQ(perturbed_winding(rings, s, tie), want);
          }
        }
      // Samples anywhere on the half-integer grid (on vertices, edges, pixel
      // corners) through the single-point path.
      for (int k = 0; k < 8; ++k) {
        const Point2<Rational> s{half(coord(rng)), half(coord(rng))};
        ASSERT_EQ(perturbed_winding(rings, s, tie), crossing_count_winding(rings, s, tie))
            << "case " << c;
      }
      const CoverageMask eo = exact_coverage(rings, 8, 8, FillRule::even_odd, tie);
      for (std::size_t k = 0; k < w.size(); ++k) ASSERT_EQ(eo[k], (w[k] & 1) ? 1 : 0);
    }
  }
}

}  // namespace
}  // namespace clipkit::oracle
