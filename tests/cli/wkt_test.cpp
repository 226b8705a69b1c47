// clipkit::io WKT reading and writing (the library side of the CLI formats).
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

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

// ---- the float kernel's fast reading (io::parse_wkt_float) ----

// The exact reading converted by FloatKernel::from_rational, or nullopt when
// reading or converting throws.
std::optional<GeometryD> exact_then_converted(const std::string& text) {
  try {
    const Geometry g = parse_wkt(text);
    GeometryD d{g.type, {}, {}};
    auto conv = [](const clipkit::Point2<Rational>& p) {
      return clipkit::Point2<double>{clipkit::FloatKernel::from_rational(p.x, 0),
                                     clipkit::FloatKernel::from_rational(p.y, 0)};
    };
    for (const auto& p : g.points) d.points.push_back(conv(p));
    for (const auto& poly : g.polygons) {
      d.polygons.emplace_back();
      for (const auto& r : poly.rings) {
        d.polygons.back().rings.emplace_back();
        for (const auto& p : r) d.polygons.back().rings.back().push_back(conv(p));
      }
    }
    return d;
  } catch (const InvalidInput&) {
    return std::nullopt;
  }
}

// Bit for bit (so +0 and -0 differ).
bool same_bits(const GeometryD& a, const GeometryD& b) {
  auto pts = [](const std::vector<clipkit::Point2<double>>& x,
                const std::vector<clipkit::Point2<double>>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (std::memcmp(&x[i].x, &y[i].x, sizeof(double)) != 0 ||
          std::memcmp(&x[i].y, &y[i].y, sizeof(double)) != 0)
        return false;
    return true;
  };
  if (a.type != b.type || !pts(a.points, b.points) || a.polygons.size() != b.polygons.size())
    return false;
  for (std::size_t i = 0; i < a.polygons.size(); ++i) {
    if (a.polygons[i].rings.size() != b.polygons[i].rings.size()) return false;
    for (std::size_t r = 0; r < a.polygons[i].rings.size(); ++r)
      if (!pts(a.polygons[i].rings[r], b.polygons[i].rings[r])) return false;
  }
  return true;
}

// Number tokens of every form the exact reader takes or rejects, biased to
// the float kernel's limits, the double range's ends and rounding ties.
// `plain`: only shortest round-trip doubles inside the kernel's domain (the
// fast reader must take those).
std::string random_number(std::mt19937_64& rng, bool plain) {
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  auto shortest = [](double v) {
    char b[64];
    const auto r = std::to_chars(b, b + sizeof b, v);
    return std::string(b, r.ptr);
  };
  if (plain) {  // |v| in [2^-200, 2^200)
    const double m = std::uniform_real_distribution<double>(0.5, 1)(rng);
    return shortest(std::ldexp(pick(2) ? m : -m, pick(400) - 199));
  }

  switch (pick(16)) {
    case 0:
      return std::to_string(pick(2001) - 1000);
    case 1: {  // up to 30 random digits with a point somewhere
      std::string d;
      const int n = 1 + pick(30);
      for (int i = 0; i < n; ++i) d += static_cast<char>('0' + pick(10));
      d.insert(static_cast<std::size_t>(pick(n + 1)), ".");
      if (d == ".") d = "0.";
      return (pick(2) ? "-" : "") + d;
    }
    case 2:  // near the kernel's limits 2^-200 and 2^200
      return shortest(std::ldexp(1.0 + (pick(3) - 1) * 0x1p-52, pick(2) ? 200 : -200) *
                      (pick(2) ? 1 : -1));
    case 3:
      return shortest(std::ldexp(1.0, pick(2) ? 201 : -201));
    case 4:  // subnormals, and values below and beyond the double range
      return std::string(pick(2) ? "-" : "") + (pick(3) == 0 ? "1e-310"
                                                : pick(2)    ? "1e-330"
                                                : pick(2)    ? "1e400"
                                                             : "4.9e-324");
    case 5:
      return std::string(pick(2) ? "-" : "+") + (pick(2) ? "0" : "0.000");
    case 6:
      return std::to_string(pick(50)) + "/" + std::to_string(pick(10));
    case 7:  // exponents
      return std::to_string(pick(100)) + "." + std::to_string(pick(1000)) + (pick(2) ? "e" : "E") +
             (pick(2) ? "-" : "+") + std::to_string(pick(70));
    case 8:
      return pick(2) ? ".5" : "5.";
    case 9: {  // halfway between two doubles: 1 + 2^-53 (+ a tiny bit) in decimal
      const std::string h = "1.00000000000000011102230246251565404236316680908203125";
      return pick(2) ? h : h + "1";
    }
    case 10:
      return pick(2) ? "1e1000" : "1e9999";
    case 11:
      return pick(2) ? "1.5x" : "--1";
    default:
      return shortest(
          std::ldexp(std::uniform_real_distribution<double>(-1, 1)(rng), pick(80) - 40));
  }
}

// A POINT, LINESTRING, POLYGON or MULTIPOLYGON; rings closed by repeating
// the first point's text, by another text of the same value ("1" / "1.0"),
// or not at all; now and then a syntax error.
std::string random_wkt(std::mt19937_64& rng, bool plain) {
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  auto point = [&] { return random_number(rng, plain) + " " + random_number(rng, plain); };
  auto ring = [&] {
    const std::string first_x = random_number(rng, plain), first_y = random_number(rng, plain);
    std::string r = "(" + first_x + " " + first_y;
    const int n = 1 + pick(6);
    for (int i = 0; i < n; ++i) r += ", " + point();
    const int close = plain ? 0 : pick(8);
    if (close == 0 || close > 2) {
      r += ", " + first_x + " " + first_y;
    } else if (close == 1) {
      r += ", " + first_x + (first_x.find_first_of(".eE/") == std::string::npos ? ".0 " : "0 ") +
           first_y;
    }
    return r + ")";
  };
  auto polygon = [&] {
    std::string p = "(" + ring();
    for (int h = pick(3); h > 0; --h) p += ", " + ring();
    return p + ")";
  };
  std::string t;
  switch (pick(4)) {
    case 0:
      t = "POINT(" + point() + ")";
      break;
    case 1:
      t = "LINESTRING(" + point() + ", " + point() + ")";
      break;
    case 2:
      t = "POLYGON" + polygon();
      break;
    default:
      t = "MULTIPOLYGON(" + polygon() + ", " + polygon() + ")";
  }
  if (!plain && pick(10) == 0)
    t.erase(static_cast<std::size_t>(pick(static_cast<int>(t.size()))), 1);
  return t;
}

