#include "clipkit/io/wkt.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <type_traits>

#include "clipkit/core/error.hpp"
#include "clipkit/core/kernel.hpp"

namespace clipkit::io {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f';
}
bool is_alpha(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) != 0;
}
bool is_delim(char c) {
  return is_space(c) || c == ',' || c == '(' || c == ')';
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

constexpr const char* kSimpleTypes = "POINT, LINESTRING, POLYGON or MULTIPOLYGON";
constexpr const char* kMemberTypes =
    "POINT, LINESTRING, POLYGON, MULTIPOLYGON, MULTILINESTRING or GEOMETRYCOLLECTION";

template <class T>
std::string got(const BasicGeometry<T>& g) {
  return std::string(g.empty() ? "" : "a ") + std::string(to_string(g.type)) +
         (g.empty() ? " EMPTY" : "");
}

// Thrown by Reader<double> where Reader<Rational> would throw, or where the
// double value could differ from the exact one converted (see parse_wkt_float).
struct NotFast {};

// The float kernel's reading of one number token: the double nearest its
// exact value, or false where FloatKernel::from_rational would throw or the
// token is not a decimal (p/q, bad syntax: the exact reader decides). The
// grammar accepted is a subset of parse_rational's: [+-] digits [. digits]
// [e|E [+-] digits], at least one mantissa digit, at most 4000 of them, an
// exponent of at most 3 digits. std::from_chars rounds correctly (to
// nearest, ties to even), as round_to_double does.
bool float_kernel_number(std::string_view t, double& out) {
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  const std::size_t body = t[0] == '+' ? 1 : 0;  // from_chars takes '-' but not '+'
  std::size_t digits = 0;
  bool nonzero = false;
  for (; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i, ++digits) nonzero |= t[i] != '0';
  if (i < t.size() && t[i] == '.')
    for (++i; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i, ++digits) nonzero |= t[i] != '0';
  if (digits == 0 || digits > 4000) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    const std::size_t e0 = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    if (i == e0 || i - e0 > 3) return false;
  }
  if (i != t.size()) return false;
  double d = 0;
  const auto r = std::from_chars(t.data() + body, t.data() + t.size(), d);
  if (r.ec != std::errc{} || r.ptr != t.data() + t.size()) return false;
  if (d == 0) {
    if (nonzero) return false;  // below the double range: the exact reader reports it
    d = 0;                      // "-0" is the rational 0, which converts to +0
  } else if (!FloatKernel::in_domain(d)) {
    return false;
  }
  out = d;
  return true;
}

// A reader over s[begin, end) of one string; `pos_` is a 0-based index into
// the whole string, so columns count from its start. Descent is at most four
// calls deep (MULTIPOLYGON > POLYGON > ring > coordinate);
// GEOMETRYCOLLECTION nesting uses `path_`, an explicit stack.
//
// T = Rational reads exact values. T = double is the float kernel's fast
// reader: it never reports an error itself but throws NotFast wherever the
// exact reader would throw, and wherever its result could differ from the
// exact reading converted by FloatKernel::from_rational.
template <class T>
class Reader {
  using Geometry = BasicGeometry<T>;
  using Member = BasicWktMember<T>;

 public:
  Reader(std::string_view text, std::string_view where, std::size_t begin = 0,
         std::size_t end = std::string_view::npos)
      : s_(text.substr(0, end)), where_(where), pos_(begin) {}

  Geometry geometry() {
    skip_space();
    const std::size_t kw_at = pos_;
    const std::string kw = upper(word());
    Geometry g = simple(kw, kw_at, kSimpleTypes);
    finish();
    return g;
  }

