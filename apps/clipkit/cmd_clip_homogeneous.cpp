// clipkit clip-homogeneous: segments (8 numbers a line) and, on lines that
// start with POLYGON, polygons with per-vertex attributes.
#include <cctype>

#include "cli.hpp"
#include "clipkit/clip/line_clip.hpp"
#include "clipkit/clip/polygon_homogeneous.hpp"
#include "commands.hpp"

namespace clipkit::cli {
namespace {

constexpr const char* kHomogeneousHelp = R"(usage: clipkit clip-homogeneous [options] [FILE|-]

Clips segments and polygons in homogeneous clip coordinates against the view
volume -w <= x <= w, -w <= y <= w, -w <= z <= w (before the perspective
division).

Segments. A line of 8 numbers separated by blanks holds the endpoints
'x0 y0 z0 w0 x1 y1 z1 w1'. Its output line is either
  x0 y0 z0 w0 x1 y1 z1 w1 t0 t1
the clipped segment (input direction) followed by the parameters t0 <= t1 of
its endpoints on the input segment a + t (b - a), or the single word
  EMPTY
when no point of the segment is in the volume. t0 = 0 and t1 = 1 means the
segment was accepted unchanged.

Polygons. A line starting with the word POLYGON holds the vertices of one
polygon, separated by commas; each vertex is 'x y z w' followed by N
attribute values (N from --attributes, default 0):
  POLYGON x y z w a1 .. aN, x y z w a1 .. aN, ...
The ring is closed implicitly (do not repeat the first vertex). Its output
line is the clipped polygon in the same syntax,
  POLYGON x y z w a1 .. aN, ...
(Sutherland-Hodgman, one stage per plane, starting from the first input
vertex) or EMPTY when no point of the polygon is in the volume. Attributes
(colours, texture coordinates, ...) are interpolated linearly in clip space
along the edges, in a direction that does not depend on the polygon, so
polygons sharing an edge get identical vertices and attributes on it (a mesh
stays crack-free). Attributes are doubles (the exact kernel computes them
exactly and rounds once). A result can be degenerate (1 or 2 vertices) when
the polygon only touches the volume. Output vertices at (0, 0, 0, 0), where a
polygon's plane passes through the eye, are removed: every output vertex has
w > 0.

Empty lines and '#' lines are skipped. (0, 0, 0, 0) is not a homogeneous
point and is an error, in segments and polygons; so it is never written: a
segment through it (antipodal endpoints) clipped to the part between an
endpoint and (0, 0, 0, 0) is one projective point, written as that endpoint
twice with its parameter twice.

options:
  --kernel K        float (default) | fixed | exact
  --frac-bits F     fractional bits of the fixed kernel, 0..24 (default 8)
  --attributes N    attribute values per polygon vertex, 0..1024 (default 0)
  --decimal         decimals instead of p/q tokens (fixed and exact kernels)
  -h, --help        this text

Parameters are written as doubles by the float and fixed kernels (their
parameter type) and exactly by the exact kernel; attributes always as doubles.

examples:
  echo '-2 0 0 1 2 0 0 1' | clipkit clip-homogeneous --kernel exact
  -1 0 0 1 1 0 0 1 1/4 3/4
  echo 'POLYGON 0 0 0 1 0, 2 0 0 1 10, 0 1 0 1 20' |
    clipkit clip-homogeneous --kernel exact --attributes 1
  POLYGON 0 0 0 1 0, 1 0 0 1 5, 1 1/2 0 1 15, 0 1 0 1 20

exit status: 0 ok, 2 bad input or usage (nothing is written to stdout).
)";

constexpr const char* kBlanks = " \t\f\v\r";

// Calls f(token, column) for each blank-separated token of line[from, to).
template <class F>
int for_each_token(std::string_view line, std::size_t from, std::size_t to, F&& f) {
  int count = 0;
  std::size_t pos = from;
  for (;;) {
    pos = line.find_first_not_of(kBlanks, pos);
    if (pos == std::string_view::npos || pos >= to) break;
    const std::size_t end = std::min(line.find_first_of(kBlanks, pos), to);
    f(line.substr(pos, end - pos), pos + 1, count);
    ++count;
    pos = end;
  }
  return count;
}

// The position just after a leading (case-insensitive) POLYGON keyword, or npos.
std::size_t polygon_keyword_end(std::string_view line) {
  const std::size_t pos = line.find_first_not_of(kBlanks);
  constexpr std::string_view kw = "POLYGON";
  if (pos == std::string_view::npos || line.size() - pos < kw.size()) return std::string_view::npos;
  for (std::size_t i = 0; i < kw.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(line[pos + i])) != kw[i])
      return std::string_view::npos;
  const std::size_t end = pos + kw.size();
  if (end < line.size() && std::string_view(kBlanks).find(line[end]) == std::string_view::npos)
    return std::string_view::npos;
  return end;
}

