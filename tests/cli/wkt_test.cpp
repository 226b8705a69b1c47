// clipkit::io WKT reading and writing (the library side of the CLI formats).
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "clipkit/core/error.hpp"
#include "clipkit/core/kernel.hpp"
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
  EXPECT_EQ(error_of("POLYGON((0 0))"),
            "line 3: column 9: a polygon ring needs at least 2 points, the last one repeating the "
            "first (1 given)");
  EXPECT_EQ(error_of("POLYGON((0 0, 1 0, 1 1, 0 1))"),
            "line 3: column 9: polygon ring is not closed (its first point 0 0 differs from its "
            "last point 0 1)");
  EXPECT_EQ(error_of("POINT(0 0) POINT(1 1)"),
            "line 3: column 12: unexpected text after the geometry but found 'POINT'");
  EXPECT_EQ(error_of("POINT FULL"), "line 3: column 7: expected '(' or EMPTY but found 'FULL'");
  EXPECT_THROW(parse_wkt("MULTIPOLYGON((0 0, 1 0, 0 1, 0 0))"), InvalidInput);
}

// ---- issue 17: hardening ----

std::string members_error(std::string_view text, MemberKinds kinds = MemberKinds::any) {
  try {
    parse_wkt_members(text, kinds, "A");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no error)";
}

std::string nested(std::size_t depth, const std::string& inner) {
  std::string s;
  for (std::size_t i = 0; i < depth; ++i) s += "GEOMETRYCOLLECTION(";
  s += inner;
  s.append(depth, ')');
  return s;
}

// Item 11: rings of 2 and 3 points are read (zero area, they contribute nothing).
TEST(Wkt, ReadsDegenerateRings) {
  const Geometry g = parse_wkt("POLYGON((0 0, 4 0, 0 4, 0 0), (1 1, 1 1), (0 0, 1 0, 0 0))");
  ASSERT_EQ(g.polygons.size(), 1u);
  ASSERT_EQ(g.polygons[0].rings.size(), 3u);
  EXPECT_EQ(g.polygons[0].rings[1].size(), 2u);
  EXPECT_EQ(g.polygons[0].rings[2].size(), 3u);
  EXPECT_EQ(format_wkt(g), "POLYGON((0 0, 4 0, 0 4, 0 0), (1 1, 1 1), (0 0, 1 0, 0 0))");
  EXPECT_EQ(error_of("POLYGON((0 0, 1 0))"),
            "line 3: column 9: polygon ring is not closed (its first point 0 0 differs from its "
            "last point 1 0)");
}

// Items 1 and 3: collections are flattened in one pass with an explicit stack.
TEST(WktMembers, FlattensCollections) {
  const auto ms = parse_wkt_members(
      "GEOMETRYCOLLECTION(POLYGON((0 0, 1 0, 0 1, 0 0)), GEOMETRYCOLLECTION EMPTY, "
      "GEOMETRYCOLLECTION(MULTILINESTRING((0 0, 1 1), EMPTY, (2 2, 3 3)), POINT(1 2)), "
      "POLYGON EMPTY)");
  ASSERT_EQ(ms.size(), 5u);
  EXPECT_EQ(ms[0].geometry.type, GeometryType::polygon);
  EXPECT_EQ(ms[0].label, "member 1: ");
  EXPECT_EQ(format_wkt(ms[1].geometry), "LINESTRING(0 0, 1 1)");
  EXPECT_EQ(ms[1].label, "member 3: member 1: ");
  EXPECT_EQ(format_wkt(ms[2].geometry), "LINESTRING(2 2, 3 3)");
  EXPECT_EQ(format_wkt(ms[3].geometry), "POINT(1 2)");
  EXPECT_EQ(ms[3].label, "member 3: member 2: ");
  EXPECT_EQ(format_wkt(ms[4].geometry), "POLYGON EMPTY");
  EXPECT_TRUE(parse_wkt_members("GEOMETRYCOLLECTION EMPTY").empty());
  EXPECT_TRUE(parse_wkt_members("MULTILINESTRING EMPTY").empty());
  EXPECT_EQ(members_error("GEOMETRYCOLLECTION(POLYGON EMPTY, POINT(0 0))", MemberKinds::polygons),
            "A: member 2: expected a POLYGON or a MULTIPOLYGON, got a POINT");
  EXPECT_EQ(members_error("MULTILINESTRING((0 0, 1 1))", MemberKinds::polygons),
            "A: expected a POLYGON or a MULTIPOLYGON, got a MULTILINESTRING");
  EXPECT_EQ(members_error("GEOMETRYCOLLECTION(POLYGON EMPTY, POLYGON((0 0, 1 x)))"),
            "A: member 2: column 51: invalid number 'x': expected a decimal number such as "
            "-1.25e3 or a rational p/q");
  EXPECT_EQ(members_error("GEOMETRYCOLLECTION(POLYGON EMPTY; POINT EMPTY)"),
            "A: column 33: expected ',' or ')' but found ';'");
  EXPECT_EQ(members_error("GEOMETRYCOLLECTION(POLYGON EMPTY"),
            "A: column 33: expected ',' or ')' but the text ended");
}

TEST(WktMembers, NestingIsLimitedNotRecursive) {
  const auto ok = parse_wkt_members(nested(kMaxNestingDepth, "POLYGON EMPTY"));
  ASSERT_EQ(ok.size(), 1u);
  EXPECT_LT(ok[0].label.size(), 200u);
  const std::string deep = members_error(nested(100000, "POLYGON EMPTY"));
  EXPECT_EQ(deep,
            "A: member 1: member 1: member 1: [994 more levels]: member 1: member 1: member 1: "
            "column 19001: GEOMETRYCOLLECTION nested deeper than the nesting depth limit of 1000 "
            "levels");
}

