// clipkit clip, clipkit clip-homogeneous.
#include <optional>

#include "cli.hpp"
#include "clipkit/clip/line_clip.hpp"
#include "commands.hpp"

namespace clipkit::cli {
namespace {

constexpr const char* kClipHelp = R"(usage: clipkit clip --window WINDOW [options] [FILE|-]

Clips line segments against a window. Reads one WKT LINESTRING with exactly
two points per input line (from FILE, or stdin if FILE is '-' or absent) and
writes one line per segment: the clipped LINESTRING (same direction as the
input; a single point is written as a LINESTRING with two equal points), or
'LINESTRING EMPTY' if no point of the segment is in the closed window.
Empty lines and lines whose first non-blank character is '#' are skipped
(they produce no output line).

options:
  --window xmin,ymin,xmax,ymax   axis-aligned window (xmin < xmax, ymin < ymax)
  --window 'POLYGON((...))'      convex window (either orientation; implies
                                 --algorithm cyrus-beck)
  --algorithm A    cohen-sutherland | liang-barsky (default) | cyrus-beck
  --kernel K       float (default) | fixed | exact
  --frac-bits F    fractional bits of the fixed kernel, 0..24 (default 8)
  --decimal        write fixed and exact coordinates as decimals instead of
                   exact p/q tokens (exact for terminating decimals; others
                   are written as the shortest decimal of the nearest double)
  -h, --help       this text

Numbers are read as exact decimals or p/q rationals and converted per kernel:
float: nearest double; fixed: nearest multiple of 2^-F (ties to even);
exact: unchanged. Output: float coordinates as the shortest round-trip
decimal; fixed and exact as integers or p/q (or decimals with --decimal).

example:
  echo 'LINESTRING(-1 1/3, 2 1/3)' | clipkit clip --window 0,0,1,1 --kernel exact
  LINESTRING(0 1/3, 1 1/3)

exit status: 0 ok, 2 bad input or usage (nothing is written to stdout).
)";

constexpr const char* kHomogeneousHelp = R"(usage: clipkit clip-homogeneous [options] [FILE|-]

Clips segments in homogeneous clip coordinates against the view volume
-w <= x <= w, -w <= y <= w, -w <= z <= w (before the perspective division).
Each input line holds 8 numbers separated by blanks: the endpoints
'x0 y0 z0 w0 x1 y1 z1 w1'. Each output line is either
  x0 y0 z0 w0 x1 y1 z1 w1 t0 t1
the clipped segment (input direction) followed by the parameters t0 <= t1 of
its endpoints on the input segment a + t (b - a), or the single word
  EMPTY
when no point of the segment is in the volume. t0 = 0 and t1 = 1 means the
segment was accepted unchanged. Empty lines and '#' lines are skipped.
(0, 0, 0, 0) is not a homogeneous point and is an error.

options:
  --kernel K       float (default) | fixed | exact
  --frac-bits F    fractional bits of the fixed kernel, 0..24 (default 8)
  --decimal        decimals instead of p/q tokens (fixed and exact kernels)
  -h, --help       this text

Parameters are written as doubles by the float and fixed kernels (their
parameter type) and exactly by the exact kernel.

example:
  echo '-2 0 0 1 2 0 0 1' | clipkit clip-homogeneous --kernel exact
  -1 0 0 1 1 0 0 1 1/4 3/4

exit status: 0 ok, 2 bad input or usage (nothing is written to stdout).
)";

struct Settings {
  KernelId kernel = KernelId::float_kernel;
  int frac_bits = FixedKernel::kDefaultFracBits;
  io::NumberStyle style = io::NumberStyle::exact;
};

Settings common_settings(const ParsedArgs& a) {
  Settings s;
  if (a.has("kernel")) s.kernel = parse_kernel(a.get("kernel", ""));
  if (a.has("frac-bits")) s.frac_bits = parse_frac_bits(a.get("frac-bits", ""));
  if (a.flag("decimal")) s.style = io::NumberStyle::decimal;
  return s;
}

// The --window argument: a box, or the vertices of a convex polygon.
struct WindowSpec {
  std::optional<Box2<Rational>> box;
  std::vector<Point2<Rational>> ring;  // closed ring as written
};

