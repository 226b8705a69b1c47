// Well-known text (WKT), one geometry per string: POINT, LINESTRING, POLYGON,
// MULTIPOLYGON and their EMPTY forms, 2D only.
//
// Reading: coordinates are exact decimals ("-1.25", "3e-2") or the clipkit
// rational extension "p/q", parsed with clipkit::parse_rational into exact
// rationals. Keywords are case-insensitive; whitespace is free except that
// the two numbers of a coordinate need some between them. Malformed text
// throws clipkit::InvalidInput naming the 1-based column and what was
// expected there, e.g. "line 3: column 17: expected ',' or ')' but found 'x'".
// Messages quote at most 40 bytes of the input, control bytes escaped
// (clipkit::excerpt). A LINESTRING has >= 2 points; a polygon ring is closed
// (first point == last point) and has >= 2 points. OGC asks for >= 4, but
// real data (earcut's and Boost.Geometry's test sets) has rings of 2 or 3
// points, and the library takes them: such a ring has zero area and
// contributes nothing to a region (docs/ROBUSTNESS.md).
//
// Reading is linear in the text, and needs stack space independent of it:
// no input can overflow the stack (GEOMETRYCOLLECTION nesting is read with
// an explicit stack, and limited to kMaxNestingDepth levels).
//
// Writing: "LINESTRING(0 1/2, 1 1/2)", "POINT(1 2)", "POLYGON((0 0, 1 0, 0 1, 0 0))",
// "MULTIPOLYGON(((...)), ((...)))", "LINESTRING EMPTY". Rational coordinates
// are written exactly ("p/q" or an integer) or, with NumberStyle::decimal, by
// clipkit::to_decimal_string (exact for terminating decimals, otherwise the
// shortest decimal of the nearest double). Double coordinates are written by
// clipkit::format_double (shortest round trip).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "clipkit/core/geometry.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit::io {

enum class GeometryType { point, linestring, polygon, multipolygon };

std::string_view to_string(GeometryType t);  // "POINT", "LINESTRING", ...

// A ring as WKT writes it: closed, its last point repeating the first
// (clipkit::Ring is open; io/convert.hpp's open_ring and closed_ring
// convert).
template <class T>
using ClosedRing = std::vector<Point2<T>>;

// Exterior ring first, then holes. Rings are stored closed, as written.
template <class T>
struct BasicPolygon {
  std::vector<ClosedRing<T>> rings;
  friend bool operator==(const BasicPolygon&, const BasicPolygon&) = default;
};

// One geometry. `points` is used by POINT (0 or 1 point) and LINESTRING;
// `polygons` by POLYGON (0 or 1 polygon) and MULTIPOLYGON. No points and no
// polygons is the EMPTY form.
template <class T>
struct BasicGeometry {
  GeometryType type = GeometryType::point;
  std::vector<Point2<T>> points;
  std::vector<BasicPolygon<T>> polygons;

  bool empty() const { return points.empty() && polygons.empty(); }
  friend bool operator==(const BasicGeometry&, const BasicGeometry&) = default;
};

using Geometry = BasicGeometry<Rational>;
using GeometryD = BasicGeometry<double>;

template <class T>
BasicGeometry<T> make_point(const Point2<T>& p) {
  return {GeometryType::point, {p}, {}};
}
template <class T>
BasicGeometry<T> make_linestring(std::vector<Point2<T>> pts) {
  return {GeometryType::linestring, std::move(pts), {}};
}
template <class T>
BasicGeometry<T> make_polygon(std::vector<ClosedRing<T>> rings) {
  return {GeometryType::polygon, {}, {BasicPolygon<T>{std::move(rings)}}};
}
template <class T>
BasicGeometry<T> make_empty(GeometryType t) {
  return {t, {}, {}};
}

// Parses exactly one geometry (surrounding whitespace allowed). `where`, if
// not empty, prefixes error messages ("<where>: column N: ...").
Geometry parse_wkt(std::string_view text, std::string_view where = {});

