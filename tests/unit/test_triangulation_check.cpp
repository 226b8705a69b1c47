// The exact triangulation validity checker (oracle/triangulation_check.hpp):
// accepts correct triangulations (a square, a square with a hole) and names
// each kind of defect: a clockwise or zero-area triangle, an overlap, a
// triangle outside the region, a gap (area), a T-junction, an uncovered
// boundary edge, a triangle crossing the boundary.
#include "clipkit/oracle/triangulation_check.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace {

using clipkit::Rational;
using clipkit::Ring;
using P = clipkit::Point2<Rational>;
using T = std::array<std::uint32_t, 3>;
using clipkit::oracle::check_triangulation;

std::string verdict(const std::vector<P>& v, const std::vector<T>& t,
                    const std::vector<Ring<Rational>>& b, const Rational& area) {
  const auto r = check_triangulation(v, t, b, area);
  return r ? *r : "ok";
}

// The unit square 0..2 as two triangles.
const std::vector<P> kSquare = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
const std::vector<Ring<Rational>> kSquareRing = {{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};

TEST(TriangulationCheck, AcceptsTheSquare) {
  EXPECT_EQ(verdict(kSquare, {{0, 1, 2}, {0, 2, 3}}, kSquareRing, 4), "ok");
}

TEST(TriangulationCheck, AcceptsASquareWithAHole) {
  // Outer 0..3, hole 1..2: eight triangles around the hole.
  const std::vector<P> v = {{0, 0}, {3, 0}, {3, 3}, {0, 3}, {1, 1}, {2, 1}, {2, 2}, {1, 2}};
  const std::vector<Ring<Rational>> rings = {{{0, 0}, {3, 0}, {3, 3}, {0, 3}},
                                             {{1, 1}, {1, 2}, {2, 2}, {2, 1}}};
  const std::vector<T> t = {{0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5},
                            {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  EXPECT_EQ(verdict(v, t, rings, 8), "ok");
  // Filling the hole too: outside the region.
  std::vector<T> filled = t;
  filled.push_back({4, 5, 6});
  EXPECT_NE(verdict(v, filled, rings, 8).find("outside the region"), std::string::npos);
}

TEST(TriangulationCheck, NamesEveryDefect) {
  // Clockwise.
  EXPECT_NE(verdict(kSquare, {{0, 2, 1}, {0, 2, 3}}, kSquareRing, 4).find("counter-clockwise"),
            std::string::npos);
  // Zero area.
  std::vector<P> v = kSquare;
  v.push_back({1, 1});
  EXPECT_NE(verdict(v, {{0, 4, 2}}, kSquareRing, 4).find("positive area"), std::string::npos);
  // Overlap: both diagonals' triangles.
  EXPECT_NE(verdict(kSquare, {{0, 1, 2}, {0, 2, 3}, {0, 1, 3}}, kSquareRing, 4).find("overlap"),
            std::string::npos);
  // A gap: one triangle only.
  EXPECT_NE(verdict(kSquare, {{0, 1, 2}}, kSquareRing, 4).find("area"), std::string::npos);
  // T-junction: (1, 1) on the diagonal of one side, a vertex of the other.
  EXPECT_NE(verdict(v, {{0, 1, 2}, {0, 4, 3}, {4, 2, 3}}, kSquareRing, 4).find("T-junction"),
            std::string::npos);
  // Out of range.
  EXPECT_NE(verdict(kSquare, {{0, 1, 7}}, kSquareRing, 4).find("out of range"), std::string::npos);
  // A triangle crossing the boundary (a region: the square minus nothing, but
  // the triangle pokes out).
  std::vector<P> w = kSquare;
  w.push_back({3, 1});
  EXPECT_NE(verdict(w, {{0, 4, 2}, {0, 2, 3}}, kSquareRing, 4).find("crosses the interior"),
            std::string::npos);
  // A vertex on a boundary edge used by both triangles at it is fine (no
  // T-junction: it is an endpoint of every triangle edge through it).
  std::vector<P> u = kSquare;
  u.push_back({1, 0});
  const std::string r = verdict(u, {{0, 4, 3}, {4, 1, 2}, {4, 2, 3}}, kSquareRing, 4);
  EXPECT_EQ(r, "ok");
  // A region of two parts, one not triangulated: the area differs.
  const std::vector<Ring<Rational>> two = {{{0, 0}, {2, 0}, {2, 2}, {0, 2}},
                                           {{4, 0}, {5, 0}, {5, 1}}};
  EXPECT_NE(verdict(kSquare, {{0, 1, 2}, {0, 2, 3}}, two, Rational(9, 2)).find("area"),
            std::string::npos);
}

TEST(TriangulationCheck, UncoveredBoundaryEdge) {
  // A boundary with a zero-width spike outside the square: the area and the
  // triangles' placement hold, only check 6 fails (the spike's edges are not
  // triangle edges).
  const std::vector<Ring<Rational>> spike = {{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {{2, 0}, {3, 0}}};
  const auto r = verdict(kSquare, {{0, 1, 2}, {0, 2, 3}}, spike, 4);
  EXPECT_NE(r.find("not covered"), std::string::npos) << r;
  // A spike inside crosses a triangle: check 3.
  const std::vector<Ring<Rational>> inner = {{{0, 0}, {2, 0}, {2, 2}, {0, 2}},
                                             {{1, 1}, {1, Rational(3, 2)}}};
  const auto r2 = verdict(kSquare, {{0, 1, 2}, {0, 2, 3}}, inner, 4);
  EXPECT_NE(r2.find("crosses the interior"), std::string::npos) << r2;
}

}  // namespace