TEST(WktFloat, EqualsTheExactReadingConvertedOrGivesUp) {
  std::mt19937_64 rng(20261224);
  int taken = 0, given_up = 0, exact_ok = 0;
  for (int i = 0; i < 20000; ++i) {
    const std::string text = random_wkt(rng, false);
    const auto fast = parse_wkt_float(text);
    const auto exact = exact_then_converted(text);
    exact_ok += exact.has_value();
    if (!fast) {
      ++given_up;
      continue;
    }
    ++taken;
    ASSERT_TRUE(exact.has_value()) << "the fast reader took what the exact one rejects: " << text;
    ASSERT_TRUE(same_bits(*fast, *exact))
        << text << "\n  fast:  " << format_wkt(*fast) << "\n  exact: " << format_wkt(*exact);
  }
  // Both branches are exercised, and the fast reader takes most valid text.
  EXPECT_GT(given_up, 2000);
  EXPECT_GT(taken, exact_ok / 3);
}

TEST(WktFloat, TakesEveryShortestRoundTripDoubleInTheDomain) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 5000; ++i) {
    const std::string text = random_wkt(rng, true);
    const auto fast = parse_wkt_float(text);
    ASSERT_TRUE(fast.has_value()) << text;
    const auto exact = exact_then_converted(text);
    ASSERT_TRUE(exact.has_value()) << text;
    ASSERT_TRUE(same_bits(*fast, *exact)) << text;
  }
}

TEST(WktFloat, GivesUpWhereOnlyExactValuesDecide) {
  // Zero is +0, as the rational 0 converts.
  const auto z = parse_wkt_float("POINT(-0 -0.0)");
  ASSERT_TRUE(z.has_value());
  EXPECT_FALSE(std::signbit(z->points[0].x));
  EXPECT_FALSE(std::signbit(z->points[0].y));
  // Rounding ties go to even, as round_to_double does.
  const auto t =
      parse_wkt_float("POINT(1.00000000000000011102230246251565404236316680908203125 0)");
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->points[0].x, 1.0);
  for (const char* text : {
           "POINT(1/2 0)",                     // p/q
           "POINT(1e-330 0)",                  // below the double range
           "POINT(1e-300 0)",                  // below the kernel's limit
           "POINT(1e61 0)",                    // beyond it
           "POINT(1e1000 0)",                  // beyond the double range
           "POINT(1 0",                        // syntax
           "POINT(1e1234 0)",                  // a 4-digit exponent
           "POLYGON((1 0, 2 0, 2 2, 1.0 0))",  // closed, written differently
           // not closed, though both ends are the same double:
           "POLYGON((0.1 0, 2 0, 2 2, 0.10000000000000000001 0))",
       })
    EXPECT_FALSE(parse_wkt_float(text).has_value()) << text;
  // ... and the exact reader, which the caller falls back to, decides them.
  EXPECT_NO_THROW(parse_wkt("POLYGON((1 0, 2 0, 2 2, 1.0 0))"));
  EXPECT_THROW(parse_wkt("POLYGON((0.1 0, 2 0, 2 2, 0.10000000000000000001 0))"), InvalidInput);
}

TEST(WktFloat, MembersAndPairsMatchTheExactReaders) {
  const std::string text =
      "GEOMETRYCOLLECTION(POLYGON((0 0, 1.5 0, 0 2, 0 0)), "
      "GEOMETRYCOLLECTION(MULTIPOLYGON(((3 3, 4 3, 3 4, 3 3)))), POLYGON EMPTY)";
  const auto fast = parse_wkt_members_float(text, MemberKinds::polygons);
  const auto exact = parse_wkt_members(text, MemberKinds::polygons);
  ASSERT_TRUE(fast.has_value());
  ASSERT_EQ(fast->size(), exact.size());
  for (std::size_t i = 0; i < exact.size(); ++i) {
    EXPECT_EQ((*fast)[i].label, exact[i].label);
    EXPECT_EQ(format_wkt((*fast)[i].geometry), format_wkt(exact[i].geometry, NumberStyle::decimal));
  }
  // A LINESTRING where polygons are asked for: the exact reader's error.
  EXPECT_FALSE(parse_wkt_members_float("LINESTRING(0 0, 1 1)", MemberKinds::polygons));
  const auto pair = parse_wkt_pair_float("POLYGON((0 0, 1 0, 0 1, 0 0))\tPOLYGON EMPTY");
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->a.size(), 1u);
  EXPECT_EQ(pair->b.size(), 1u);
  EXPECT_TRUE(pair->b[0].geometry.empty());
  EXPECT_FALSE(parse_wkt_pair_float("POLYGON((0 0, 1 0, 0 1, 0 0))"));  // no tab
  EXPECT_FALSE(
      parse_wkt_pair_float("POLYGON((0 0, 1 0, 0 1, 0 0))\tPOLYGON((0 0, 1/3 0, 0 1, 0 0))"));
}

}  // namespace