  std::vector<Member> members(MemberKinds kinds) {
    std::vector<Member> out;
    for (;;) {
      shown_ = path_.size();
      skip_space();
      const std::size_t kw_at = pos_;
      const std::string kw = upper(word());
      if (kw == "GEOMETRYCOLLECTION") {
        if (!empty_form()) {
          if (path_.size() >= kMaxNestingDepth)
            fail(kw_at, "GEOMETRYCOLLECTION nested deeper than the nesting depth limit of " +
                            std::to_string(kMaxNestingDepth) + " levels");
          expect('(');
          path_.push_back(1);
          continue;  // its first member
        }
      } else if (kw == "MULTILINESTRING") {
        if (kinds == MemberKinds::polygons)
          fail_here("expected a POLYGON or a MULTIPOLYGON, got a MULTILINESTRING");
        if (!empty_form()) {
          expect('(');
          do {
            skip_space();
            if (is_alpha(peek())) {
              const std::size_t at = pos_;
              const std::string w = upper(word());
              if (w != "EMPTY") fail(at, "expected '(' or EMPTY but found '" + excerpt(w) + "'");
              continue;
            }
            Geometry line = make_empty<T>(GeometryType::linestring);
            line.points = linestring_points();
            out.push_back({std::move(line), label()});
          } while (list_continues());
        }
      } else {
        Geometry g = simple(kw, kw_at, kMemberTypes);
        const bool poly = g.type == GeometryType::polygon || g.type == GeometryType::multipolygon;
        if (kinds == MemberKinds::polygons && !poly)
          fail_here("expected a POLYGON or a MULTIPOLYGON, got " + got(g));
        if (kinds == MemberKinds::lines && g.type != GeometryType::linestring)
          fail_here("expected a LINESTRING or a MULTILINESTRING, got " + got(g));
        out.push_back({std::move(g), label()});
      }
      // Close the collections that end with this member.
      for (;;) {
        if (path_.empty()) {
          finish();
          return out;
        }
        shown_ = path_.size() - 1;
        if (list_continues()) {
          ++path_.back();
          break;
        }
        path_.pop_back();
      }
    }
  }

 private:
  std::string_view s_;
  std::string_view where_;
  std::size_t pos_ = 0;
  std::vector<std::size_t> path_;  // member number in each open GEOMETRYCOLLECTION
  std::size_t shown_ = 0;          // how many levels of path_ messages name
  static constexpr bool kFast = std::is_same_v<T, double>;
  // Fast reader: the tokens of the last number read and of the first point
  // of the coordinate list being read (for the ring closure test).
  std::string_view token_;
  std::string_view first_x_, first_y_, last_x_, last_y_;