WindowSpec parse_window(const std::string& text) {
  WindowSpec w;
  const auto first = text.find_first_not_of(" \t");
  if (first != std::string::npos && std::isalpha(static_cast<unsigned char>(text[first])) != 0) {
    const io::Geometry g = io::parse_wkt(text, "--window");
    if (g.type != io::GeometryType::polygon)
      throw CliError{"--window", "expected xmin,ymin,xmax,ymax or a POLYGON, got a " +
                                     std::string(io::to_string(g.type))};
    if (g.empty()) throw CliError{"--window", "POLYGON EMPTY is not a window"};
    if (g.polygons.front().rings.size() != 1)
      throw CliError{"--window", "a window polygon must not have holes"};
    w.ring = g.polygons.front().rings.front();
    return w;
  }
  std::vector<Rational> v;
  std::string_view rest = text;
  for (int i = 0;; ++i) {
    const auto comma = rest.find(',');
    std::string_view tok = rest.substr(0, comma);
    while (!tok.empty() && (tok.front() == ' ' || tok.front() == '\t')) tok.remove_prefix(1);
    while (!tok.empty() && (tok.back() == ' ' || tok.back() == '\t')) tok.remove_suffix(1);
    static constexpr const char* kNames[] = {"xmin", "ymin", "xmax", "ymax"};
    if (i < 4) {
      v.push_back(parse_rational(tok, std::string("--window: ") + kNames[i]));
    } else {
      v.emplace_back();
    }
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (v.size() != 4)
    throw CliError{"--window", "expected xmin,ymin,xmax,ymax (4 numbers) or a WKT POLYGON, got " +
                                   std::to_string(v.size()) + " numbers"};
  w.box = Box2<Rational>{v[0], v[1], v[2], v[3]};
  return w;
}

std::string line_where(std::size_t n) {
  return "line " + std::to_string(n);
}

template <Kernel K>
void clip_lines(const std::vector<std::string_view>& lines, const WindowSpec& spec,
                LineAlgorithm alg, const Settings& st, std::string& out) {
  using FT = typename K::FT;
  const int F = st.frac_bits;
  std::optional<Box2<FT>> box;
  std::optional<ConvexWindow<K>> convex;
  if (spec.box) {
    const Box2<Rational>& b = *spec.box;
    box = Box2<FT>{K::from_rational(b.xmin, F, "--window: xmin"),
                   K::from_rational(b.ymin, F, "--window: ymin"),
                   K::from_rational(b.xmax, F, "--window: xmax"),
                   K::from_rational(b.ymax, F, "--window: ymax")};
    if constexpr (std::is_same_v<K, FixedKernel>) {
      const bool valid = b.xmin < b.xmax && b.ymin < b.ymax;
      if (valid && (box->xmin >= box->xmax || box->ymin >= box->ymax))
        throw InvalidInput("--window: the window collapses on the fixed grid of 2^-" +
                           std::to_string(F) + " (min and max round to the same grid value " +
                           "or cross); use a larger --frac-bits");
    }
    validate_window<K>(*box, "--window");
  } else {
    std::vector<typename K::Point> ring;
    for (std::size_t i = 0; i < spec.ring.size(); ++i) {
      const std::string at = "--window: vertex " + std::to_string(i + 1);
      ring.push_back(
          {K::from_rational(spec.ring[i].x, F, at), K::from_rational(spec.ring[i].y, F, at)});
    }
    convex = ConvexWindow<K>::make(std::move(ring), "--window");
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (skip_line(lines[i])) continue;
    const std::string where = line_where(i + 1);
    try {
      const io::Geometry g = io::parse_wkt(lines[i]);
      if (g.type != io::GeometryType::linestring || g.points.size() != 2)
        throw InvalidInput(
            "expected a LINESTRING with exactly 2 points, got " +
            (g.empty() ? std::string(io::to_string(g.type)) + " EMPTY"
                       : (g.type == io::GeometryType::linestring
                              ? "a LINESTRING with " + std::to_string(g.points.size()) + " points"
                              : "a " + std::string(io::to_string(g.type)))));
      Segment2<FT> s;
      s.a = {K::from_rational(g.points[0].x, F, "point 1"),
             K::from_rational(g.points[0].y, F, "point 1")};
      s.b = {K::from_rational(g.points[1].x, F, "point 2"),
             K::from_rational(g.points[1].y, F, "point 2")};
      const LineClipResult<K> r = box ? clip<FT, K>(s, *box, alg) : clip<FT, K>(s, *convex);
      if (r.status == ClipStatus::rejected) {
        out += "LINESTRING EMPTY\n";
        continue;
      }
      out += "LINESTRING(";
      out += format_coord<K>(r.segment.a.x, F, st.style) + " " +
             format_coord<K>(r.segment.a.y, F, st.style) + ", ";
      out += format_coord<K>(r.segment.b.x, F, st.style) + " " +
             format_coord<K>(r.segment.b.y, F, st.style) + ")\n";
    } catch (const InvalidInput& e) {
      throw CliError{where, e.what()};
    }
  }
}

template <Kernel K>
void clip_homogeneous_lines(const std::vector<std::string_view>& lines, const Settings& st,
                            std::string& out) {
  using FT = typename K::FT;
  const int F = st.frac_bits;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (skip_line(lines[i])) continue;
    const std::string where = line_where(i + 1);
    try {
      const std::string_view line = lines[i];
      FT v[8];
      int count = 0;
      std::size_t pos = 0;
      for (;;) {
        pos = line.find_first_not_of(" \t\f\v\r", pos);
        if (pos == std::string_view::npos) break;
        const std::size_t end = std::min(line.find_first_of(" \t\f\v\r", pos), line.size());
        const std::string at = "column " + std::to_string(pos + 1);
        const Rational q = parse_rational(line.substr(pos, end - pos), at);
        if (count < 8) v[count] = K::from_rational(q, F, at);
        ++count;
        pos = end;
      }
      if (count != 8)
        throw InvalidInput("expected 8 numbers (x0 y0 z0 w0 x1 y1 z1 w1), found " +
                           std::to_string(count));
      const HSegment<FT> s{{v[0], v[1], v[2], v[3]}, {v[4], v[5], v[6], v[7]}};
      const HClipResult<K> r = clip<FT, K>(s);
      if (r.status == ClipStatus::rejected) {
        out += "EMPTY\n";
        continue;
      }
      for (const auto* p : {&r.segment.a, &r.segment.b})
        for (int k = 0; k < 4; ++k) out += format_coord<K>((*p)[k], F, st.style) + " ";
      out += format_param<K>(r.t0, st.style) + " " + format_param<K>(r.t1, st.style) + "\n";
    } catch (const InvalidInput& e) {
      throw CliError{where, e.what()};
    }
  }
}

}  // namespace