template <Kernel K>
void clip_segment_line(const K& k, std::string_view line, const Settings& st, std::string& out) {
  using FT = typename K::FT;
  FT v[8];
  const int count =
      for_each_token(line, 0, line.size(), [&](std::string_view tok, std::size_t col, int i) {
        const std::string at = "column " + std::to_string(col);
        const Rational q = parse_rational(tok, at);
        if (i < 8) v[i] = k.read(q, at);
      });
  if (count != 8)
    throw InvalidInput("expected 8 numbers (x0 y0 z0 w0 x1 y1 z1 w1), found " +
                       std::to_string(count));
  const HSegment<FT> s{{v[0], v[1], v[2], v[3]}, {v[4], v[5], v[6], v[7]}};
  const HClipResult<K> r = clip<FT, K>(s);
  if (r.status == ClipStatus::rejected) {
    out += "EMPTY\n";
    return;
  }
  // A segment through the 4D origin (antipodal endpoints) can be clipped to
  // the part from an endpoint a to the origin. Every point of it but the
  // origin is a positive multiple of a: one projective point, which the
  // origin (not a homogeneous point, rejected as input) adds nothing to. It
  // is written as the degenerate segment a a with a's parameter twice, so
  // that the output is always valid input (docs/CLI.md).
  auto origin = [](const HPoint<FT>& p) {
    for (int c = 0; c < 4; ++c)
      if (K::sign(p[c]) != 0) return false;
    return true;
  };
  HPoint<FT> a = r.segment.a, b = r.segment.b;
  auto t0 = r.t0, t1 = r.t1;
  if (origin(b)) {
    b = a;
    t1 = t0;
  } else if (origin(a)) {
    a = b;
    t0 = t1;
  }
  for (const auto* p : {&a, &b})
    for (int c = 0; c < 4; ++c) out += io::format(k, (*p)[c], st.style) + " ";
  out += io::format_param(k, t0, st.style) + " " + io::format_param(k, t1, st.style) + "\n";
}

template <Kernel K>
void clip_polygon_line(const K& k, std::string_view line, std::size_t start, const Settings& st,
                       std::size_t na, std::string& out) {
  using FT = typename K::FT;
  HPolygon<FT> poly;
  poly.attribute_count = na;
  const std::size_t per_vertex = 4 + na;
  const bool blank = line.find_first_not_of(kBlanks, start) == std::string_view::npos;
  for (std::size_t from = start; !blank;) {
    const std::size_t comma = std::min(line.find(',', from), line.size());
    const std::string vertex = "vertex " + std::to_string(poly.vertices.size() + 1);
    HPoint<FT> p;
    const int count =
        for_each_token(line, from, comma, [&](std::string_view tok, std::size_t col, int i) {
          const std::string at = vertex + ": column " + std::to_string(col);
          const Rational q = parse_rational(tok, at);
          if (std::size_t(i) < 4)
            p[i] = k.read(q, at);
          else if (std::size_t(i) < per_vertex)
            poly.attributes.push_back(round_to_double(q));
        });
    if (std::size_t(count) != per_vertex)
      throw InvalidInput(vertex + ": expected " + std::to_string(per_vertex) +
                         " numbers (x y z w and " + std::to_string(na) + " attribute" +
                         (na == 1 ? "" : "s") + "), found " + std::to_string(count));
    poly.vertices.push_back(p);
    if (comma == line.size()) break;
    from = comma + 1;
  }
  const HPolygonClip<FT> r = clip<FT, K>(poly);
  if (r.empty()) {
    out += "EMPTY\n";
    return;
  }
  out += "POLYGON";
  for (std::size_t i = 0; i < r.polygon.vertices.size(); ++i) {
    out += i == 0 ? " " : ", ";
    const auto& v = r.polygon.vertices[i];
    for (int c = 0; c < 4; ++c) {
      if (c > 0) out += ' ';
      out += io::format(k, v[c], st.style);
    }
    const double* a = r.polygon.attributes_of(i);
    for (std::size_t c = 0; c < na; ++c) out += " " + io::format_number(a[c]);
  }
  out += '\n';
}

template <Kernel K>
void clip_homogeneous_lines(const K& k, const std::vector<std::string_view>& lines,
                            const Settings& st, std::size_t na, std::string& out) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (skip_line(lines[i])) continue;
    const std::string where = input_line_where(i + 1);
    try {
      const std::size_t kw = polygon_keyword_end(lines[i]);
      if (kw == std::string_view::npos)
        clip_segment_line(k, lines[i], st, out);
      else
        clip_polygon_line(k, lines[i], kw, st, na, out);
    } catch (const InvalidInput& e) {
      throw CliError{where, e.what()};
    }
  }
}

}  // namespace

int run_clip_homogeneous(const std::vector<std::string>& args, std::string& out) {
  const ParsedArgs a =
      parse_args("clip-homogeneous", args,
                 {{"kernel", true}, {"frac-bits", true}, {"attributes", true}, {"decimal", false}});
  if (a.help) {
    out = kHomogeneousHelp;
    return 0;
  }
  const Settings st = common_settings(a);
  const std::size_t na =
      a.has("attributes")
          ? static_cast<std::size_t>(parse_count("--attributes", a.get("attributes", ""), 0, 1024))
          : 0;
  const std::string text = read_input(input_path("clip-homogeneous", a));
  const auto lines = split_lines(text);
  with_kernel(st, [&]<Kernel K>(const K& k) { clip_homogeneous_lines(k, lines, st, na, out); });
  return 0;
}

}  // namespace clipkit::cli
