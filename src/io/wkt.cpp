#include "clipkit/io/wkt.hpp"

#include <cctype>

#include "clipkit/core/error.hpp"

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

// Recursive-descent reader over one string; `pos_` is a 0-based index.
class Reader {
 public:
  Reader(std::string_view text, std::string_view where) : s_(text), where_(where) {}

  Geometry geometry() {
    skip_space();
    const std::size_t kw_at = pos_;
    const std::string kw = upper(word());
    if (kw.empty())
      fail(kw_at,
           "expected a geometry type (POINT, LINESTRING, POLYGON or MULTIPOLYGON)" + found());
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
      fail(kw_at, "unknown geometry type '" + kw +
                      "' (expected POINT, LINESTRING, POLYGON or MULTIPOLYGON)");
    }
    skip_space();
    if (is_alpha(peek())) {
      const std::size_t at = pos_;
      const std::string w = upper(word());
      if (w == "Z" || w == "M" || w == "ZM")
        fail(at, "only 2D coordinates are supported ('" + w + "' given)");
      if (w != "EMPTY") fail(at, "expected '(' or EMPTY but found '" + w + "'");
    } else {
      switch (g.type) {
        case GeometryType::point:
          expect('(');
          g.points.push_back(coordinate());
          expect(')');
          break;
        case GeometryType::linestring: {
          const std::size_t at = pos_;
          g.points = coordinate_list();
          if (g.points.size() < 2)
            fail(at, "a LINESTRING needs at least 2 points (" + std::to_string(g.points.size()) +
                         " given)");
          break;
        }
        case GeometryType::polygon:
          g.polygons.push_back(polygon());
          break;
        case GeometryType::multipolygon:
          expect('(');
          g.polygons.push_back(polygon());
          while (list_continues()) g.polygons.push_back(polygon());
          break;
      }
    }
    skip_space();
    if (pos_ < s_.size()) fail(pos_, "unexpected text after the geometry" + found());
    return g;
  }

 private:
  std::string_view s_;
  std::string_view where_;
  std::size_t pos_ = 0;

  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw InvalidInput(prefix(at) + what);
  }
  std::string prefix(std::size_t at) const {
    std::string p;
    if (!where_.empty()) {
      p.append(where_);
      p.append(": ");
    }
    return p + "column " + std::to_string(at + 1) + ": ";
  }
  std::string found() const {
    if (pos_ >= s_.size()) return " but the text ended";
    std::size_t end = pos_ + 1;
    if (!is_delim(s_[pos_]))
      while (end < s_.size() && !is_delim(s_[end]) && end - pos_ < 24) ++end;
    return " but found '" + std::string(s_.substr(pos_, end - pos_)) + "'";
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
  Rational number() {
    skip_space();
    const std::size_t b = pos_;
    while (pos_ < s_.size() && !is_delim(s_[pos_])) ++pos_;
    if (pos_ == b) fail(b, "expected a number" + found());
    const std::string where = prefix(b);
    // parse_rational prefixes "<where>: "; drop our trailing ": ".
    return parse_rational(s_.substr(b, pos_ - b),
                          std::string_view(where).substr(0, where.size() - 2));
  }
  Point2<Rational> coordinate() {
    Point2<Rational> p;
    p.x = number();
    skip_space();
    if (peek() == ',' || peek() == ')' || peek() == '(' || pos_ >= s_.size())
      fail(pos_, "expected a second coordinate (y)" + found());
    p.y = number();
    skip_space();
    if (pos_ < s_.size() && !is_delim(peek()))
      fail(pos_, "expected ',' or ')' after the x y pair" + found() +
                     " (only 2D coordinates are supported)");
    return p;
  }
  std::vector<Point2<Rational>> coordinate_list() {
    expect('(');
    std::vector<Point2<Rational>> pts;
    pts.push_back(coordinate());
    while (list_continues()) pts.push_back(coordinate());
    return pts;
  }
  Ring<Rational> ring() {
    skip_space();
    const std::size_t at = pos_;
    Ring<Rational> r = coordinate_list();
    if (r.size() < 4)
      fail(at, "a polygon ring needs at least 4 points (" + std::to_string(r.size()) + " given)");
    if (!(r.front() == r.back()))
      fail(at, "polygon ring is not closed (its first point " + clipkit::to_string(r.front().x) +
                   " " + clipkit::to_string(r.front().y) + " differs from its last point " +
                   clipkit::to_string(r.back().x) + " " + clipkit::to_string(r.back().y) + ")");
    return r;
  }
  BasicPolygon<Rational> polygon() {
    expect('(');
    BasicPolygon<Rational> p;
    p.rings.push_back(ring());
    while (list_continues()) p.rings.push_back(ring());
    return p;
  }
};

template <class T, class F>
std::string format_geometry(const BasicGeometry<T>& g, F&& num) {
  std::string out(to_string(g.type));
  if (g.empty()) return out + " EMPTY";
  auto coords = [&](const std::vector<Point2<T>>& pts) {
    std::string s = "(";
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (i) s += ", ";
      s += num(pts[i].x);
      s += ' ';
      s += num(pts[i].y);
    }
    return s + ")";
  };
  auto polygon = [&](const BasicPolygon<T>& p) {
    std::string s = "(";
    for (std::size_t i = 0; i < p.rings.size(); ++i) {
      if (i) s += ", ";
      s += coords(p.rings[i]);
    }
    return s + ")";
  };
  switch (g.type) {
    case GeometryType::point:
    case GeometryType::linestring:
      out += coords(g.points);
      break;
    case GeometryType::polygon:
      out += polygon(g.polygons.front());
      break;
    case GeometryType::multipolygon:
      out += '(';
      for (std::size_t i = 0; i < g.polygons.size(); ++i) {
        if (i) out += ", ";
        out += polygon(g.polygons[i]);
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
  return Reader(text, where).geometry();
}

std::string format_number(const Rational& v, NumberStyle style) {
  return style == NumberStyle::decimal ? to_decimal_string(v) : clipkit::to_string(v);
}

std::string format_number(double v) {
  return format_double(v == 0 ? 0.0 : v);
}

std::string format_wkt(const Geometry& g, NumberStyle style) {
  return format_geometry(g, [style](const Rational& v) { return format_number(v, style); });
}

std::string format_wkt(const GeometryD& g) {
  return format_geometry(g, [](double v) { return format_number(v); });
}

}  // namespace clipkit::io