  // "member 2: member 1: " for the first shown_ levels; the middle of a deep
  // path is abbreviated.
  std::string label() const {
    std::string l;
    const std::size_t n = std::min(shown_, path_.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (n > 6 && i == 3) {
        l += "[" + std::to_string(n - 6) + " more levels]: ";
        i = n - 4;
        continue;
      }
      l += "member " + std::to_string(path_[i]) + ": ";
    }
    return l;
  }
  // Where the exact reader reports an error, the fast one gives up before
  // building the message.
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    if constexpr (kFast) throw NotFast{};
    throw InvalidInput(prefix(at) + what);
  }
  [[noreturn]] void fail_here(const std::string& what) const {
    if constexpr (kFast) throw NotFast{};
    std::string p;
    if (!where_.empty()) {
      p.append(where_);
      p.append(": ");
    }
    throw InvalidInput(p + label() + what);
  }
  std::string prefix(std::size_t at) const {
    std::string p;
    if (!where_.empty()) {
      p.append(where_);
      p.append(": ");
    }
    return p + label() + "column " + std::to_string(at + 1) + ": ";
  }
  std::string found() const {
    if (pos_ >= s_.size()) return " but the text ended";
    std::size_t end = pos_ + 1;
    if (!is_delim(s_[pos_]))
      while (end < s_.size() && !is_delim(s_[end]) && end - pos_ <= 24) ++end;
    return " but found '" + excerpt(s_.substr(pos_, end - pos_), 24) + "'";
  }
  char peek() const { return pos_ < s_.size() ? s_[pos_] : '\0'; }
  void skip_space() {
    while (pos_ < s_.size() && is_space(s_[pos_])) ++pos_;
  }
  std::string_view word() {
    const std::size_t b = pos_;
    while (pos_ < s_.size() && is_alpha(s_[pos_])) ++pos_;
    return s_.substr(b, pos_ - b);
  }
  void finish() {
    skip_space();
    if (pos_ < s_.size()) fail(pos_, "unexpected text after the geometry" + found());
  }
  // After a keyword: true for EMPTY; false (nothing read) when a '(' or
  // anything but a word follows.
  bool empty_form() {
    skip_space();
    if (!is_alpha(peek())) return false;
    const std::size_t at = pos_;
    const std::string w = upper(word());
    if (w == "Z" || w == "M" || w == "ZM")
      fail(at, "only 2D coordinates are supported ('" + w + "' given)");
    if (w != "EMPTY") fail(at, "expected '(' or EMPTY but found '" + excerpt(w) + "'");
    return true;
  }
  // A POINT, LINESTRING, POLYGON or MULTIPOLYGON whose keyword `kw` was read at kw_at.
  Geometry simple(const std::string& kw, std::size_t kw_at, const char* expected) {
    if (kw.empty())
      fail(kw_at, std::string("expected a geometry type (") + expected + ")" + found());
    Geometry g;
    if (kw == "POINT") {
      g.type = GeometryType::point;
    } else if (kw == "LINESTRING") {
      g.type = GeometryType::linestring;
    } else if (kw == "POLYGON") {
      g.type = GeometryType::polygon;
    } else if (kw == "MULTIPOLYGON") {
      g.type = GeometryType::multipolygon;
    } else {
      fail(kw_at, "unknown geometry type '" + excerpt(kw) + "' (expected " + expected + ")");
    }
    if (empty_form()) return g;
    switch (g.type) {
      case GeometryType::point:
        expect('(');
        g.points.push_back(coordinate());
        expect(')');
        break;
      case GeometryType::linestring:
        g.points = linestring_points();
        break;
      case GeometryType::polygon:
        g.polygons.push_back(polygon());
        break;
      case GeometryType::multipolygon:
        expect('(');
        g.polygons.push_back(polygon());
        while (list_continues()) g.polygons.push_back(polygon());
        break;
    }
    return g;
  }
  void expect(char c) {
    skip_space();
    if (peek() != c) fail(pos_, std::string("expected '") + c + "'" + found());
    ++pos_;
  }
  // After a list element: ',' continues, ')' closes.
  bool list_continues() {
    skip_space();
    if (peek() == ',') {
      ++pos_;
      return true;
    }
    if (peek() == ')') {
      ++pos_;
      return false;
    }
    fail(pos_, "expected ',' or ')'" + found());
  }
  T number() {
    skip_space();
    const std::size_t b = pos_;
    while (pos_ < s_.size() && !is_delim(s_[pos_])) ++pos_;
    if (pos_ == b) fail(b, "expected a number" + found());
    const std::string_view tok = s_.substr(b, pos_ - b);
    if constexpr (kFast) {
      double d;
      if (!float_kernel_number(tok, d)) throw NotFast{};
      token_ = tok;
      return d;
    } else {
      if (Rational r; parse_short_decimal(tok, r)) return r;
      const std::string where = prefix(b);
      // parse_rational prefixes "<where>: "; drop our trailing ": ".
      return parse_rational(tok, std::string_view(where).substr(0, where.size() - 2));
    }
  }
  Point2<T> coordinate() {
    Point2<T> p;
    p.x = number();
    if constexpr (kFast) last_x_ = token_;
    skip_space();
    if (peek() == ',' || peek() == ')' || peek() == '(' || pos_ >= s_.size())
      fail(pos_, "expected a second coordinate (y)" + found());
    p.y = number();
    if constexpr (kFast) last_y_ = token_;
    skip_space();
    if (pos_ < s_.size() && !is_delim(peek()))
      fail(pos_, "expected ',' or ')' after the x y pair" + found() +
                     " (only 2D coordinates are supported)");
    return p;
  }
  std::vector<Point2<T>> coordinate_list() {
    expect('(');
    std::vector<Point2<T>> pts;
    pts.push_back(coordinate());
    first_x_ = last_x_;
    first_y_ = last_y_;
    while (list_continues()) pts.push_back(coordinate());
    return pts;
  }
  std::vector<Point2<T>> linestring_points() {
    skip_space();
    const std::size_t at = pos_;
    std::vector<Point2<T>> pts = coordinate_list();
    if (pts.size() < 2)
      fail(at, "a LINESTRING needs at least 2 points (" + std::to_string(pts.size()) + " given)");
    return pts;
  }
  static std::string point_text(const Point2<T>& p) {
    if constexpr (kFast) {
      return {};  // never shown: the fast reader gives up instead
    } else {
      return excerpt(clipkit::to_string(p.x)) + " " + excerpt(clipkit::to_string(p.y));
    }
  }
  ClosedRing<T> ring() {
    skip_space();
    const std::size_t at = pos_;
    ClosedRing<T> r = coordinate_list();
    if (r.size() < 2)
      fail(at,
           "a polygon ring needs at least 2 points, the last one repeating the first (1 given)");
    if (!(r.front() == r.back()))
      fail(at, "polygon ring is not closed (its first point " + point_text(r.front()) +
                   " differs from its last point " + point_text(r.back()) + ")");
    // Equal doubles come from equal exact values when the tokens are equal;
    // otherwise two decimals may round to one double: let the exact reader decide.
    if constexpr (kFast)
      if (first_x_ != last_x_ || first_y_ != last_y_) throw NotFast{};
    return r;
  }
  BasicPolygon<T> polygon() {
    expect('(');
    BasicPolygon<T> p;
    p.rings.push_back(ring());
    while (list_continues()) p.rings.push_back(ring());
    return p;
  }
};

