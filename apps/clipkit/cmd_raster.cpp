// clipkit raster: fills polygons and draws lines into a framebuffer, writes
// an image.
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <string>

#include "cli.hpp"
#include "clipkit/core/error.hpp"
#include "clipkit/io/image.hpp"
#include "clipkit/raster/fill.hpp"
#include "clipkit/raster/line.hpp"
#include "commands.hpp"

namespace clipkit::cli {
namespace {

constexpr const char* kRasterHelp = R"(usage: clipkit raster --size WxH -o OUT [options] [FILE|-]

Rasterizes WKT geometries, one per input line (from FILE, or stdin if FILE is
'-' or absent), in window coordinates (origin lower left, pixel (i, j) covers
[i, i+1) x [j, j+1) with its centre at (i + 1/2, j + 1/2)), into a WxH
framebuffer cleared to the background, in input order, and writes it to OUT:
  POLYGON, MULTIPOLYGON  filled: a pixel is covered iff its centre is inside
      under the fill rule, every ring taken as given (a hole is a hole under
      nonzero when it runs against its outer ring; even-odd ignores
      orientation); centres exactly on an edge by the tie rule.
  LINESTRING  drawn segment by segment (a polyline's shared vertices once):
      dda, bresenham: between the pixels containing the vertices;
      diamond: OpenGL's diamond-exit rule on the vertices snapped to the
      subpixel grid (the last pixel of the line is not drawn, as in GL).
  POINT  the pixel containing it (a GL point of size 1).
Every fragment goes through the logic op. Empty lines and lines starting
with '#' are skipped. stdout gets one summary line (fragments: those inside
the framebuffer).

options:
  --size WxH          framebuffer size, 1..65536 each, W*H <= 2^28 (required)
  -o, --output OUT    .png (RGBA), .ppm, .pgm or .pbm (1 = luma < 128) (required)
  --fill RULE         even-odd | nonzero (default) | positive | negative |
                      abs-geq-two (|winding| >= 2)
  --tie RULE          bottom-left (default: Mesa llvmpipe's rule in GL window
                      coordinates: left and bottom edges are inside) | top-left
  --line ALG          dda | bresenham (default) | diamond
  --kernel K          polygon fills: float (default) | fixed | exact
  --subpixel-bits B   the fixed kernel's and the diamond rule's subpixel grid,
                      0..24 (default 8); --frac-bits F is the same setting
  --color R,G,B[,A]   the drawing colour, components in [0, 1] (default 0,0,0,1)
  --background R,G,B[,A]  the clear colour (default 1,1,1,1)
  --logic-op OP       COPY (default), XOR, ... (the 16 GL logic op names)
  --color-end R,G,B[,A]  LINESTRING: the colour of its last fragment, interpolated
                      per fragment from --color (default: --color)
  --stipple PATTERN   LINESTRING: glLineStipple pattern, 16 bits, bit 0 first
                      (0x00FF: dashes of 8); the count runs on across vertices
  --stipple-factor N  glLineStipple factor, 1..256 (default 1)
  --jobs N            fill polygons on N threads (default, and 0: every
                      hardware thread; at most 256): bands of rows, each
                      filled by one thread; the image is the same for any N
  -h, --help          this text

Numbers are read as exact decimals or p/q rationals and converted per kernel:
float: nearest double; fixed: nearest multiple of 2^-B (ties to even);
exact: unchanged. The float and exact kernels cover exactly the pixels whose
centres are inside their input; fixed those of its input snapped to the grid.

example:
  echo 'POLYGON((1 1, 7 1, 4 6, 1 1))' | clipkit raster --size 8x8 -o tri.pbm
  raster: 8x8, 1 geometry, 15 fragments, wrote tri.pbm

exit status: 0 ok, 2 bad input or usage (no image is written, stdout stays empty).
)";

enum class LineAlgorithm { dda, bresenham, diamond };

struct RasterSettings {
  int width = 0, height = 0;
  std::string output;
  raster::FillOptions fill;
  LineAlgorithm line = LineAlgorithm::bresenham;
  KernelId kernel = KernelId::float_kernel;
  raster::Rgba8 color{0, 0, 0, 255};
  raster::Rgba8 background{255, 255, 255, 255};
  raster::LogicOp op = raster::LogicOp::copy;
  raster::LineStyle line_style;  // colours and stipple of LINESTRINGs
};

void parse_size(const std::string& text, RasterSettings& s) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos) throw CliError{"--size", "expected WxH, got '" + excerpt(text) + "'"};
  s.width = static_cast<int>(parse_count("--size", text.substr(0, x), 1, 65536));
  s.height = static_cast<int>(parse_count("--size", text.substr(x + 1), 1, 65536));
  if (static_cast<long long>(s.width) * s.height > (1LL << 28))
    throw CliError{"--size", text + " has more than 2^28 pixels"};
}