TEST(WktMembers, ManyMembersAreReadInOnePass) {
  std::string gc = "GEOMETRYCOLLECTION(", ml = "MULTILINESTRING(";
  for (int i = 0; i < 200000; ++i) {
    gc += i ? ", POLYGON EMPTY" : "POLYGON EMPTY";
    ml += i ? ", (0 0, 1 1)" : "(0 0, 1 1)";
  }
  EXPECT_EQ(parse_wkt_members(gc + ")").size(), 200000u);
  EXPECT_EQ(parse_wkt_members(ml + ")", MemberKinds::lines).size(), 200000u);
}

TEST(WktPair, SplitsAtTheFirstTab) {
  const WktPair p =
      parse_wkt_pair("POLYGON EMPTY\tGEOMETRYCOLLECTION(POLYGON EMPTY, POLYGON EMPTY)");
  EXPECT_EQ(p.a.size(), 1u);
  EXPECT_EQ(p.b.size(), 2u);
  auto pair_error = [](std::string_view line) {
    try {
      parse_wkt_pair(line);
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(pair_error("POLYGON EMPTY"),
            "expected two WKT geometries separated by a tab (A<TAB>B)");
  EXPECT_EQ(pair_error("POLYGON EMPTY\tPOLYGON((0 0, 1 x))"),
            "B: column 31: invalid number 'x': expected a decimal number such as -1.25e3 or a "
            "rational p/q");
  EXPECT_EQ(pair_error("LINESTRING(0 0, 1 1)\tPOLYGON EMPTY"),
            "A: expected a POLYGON or a MULTIPOLYGON, got a LINESTRING");
}

// Item 8: messages quote a short prefix, control bytes escaped.
TEST(Wkt, MessagesQuoteAShortPrintablePrefix) {
  EXPECT_EQ(error_of("POINT(0 " + std::string(10000000, 'x') + ")"),
            "line 3: column 9: invalid number '" + std::string(40, 'x') +
                "...': expected a decimal number such as -1.25e3 or a rational p/q");
  EXPECT_EQ(error_of(std::string(100000, 'Q')),
            "line 3: column 1: unknown geometry type '" + std::string(40, 'Q') +
                "...' (expected POINT, LINESTRING, POLYGON or MULTIPOLYGON)");
  EXPECT_EQ(error_of(std::string("POINT(0 a\0b)", 12)),
            "line 3: column 9: invalid number 'a\\x00b': expected a decimal number such as "
            "-1.25e3 or a rational p/q");
  EXPECT_EQ(error_of("POINT(0 0)\n\x01"),
            "line 3: column 12: unexpected text after the geometry but found '\\x01'");
  EXPECT_EQ(clipkit::excerpt(std::string(50, 'a'), 4), "aaaa...");
  EXPECT_EQ(clipkit::excerpt("\xff\t"), "\\xff\\x09");
}

// Item 4: the number reader bounds the work per number.
TEST(NumberReader, BoundsDigitsAndExponents) {
  auto number_error = [](std::string_view text) {
    try {
      clipkit::parse_rational(text);
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(clipkit::parse_rational("1e1000"), Rational(mpz_class("1" + std::string(1000, '0'))));
  EXPECT_EQ(clipkit::parse_rational("1e-0000000000000000000001"), q(1, 10));
  EXPECT_EQ(number_error("1e999999"),
            "invalid number '1e999999': exponent 999999 is outside the limit [-1000, 1000]");
  EXPECT_EQ(number_error("-1e-1001"),
            "invalid number '-1e-1001': exponent -1001 is outside the limit [-1000, 1000]");
  EXPECT_EQ(number_error("1e99999999999999999999999999"),
            "invalid number '1e99999999999999999999999999': exponent 999999999999... is outside "
            "the limit [-1000, 1000]");
  EXPECT_EQ(clipkit::parse_rational(std::string(10000, '7')).get_num().get_str().size(), 10000u);
  EXPECT_EQ(number_error(std::string(10001, '7')),
            "invalid number '" + std::string(40, '7') +
                "...': the decimal has 10001 digits, above the limit 10000");
  EXPECT_EQ(number_error("0." + std::string(10000, '0') + "1"),
            "invalid number '0." + std::string(38, '0') +
                "...': the decimal has "
                "10002 digits, above the limit 10000");
  EXPECT_EQ(number_error("1/" + std::string(10001, '3')),
            "invalid number '1/33333333333333333333333333333333333333...': the denominator q has "
            "10001 digits, above the limit 10000");
}

// Item 7: values beyond the double range are out of the float kernel's range.
TEST(NumberReader, FloatKernelNamesValuesBeyondTheDoubleRange) {
  auto float_error = [](std::string_view text) {
    try {
      clipkit::FloatKernel::from_rational(clipkit::parse_rational(text), 0, "x");
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(float_error("1e-330"),
            "x: coordinate ~1e-330 is nonzero but below the float kernel limit 2^-200 (it is "
            "below the double range)");
  EXPECT_EQ(float_error("-1e-400"),
            "x: coordinate ~-1e-400 is nonzero but below the float kernel limit 2^-200 (it is "
            "below the double range)");
  EXPECT_EQ(float_error("1e-310"),
            "x: coordinate 1e-310 is nonzero but below the float kernel limit 2^-200");
  EXPECT_EQ(float_error("1e400"),
            "x: coordinate ~1e+400 exceeds the float kernel limit 2^200 (it is out of the double "
            "range)");
  EXPECT_EQ(float_error("0"), "(no error)");
}

}  // namespace