int run_clip(const std::vector<std::string>& args, std::string& out) {
  const ParsedArgs a = parse_args("clip", args,
                                  {{"window", true},
                                   {"algorithm", true},
                                   {"kernel", true},
                                   {"frac-bits", true},
                                   {"decimal", false}});
  if (a.help) {
    out = kClipHelp;
    return 0;
  }
  const Settings st = common_settings(a);
  if (!a.has("window")) throw CliError{"clip", "--window is required (see 'clipkit clip --help')"};
  WindowSpec window;
  try {
    window = parse_window(a.get("window", ""));
  } catch (const InvalidInput& e) {
    throw error_at("--window", e);
  }
  LineAlgorithm alg = window.box ? LineAlgorithm::liang_barsky : LineAlgorithm::cyrus_beck;
  if (a.has("algorithm")) {
    try {
      alg = parse_line_algorithm(a.get("algorithm", ""));
    } catch (const InvalidInput& e) {
      throw error_at("--algorithm", e);
    }
    if (!window.box && alg != LineAlgorithm::cyrus_beck)
      throw CliError{"--algorithm", "a POLYGON window is clipped by cyrus-beck only (got " +
                                        std::string(to_string(alg)) + ")"};
  }
  const std::string text = read_input(input_path("clip", a));
  const auto lines = split_lines(text);
  with_kernel(st.kernel, [&]<Kernel K>() {
    try {
      clip_lines<K>(lines, window, alg, st, out);
    } catch (const InvalidInput& e) {
      throw error_at("--window", e);  // window conversion and validation
    }
  });
  return 0;
}

int run_clip_homogeneous(const std::vector<std::string>& args, std::string& out) {
  const ParsedArgs a = parse_args("clip-homogeneous", args,
                                  {{"kernel", true}, {"frac-bits", true}, {"decimal", false}});
  if (a.help) {
    out = kHomogeneousHelp;
    return 0;
  }
  const Settings st = common_settings(a);
  const std::string text = read_input(input_path("clip-homogeneous", a));
  const auto lines = split_lines(text);
  with_kernel(st.kernel, [&]<Kernel K>() { clip_homogeneous_lines<K>(lines, st, out); });
  return 0;
}

}  // namespace clipkit::cli