raster::Rgba8 parse_color(std::string_view option, const std::string& text) {
  std::vector<double> c;
  std::string_view rest = text;
  for (;;) {
    const auto comma = rest.find(',');
    const std::string what = std::string(option) + ": component " + std::to_string(c.size() + 1);
    c.push_back(round_to_double(parse_rational(rest.substr(0, comma), what)));
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (c.size() != 3 && c.size() != 4)
    throw CliError{std::string(option),
                   "expected R,G,B or R,G,B,A, got " + std::to_string(c.size()) + " numbers"};
  try {
    return raster::rgba_from_unit(c[0], c[1], c[2], c.size() == 4 ? c[3] : 1.0);
  } catch (const InvalidInput& e) {
    throw CliError{std::string(option), e.what()};
  }
}

raster::LogicOp parse_logic_op(const std::string& text) {
  std::string up;
  for (char ch : text) up += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  if (up.rfind("GL_", 0) == 0) up = up.substr(3);
  for (unsigned v = 0; v < 16; ++v) {
    const auto op = static_cast<raster::LogicOp>(v);
    if (raster::to_string(op) == up) return op;
  }
  throw CliError{"--logic-op",
                 "unknown logic op '" + excerpt(text) + "' (CLEAR, AND, ..., XOR, ..., SET)"};
}

// The pixel containing a point: (floor x, floor y), as int32.
raster::Pixel pixel_of(const Point2<Rational>& p, const std::string& at) {
  std::int32_t v[2];
  for (int k = 0; k < 2; ++k) {
    const Rational& c = k == 0 ? p.x : p.y;
    mpz_class f;
    mpz_fdiv_q(f.get_mpz_t(), c.get_num_mpz_t(), c.get_den_mpz_t());
    if (!f.fits_sint_p())
      throw InvalidInput(at + (k == 0 ? " x" : " y") + ": pixel " + f.get_str() +
                         " is outside the int32 range");
    v[k] = static_cast<std::int32_t>(f.get_si());
  }
  return {v[0], v[1]};
}

std::string point_where(std::size_t i) {
  return "point " + std::to_string(i + 1);
}

// Draws one LINESTRING (one strip: the colour runs from --color at its first
// fragment to --color-end at its last, the stipple pattern runs on across
// its vertices); returns the number of fragments written.
std::size_t draw_linestring(raster::Framebuffer& fb, const std::vector<Point2<Rational>>& pts,
                            const RasterSettings& s) {
  if (pts.size() < 2) throw InvalidInput("a LINESTRING needs at least 2 points");
  // Each segment is clipped to the framebuffer before it is stepped (the
  // work follows the visible pixels, whatever the segment's length); the
  // strip keeps every fragment's index, so colours and the stipple count are
  // those of the whole line.
  const int w = fb.width(), h = fb.height();
  raster::ClippedLine strip;
  if (s.line == LineAlgorithm::diamond) {
    const int b = s.fill.subpixel_bits;
    std::vector<Point2<std::int32_t>> g;
    for (std::size_t i = 0; i < pts.size(); ++i)
      g.push_back({FixedKernel::from_rational(pts[i].x, b, point_where(i) + " x"),
                   FixedKernel::from_rational(pts[i].y, b, point_where(i) + " y")});
    for (std::size_t i = 0; i + 1 < g.size(); ++i)
      raster::append_segment(
          strip, raster::diamond_exit_line_in(g[i].x, g[i].y, g[i + 1].x, g[i + 1].y, b, w, h),
          false);
  } else {
    std::vector<raster::Pixel> px;
    for (std::size_t i = 0; i < pts.size(); ++i) px.push_back(pixel_of(pts[i], point_where(i)));
    for (std::size_t i = 0; i + 1 < px.size(); ++i) {
      // The shared vertex is the previous segment's last fragment.
      raster::append_segment(
          strip,
          s.line == LineAlgorithm::bresenham
              ? raster::bresenham_line_in(px[i], px[i + 1], w, h)
              : raster::dda_line_in(px[i].x, px[i].y, px[i + 1].x, px[i + 1].y, w, h),
          i > 0);
    }
  }
  std::uint32_t counter = 0;
  return raster::draw_fragments(fb, strip, s.line_style, counter);
}

template <Kernel K>
std::size_t fill_geometry(const K& k, raster::Framebuffer& fb, const io::Geometry& g,
                          const RasterSettings& s) {
  std::vector<Ring<typename K::FT>> rings;
  for (std::size_t m = 0; m < g.polygons.size(); ++m) {
    const auto& in = g.polygons[m].rings;
    for (std::size_t r = 0; r < in.size(); ++r) {
      Ring<typename K::FT> ring;
      for (std::size_t i = 0; i + 1 < in[r].size(); ++i) {  // drop the closing point
        const std::string at =
            (g.polygons.size() > 1 ? "polygon " + std::to_string(m + 1) + " " : "") + "ring " +
            std::to_string(r + 1) + " point " + std::to_string(i + 1);
        ring.push_back(io::to_kernel(k, in[r][i], at));
      }
      rings.push_back(std::move(ring));
    }
  }
  std::size_t n = 0;
  for (const auto& sp : raster::scan_convert<K>(rings, fb.width(), fb.height(), s.fill)) {
    fb.write_span(sp.y, sp.x0, sp.x1, s.color);
    n += static_cast<std::size_t>(sp.x1 - sp.x0);
  }
  return n;
}

}  // namespace