// Operands of `clipkit boolean` and friends: a POINT, LINESTRING, POLYGON,
// MULTIPOLYGON, MULTILINESTRING, or a GEOMETRYCOLLECTION of any of these
// (nested up to kMaxNestingDepth levels), flattened into its simple members
// in order. A MULTILINESTRING's members are LINESTRINGs (its EMPTY members
// are skipped); a GEOMETRYCOLLECTION EMPTY or MULTILINESTRING EMPTY gives no
// member; POLYGON EMPTY and the other EMPTY forms give one empty member.
inline constexpr std::size_t kMaxNestingDepth = 1000;

enum class MemberKinds {
  any,
  polygons,  // POLYGON, MULTIPOLYGON (else "expected a POLYGON or a MULTIPOLYGON, got ...")
  lines,     // LINESTRING, MULTILINESTRING (else "expected a LINESTRING or a MULTILINESTRING, ...")
};

template <class T>
struct BasicWktMember {
  BasicGeometry<T> geometry;
  // The member's place in its collections for messages, "member 2: member 1: "
  // (empty at the top level; deep paths are abbreviated, so it stays short).
  std::string label;
};
using WktMember = BasicWktMember<Rational>;
using WktMemberD = BasicWktMember<double>;

// Errors: InvalidInput "<where>: [member K: ...]column N: ...", columns
// counted from the start of `text`.
std::vector<WktMember> parse_wkt_members(std::string_view text,
                                         MemberKinds kinds = MemberKinds::any,
                                         std::string_view where = {});

// One line of `clipkit boolean --batch`: "A<TAB>B", split at the first tab,
// each side read by parse_wkt_members (A with `a_kinds`, B as polygons).
// Errors: InvalidInput "A: ..." or "B: ...", or, without a tab, "expected two
// WKT geometries separated by a tab (A<TAB>B)".
template <class T>
struct BasicWktPair {
  std::vector<BasicWktMember<T>> a, b;
};
using WktPair = BasicWktPair<Rational>;
using WktPairD = BasicWktPair<double>;
WktPair parse_wkt_pair(std::string_view line, MemberKinds a_kinds = MemberKinds::polygons);

// The float kernel's fast reading: the same text as parse_wkt,
// parse_wkt_members and parse_wkt_pair read into doubles, each coordinate
// equal (bit for bit, zero as +0) to FloatKernel::from_rational of its exact
// value, i.e. what reading exactly and converting gives. Reading is about
// the cost of std::from_chars per number, with no GMP. They give up
// (std::nullopt) where that result is not certain without exact values:
// any text the exact functions reject, a p/q number, a value outside the
// float kernel's domain (0 or 2^-200 <= |v| <= 2^200) or below the double
// range, more than 4000 mantissa or 3 exponent digits, and a ring whose
// last point is written differently from its first (two decimals can round
// to one double). Callers then read with the exact functions, which also
// give the error messages; so a caller that tries these first sees the same
// results and errors as one that does not.
std::optional<GeometryD> parse_wkt_float(std::string_view text);
std::optional<std::vector<WktMemberD>> parse_wkt_members_float(
    std::string_view text, MemberKinds kinds = MemberKinds::any);
std::optional<WktPairD> parse_wkt_pair_float(std::string_view line,
                                             MemberKinds a_kinds = MemberKinds::polygons);

enum class NumberStyle {
  exact,    // "p/q" or an integer: clipkit::to_string
  decimal,  // clipkit::to_decimal_string
};

std::string format_number(const Rational& v, NumberStyle style = NumberStyle::exact);
// Shortest round-trip decimal; negative zero is written as "0".
std::string format_number(double v);

std::string format_wkt(const Geometry& g, NumberStyle style = NumberStyle::exact);
std::string format_wkt(const GeometryD& g);

}  // namespace clipkit::io