// Writes g into one string: `num(out, v)` appends a coordinate.
template <class T, class F>
std::string format_geometry(const BasicGeometry<T>& g, F&& num) {
  std::string out(to_string(g.type));
  if (g.empty()) return out + " EMPTY";
  auto coords = [&](const std::vector<Point2<T>>& pts) {
    out += '(';
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (i) out += ", ";
      num(out, pts[i].x);
      out += ' ';
      num(out, pts[i].y);
    }
    out += ')';
  };
  auto polygon = [&](const BasicPolygon<T>& p) {
    out += '(';
    for (std::size_t i = 0; i < p.rings.size(); ++i) {
      if (i) out += ", ";
      coords(p.rings[i]);
    }
    out += ')';
  };
  switch (g.type) {
    case GeometryType::point:
    case GeometryType::linestring:
      coords(g.points);
      break;
    case GeometryType::polygon:
      polygon(g.polygons.front());
      break;
    case GeometryType::multipolygon:
      out += '(';
      for (std::size_t i = 0; i < g.polygons.size(); ++i) {
        if (i) out += ", ";
        polygon(g.polygons[i]);
      }
      out += ')';
      break;
  }
  return out;
}

}  // namespace

std::string_view to_string(GeometryType t) {
  switch (t) {
    case GeometryType::point:
      return "POINT";
    case GeometryType::linestring:
      return "LINESTRING";
    case GeometryType::polygon:
      return "POLYGON";
    case GeometryType::multipolygon:
      return "MULTIPOLYGON";
  }
  return "POINT";
}

Geometry parse_wkt(std::string_view text, std::string_view where) {
  return Reader<Rational>(text, where).geometry();
}

std::vector<WktMember> parse_wkt_members(std::string_view text, MemberKinds kinds,
                                         std::string_view where) {
  return Reader<Rational>(text, where).members(kinds);
}

namespace {
template <class T>
BasicWktPair<T> read_pair(std::string_view line, MemberKinds a_kinds) {
  const std::size_t tab = line.find('\t');
  if (tab == std::string_view::npos) {
    if constexpr (std::is_same_v<T, double>) throw NotFast{};
    throw InvalidInput("expected two WKT geometries separated by a tab (A<TAB>B)");
  }
  BasicWktPair<T> out;
  out.a = Reader<T>(line, "A", 0, tab).members(a_kinds);
  out.b = Reader<T>(line, "B", tab + 1).members(MemberKinds::polygons);
  return out;
}
}  // namespace

WktPair parse_wkt_pair(std::string_view line, MemberKinds a_kinds) {
  return read_pair<Rational>(line, a_kinds);
}

std::optional<GeometryD> parse_wkt_float(std::string_view text) {
  try {
    return Reader<double>(text, {}).geometry();
  } catch (const NotFast&) {
    return std::nullopt;
  }
}

std::optional<std::vector<WktMemberD>> parse_wkt_members_float(std::string_view text,
                                                               MemberKinds kinds) {
  try {
    return Reader<double>(text, {}).members(kinds);
  } catch (const NotFast&) {
    return std::nullopt;
  }
}

std::optional<WktPairD> parse_wkt_pair_float(std::string_view line, MemberKinds a_kinds) {
  try {
    return read_pair<double>(line, a_kinds);
  } catch (const NotFast&) {
    return std::nullopt;
  }
}

std::string format_number(const Rational& v, NumberStyle style) {
  return style == NumberStyle::decimal ? to_decimal_string(v) : clipkit::to_string(v);
}

std::string format_number(double v) {
  return format_double(v == 0 ? 0.0 : v);
}

std::string format_wkt(const Geometry& g, NumberStyle style) {
  return format_geometry(
      g, [style](std::string& out, const Rational& v) { out += format_number(v, style); });
}

std::string format_wkt(const GeometryD& g) {
  return format_geometry(g, [](std::string& out, double v) {
    char buf[32];  // the shortest round trip of a double needs at most 24 characters
    const auto r = std::to_chars(buf, buf + sizeof buf, v == 0 ? 0.0 : v);
    out.append(buf, r.ptr);
  });
}

}  // namespace clipkit::io