int run_raster(const std::vector<std::string>& raw_args, std::string& out) {
  std::vector<std::string> args;
  for (const auto& x : raw_args) args.push_back(x == "-o" ? "--output" : x);
  const ParsedArgs a = parse_args("raster", args,
                                  {{"size", true},
                                   {"output", true},
                                   {"fill", true},
                                   {"tie", true},
                                   {"line", true},
                                   {"kernel", true},
                                   {"subpixel-bits", true},
                                   {"frac-bits", true},
                                   {"color", true},
                                   {"background", true},
                                   {"logic-op", true},
                                   {"color-end", true},
                                   {"stipple", true},
                                   {"stipple-factor", true},
                                   {"jobs", true}});
  if (a.help) {
    out = kRasterHelp;
    return 0;
  }
  RasterSettings s;
  if (!a.has("size")) throw CliError{"raster", "--size WxH is required"};
  if (!a.has("output")) throw CliError{"raster", "-o OUT (.png, .ppm, .pgm or .pbm) is required"};
  parse_size(a.get("size", ""), s);
  s.output = a.get("output", "");
  try {
    io::image_format_for_path(s.output);
  } catch (const InvalidInput& e) {
    throw CliError{"-o", e.what()};
  }
  if (a.has("fill")) {
    const auto f = raster::parse_fill_rule(a.get("fill", ""));
    if (!f)
      throw CliError{"--fill",
                     "unknown fill rule '" + excerpt(a.get("fill", "")) +
                         "' (expected even-odd, nonzero, positive, negative or abs-geq-two)"};
    s.fill.fill = *f;
  }
  if (a.has("tie")) {
    const auto t = raster::parse_tie_rule(a.get("tie", ""));
    if (!t)
      throw CliError{
          "--tie", "unknown tie rule '" + excerpt(a.get("tie", "")) + "' (bottom-left, top-left)"};
    s.fill.tie = *t;
  }
  if (a.has("line")) {
    const std::string l = a.get("line", "");
    if (l == "dda") {
      s.line = LineAlgorithm::dda;
    } else if (l == "bresenham") {
      s.line = LineAlgorithm::bresenham;
    } else if (l == "diamond") {
      s.line = LineAlgorithm::diamond;
    } else {
      throw CliError{"--line",
                     "unknown line algorithm '" + excerpt(l) + "' (dda, bresenham, diamond)"};
    }
  }
  if (a.has("kernel")) s.kernel = parse_kernel(a.get("kernel", ""));
  if (a.has("subpixel-bits")) s.fill.subpixel_bits = parse_frac_bits(a.get("subpixel-bits", ""));
  if (a.has("frac-bits")) {
    const int f = parse_frac_bits(a.get("frac-bits", ""));
    if (a.has("subpixel-bits") && f != s.fill.subpixel_bits)
      throw CliError{"--frac-bits", "differs from --subpixel-bits (they are the same setting)"};
    s.fill.subpixel_bits = f;
  }
  if (a.has("color")) s.color = parse_color("--color", a.get("color", ""));
  if (a.has("background")) s.background = parse_color("--background", a.get("background", ""));
  if (a.has("logic-op")) s.op = parse_logic_op(a.get("logic-op", ""));
  s.line_style.c0 = s.color;
  s.line_style.c1 =
      a.has("color-end") ? parse_color("--color-end", a.get("color-end", "")) : s.color;
  if (a.has("stipple")) {
    const std::string t = a.get("stipple", "");
    const bool hex = t.size() > 2 && t[0] == '0' && (t[1] == 'x' || t[1] == 'X');
    const std::string digits = hex ? t.substr(2) : t;
    std::size_t used = 0;
    unsigned long v = 0;
    try {
      v = std::stoul(digits, &used, hex ? 16 : 10);
    } catch (const std::exception&) {
      used = 0;
    }
    if (digits.empty() || used != digits.size() || v > 0xFFFF)
      throw CliError{"--stipple",
                     "expected a 16-bit pattern (0x00FF or 255), got '" + excerpt(t) + "'"};
    s.line_style.stipple.pattern = static_cast<std::uint16_t>(v);
  }
  s.fill.threads = parse_jobs(a);
  if (a.has("stipple-factor"))
    s.line_style.stipple.factor =
        static_cast<int>(parse_count("--stipple-factor", a.get("stipple-factor", ""), 1, 256));

  const std::string text = read_input(input_path("raster", a));
  const auto lines = split_lines(text);
  raster::Framebuffer fb(s.width, s.height);
  fb.clear(s.background);
  fb.set_logic_op(s.op);
  std::size_t geometries = 0, fragments = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (skip_line(lines[i])) continue;
    const std::string where = input_line_where(i + 1);
    try {
      const io::Geometry g = io::parse_wkt(lines[i]);
      ++geometries;
      if (g.empty()) continue;
      switch (g.type) {
        case io::GeometryType::point: {
          const raster::Pixel p = pixel_of(g.points.front(), "point 1");
          if (fb.contains(p.x, p.y)) {
            fb.write(p.x, p.y, s.color);
            ++fragments;
          }
          break;
        }
        case io::GeometryType::linestring:
          fragments += draw_linestring(fb, g.points, s);
          break;
        case io::GeometryType::polygon:
        case io::GeometryType::multipolygon:
          fragments += with_kernel(s.kernel, s.fill.subpixel_bits, [&]<Kernel K>(const K& k) {
            return fill_geometry(k, fb, g, s);
          });
          break;
      }
    } catch (const InvalidInput& e) {
      throw CliError{where, e.what()};
    } catch (const CliError& e) {
      throw CliError{where, e.where + ": " + e.what};
    }
  }
  try {
    io::write_image(s.output, fb);
  } catch (const InvalidInput& e) {
    throw image_error(s.output, e);
  }
  out = "raster: " + std::to_string(s.width) + "x" + std::to_string(s.height) + ", " +
        std::to_string(geometries) + (geometries == 1 ? " geometry, " : " geometries, ") +
        std::to_string(fragments) + (fragments == 1 ? " fragment" : " fragments") + ", wrote " +
        s.output + "\n";
  return 0;
}

}  // namespace clipkit::cli
