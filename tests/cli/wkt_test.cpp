// clipkit::io WKT reading and writing (the library side of the CLI formats).
#include <gtest/gtest.h>

#include <string>

#include "clipkit/core/error.hpp"
#include "clipkit/io/wkt.hpp"

namespace {

using clipkit::InvalidInput;
using clipkit::Rational;
using namespace clipkit::io;

Rational q(long p, long d = 1) {
  Rational r(p, d);
  r.canonicalize();
  return r;
}

std::string error_of(const std::string& text) {
  try {
    parse_wkt(text, "line 3");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Wkt, ParsesEveryTypeAndRoundTrips) {
  const char* cases[] = {
      "POINT(1 2)",
      "POINT EMPTY",
      "LINESTRING(0 1/2, 1 1/2)",
      "LINESTRING EMPTY",
      "POLYGON((0 0, 4 0, 2 3, 0 0))",
      "POLYGON((0 0, 4 0, 0 4, 0 0), (1 1, 2 1, 1 2, 1 1))",
      "POLYGON EMPTY",
      "MULTIPOLYGON(((0 0, 1 0, 0 1, 0 0)), ((5 5, 6 5, 5 6, 5 5), (1/2 1/3, 1 1, 2 2, 1/2 1/3)))",
      "MULTIPOLYGON EMPTY",
  };
  for (const char* c : cases) EXPECT_EQ(format_wkt(parse_wkt(c)), c) << c;
}

TEST(Wkt, ExactDecimalsAndRationals) {
  const Geometry g = parse_wkt("  linestring ( -1.25 1e-3 ,2.5E+2\t-7/21 )  ");
  ASSERT_EQ(g.type, GeometryType::linestring);
  ASSERT_EQ(g.points.size(), 2u);
  EXPECT_EQ(g.points[0].x, q(-5, 4));
  EXPECT_EQ(g.points[0].y, q(1, 1000));
  EXPECT_EQ(g.points[1].x, q(250));
  EXPECT_EQ(g.points[1].y, q(-1, 3));
  EXPECT_EQ(format_wkt(g), "LINESTRING(-5/4 1/1000, 250 -1/3)");
  EXPECT_EQ(format_wkt(g, NumberStyle::decimal),
            "LINESTRING(-1.25 0.001, 250 -0.3333333333333333)");
}

TEST(Wkt, DoublesUseShortestRoundTrip) {
  const GeometryD g = make_linestring<double>({{0.1, -0.0}, {1e22, 1.0 / 3}});
  EXPECT_EQ(format_wkt(g), "LINESTRING(0.1 0, 1e+22 0.3333333333333333)");
  EXPECT_EQ(format_wkt(make_point<double>({2.5, -3})), "POINT(2.5 -3)");
  EXPECT_EQ(format_wkt(make_empty<double>(GeometryType::polygon)), "POLYGON EMPTY");
  EXPECT_EQ(format_wkt(make_polygon<double>({{{0, 0}, {1, 0}, {0, 1}, {0, 0}}})),
            "POLYGON((0 0, 1 0, 0 1, 0 0))");
}

TEST(Wkt, ErrorsNameTheColumn) {
  EXPECT_EQ(error_of(""),
            "line 3: column 1: expected a geometry type (POINT, LINESTRING, POLYGON "
            "or MULTIPOLYGON) but the text ended");
  EXPECT_EQ(error_of("CIRCLE(0 0)"),
            "line 3: column 1: unknown geometry type 'CIRCLE' (expected POINT, LINESTRING, "
            "POLYGON or MULTIPOLYGON)");
  EXPECT_EQ(error_of("POINT Z (0 0 0)"),
            "line 3: column 7: only 2D coordinates are supported ('Z' given)");
  EXPECT_EQ(error_of("POINT(0 0"), "line 3: column 10: expected ')' but the text ended");
  EXPECT_EQ(error_of("POINT(0)"),
            "line 3: column 8: expected a second coordinate (y) but found ')'");
  EXPECT_EQ(error_of("POINT(0 0 0)"),
            "line 3: column 11: expected ',' or ')' after the x y pair but found '0' (only 2D "
            "coordinates are supported)");
  EXPECT_EQ(error_of("POINT(0 abc)"),
            "line 3: column 9: invalid number 'abc': expected a decimal number such as -1.25e3 "
            "or a rational p/q");
  EXPECT_EQ(error_of("LINESTRING(0 0)"),
            "line 3: column 11: a LINESTRING needs at least 2 points (1 given)");
  EXPECT_EQ(error_of("LINESTRING(0 0; 1 1)"),
            "line 3: column 14: invalid number '0;': expected a decimal number such as -1.25e3 "
            "or a rational p/q");
  EXPECT_EQ(error_of("POLYGON((0 0, 1 0, 0 0))"),
            "line 3: column 9: a polygon ring needs at least 4 points (3 given)");
  EXPECT_EQ(error_of("POLYGON((0 0, 1 0, 1 1, 0 1))"),
            "line 3: column 9: polygon ring is not closed (its first point 0 0 differs from its "
            "last point 0 1)");
  EXPECT_EQ(error_of("POINT(0 0) POINT(1 1)"),
            "line 3: column 12: unexpected text after the geometry but found 'POINT'");
  EXPECT_EQ(error_of("POINT FULL"), "line 3: column 7: expected '(' or EMPTY but found 'FULL'");
  EXPECT_THROW(parse_wkt("MULTIPOLYGON((0 0, 1 0, 0 1, 0 0))"), InvalidInput);
}

}  // namespace
