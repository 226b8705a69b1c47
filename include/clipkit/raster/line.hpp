// Line rasterization between integer pixel positions: DDA and Bresenham.
//
// As in the seed chapter, endpoints are pixels: the segment runs from the
// centre of pixel (x0, y0) to the centre of pixel (x1, y1) (window
// coordinates, origin lower left, pixel (i, j) centred at (i + 1/2, j + 1/2)).
//
// Both algorithms define the same pixel set, "for each step along the major
// axis, the nearest pixel on the minor axis":
//   - major axis: x if |dx| >= |dy| (so diagonals are x-major), else y;
//   - at major coordinate x0 + k*sx (k = 0 .. |dx|, sx = sign dx) the ideal
//     minor coordinate is y0 + k*dy/|dx|, and the pixel is the nearest
//     integer to it;
//   - TIE RULE: an ideal minor coordinate exactly halfway between two pixels
//     (y0 + n + 1/2) goes to the LARGER one (round half up, floor(v + 1/2)).
//     This is the seed's Bresenham choice (d = 0 is "not negative", so the
//     upper pixel) extended to all octants in absolute window coordinates,
//     which makes the pixel set independent of the drawing direction.
// So a line has max(|dx|, |dy|) + 1 pixels, one per major-axis step, and is
// 8-connected; drawing (p1, p0) gives the same set as (p0, p1), in reverse
// order. A zero-length line is its single pixel.
#pragma once

#include <cmath>
#include <compare>
#include <cstdint>
#include <vector>

#include "clipkit/raster/framebuffer.hpp"

namespace clipkit::raster {

struct Pixel {
  std::int32_t x = 0, y = 0;
  friend bool operator==(const Pixel&, const Pixel&) = default;
  friend auto operator<=>(const Pixel&, const Pixel&) = default;
};

// Bresenham (integers only). Any int32 endpoints; the decision variable is
// int64 (|d| <= 2 * 2^32). Emits max(|dx|, |dy|) + 1 pixels from p0 to p1 by
// calling emit(Pixel). The decision variable of the seed, in the reduced
// octant 0 <= dy' <= dx' (dx' = |major delta|, dy' = |minor delta|):
//   d0 = 2 dy' - dx',  d_{k+1} = d_k + 2 dy'          if the minor coordinate stays,
//                      d_{k+1} = d_k + 2 (dy' - dx')  if it steps;
// it steps when d_k > 0, and when d_k = 0 only if the minor direction is
// positive (the tie rule above). docs/ALGORITHMS.md derives d0.
template <class Emit>
void for_each_bresenham_pixel(Pixel p0, Pixel p1, Emit&& emit) {
  const std::int64_t dx = std::int64_t(p1.x) - p0.x, dy = std::int64_t(p1.y) - p0.y;
  const std::int64_t adx = dx < 0 ? -dx : dx, ady = dy < 0 ? -dy : dy;
  const std::int32_t sx = dx < 0 ? -1 : 1, sy = dy < 0 ? -1 : 1;
  std::int32_t x = p0.x, y = p0.y;
  if (adx >= ady) {
    const bool tie_steps = sy > 0;  // at d == 0, step iff stepping goes up
    std::int64_t d = 2 * ady - adx;
    for (std::int64_t k = 0;; ++k) {
      emit(Pixel{x, y});
      if (k == adx) break;
      if (d > 0 || (d == 0 && tie_steps)) {
        y += sy;
        d += 2 * (ady - adx);
      } else {
        d += 2 * ady;
      }
      x += sx;
    }
  } else {
    const bool tie_steps = sx > 0;
    std::int64_t d = 2 * adx - ady;
    for (std::int64_t k = 0;; ++k) {
      emit(Pixel{x, y});
      if (k == ady) break;
      if (d > 0 || (d == 0 && tie_steps)) {
        x += sx;
        d += 2 * (adx - ady);
      } else {
        d += 2 * adx;
      }
      y += sy;
    }
  }
}

std::vector<Pixel> bresenham_line(Pixel p0, Pixel p1);

// DDA (floating point, the seed's "for each x, the best y"; for slopes above
// 1 the roles of x and y swap). Endpoints are doubles that must be integers
// with |v| < 2^25 (InvalidInput otherwise: NaN, infinity, a fraction, or out
// of range).
//
// Exactness: the seed's incremental form y += m accumulates one rounding per
// step, and after k steps may sit on the wrong side of a half-pixel (it can
// turn an exact tie into a near-tie or the reverse). Here the minor coordinate
// at step k is evaluated as t_k = (k*dy) / |dx| in double (k*dy exact, one
// correctly rounded division) and rounded half up as floor(t_k) +
// (frac(t_k) >= 1/2), where floor and frac of a double are exact. With
// |dx|, |dy| < 2^26 this decides exactly: a half-integer h is a double, and
// for t != h, |t - h| >= 1/(2|dx|) > 2^-53 |t| >= |fl(t) - t| because
// |t| |dx| <= |dy| |dx| < 2^52, so fl(t) lies on the same side of every
// half-integer as t, and equals h exactly when t does. Hence the DDA's pixels
// are exactly the definition above and equal Bresenham's on the same input.
template <class Emit>
void for_each_dda_pixel(double x0, double y0, double x1, double y1, Emit&& emit);

std::vector<Pixel> dda_line(double x0, double y0, double x1, double y1);

// OpenGL's diamond-exit rule (OpenGL 2.1 specification, "Basic Line Segment
// Rasterization") for endpoints with subpixel coordinates: a coordinate v
// means v / 2^frac_bits pixels in window coordinates (0 <= frac_bits <= 16,
// any int32 v; InvalidInput otherwise), so the centre of pixel i is
// (i + 1/2) * 2^frac_bits. With R_f = {(x, y) : |x - x_f| + |y - y_f| < 1/2}
// the open diamond of the pixel f centred at (x_f, y_f), the segment from pa
// to pb produces f iff the segment from pa' to pb' meets R_f and pb' is not in
// R_f, where p' = p - (eps, eps^2) for an infinitesimal eps > 0 (the spec's
// perturbation, which settles endpoints and lines on diamond boundaries).
// Decided exactly: each test is a sign of a polynomial in eps of degree <= 2
// with 128-bit integer coefficients, read lexicographically (the sign for all
// small enough eps). Consequences (tested): a zero-length segment produces
// nothing; x-major segments (|dx| >= |dy|) give at most one pixel per column
// and y-major ones one per row; a segment split at a point on it gives the same
// pixels as the whole, each exactly once (the end pixel of one piece is
// produced by the next: what makes polylines draw shared vertices once). On
// pixel-centre endpoints it is the nearest-pixel line without its last pixel,
// with ties not by the rule above but by the perturbation: towards the line
// moved left, i.e. to the larger y when dy/dx > 0, the smaller y when
// dy/dx < 0 (x-major), to the smaller x (y-major). Pixels are returned in
// order from pa to pb; O(max(|dx|, |dy|)) predicate evaluations.
std::vector<Pixel> diamond_exit_line(std::int32_t xa, std::int32_t ya, std::int32_t xb,
                                     std::int32_t yb, int frac_bits);

// ---- styled lines: colour interpolation and dash patterns -----------------
//
// The fragments of one line (or a polyline: a strip) in drawing order, as
// produced by any of the algorithms above, written through the framebuffer's
// logic op with
//   colour   interpolated from c0 at the first fragment to c1 at the last:
//            fragment k of n gets, per channel, the nearest integer to
//            (c0 (n - 1 - k) + c1 k) / (n - 1), ties to even (exact integer
//            arithmetic; n = 1 gets c0), the parameter running one step per
//            major-axis step as the seed's DDA does;
//   stipple  glLineStipple(factor, pattern): fragment number c of the strip
//            (counting every fragment produced, drawn or not) is drawn iff
//            bit (c / factor) mod 16 of pattern is set, bit 0 first; the
//            counter is the caller's, so a polyline keeps the pattern going
//            across its vertices (pass 0 to start a new strip).
// Pixels outside the framebuffer are clipped (and still counted).
struct LineStipple {
  std::uint16_t pattern = 0xFFFF;  // solid
  int factor = 1;                  // 1 .. 256 (InvalidInput otherwise)
};
struct LineStyle {
  Rgba8 c0{0, 0, 0, 255}, c1{0, 0, 0, 255};
  LineStipple stipple;
};
// Returns the number of fragments written (drawn and inside the framebuffer).
std::size_t draw_fragments(Framebuffer& fb, const std::vector<Pixel>& fragments,
                           const LineStyle& style, std::uint32_t& stipple_counter);

// ---- lines clipped to the framebuffer before stepping ----------------------
//
// The fragments of a line that lie inside a width x height framebuffer
// ([0, width) x [0, height) in pixel indices), found without stepping the
// rest: the work and memory follow the visible pixels (O(width + height) per
// segment), not the line's length. The result is exactly the full line's
// fragments (bresenham_line, dda_line, diamond_exit_line on the same input)
// that lie inside, in the same order, each with its index among all of the
// line's fragments, and the count of all of them, so that colour
// interpolation and the stipple count come out as if every fragment had been
// stepped. How (docs/ALGORITHMS.md §11-14): the segment is clipped to the
// framebuffer's closed rectangle with liang_barsky<ExactKernel> (exact
// parameters t0 <= t1); every visible fragment belongs to a major-axis step
// of the clipped part (Bresenham, DDA: the step's ideal point is in the
// rectangle; diamond: the segment meets the pixel's closed square), so only
// those steps are evaluated, each with its exact state: Bresenham's
// decision variable at the first visible step from integer arithmetic, the
// DDA's offset (stateless per step), the diamond rule's predicate per column.
// The skipped steps are counted: one fragment each for Bresenham and DDA;
// for the diamond rule, one per skipped column or row, since every column
// (x-major) at least three columns away from both endpoints produces exactly
// one fragment, and only such columns are skipped.
struct ClippedLine {
  std::vector<Pixel> pixels;         // the fragments inside, in drawing order
  std::vector<std::uint64_t> index;  // index[i]: pixels[i]'s number among all fragments
  std::uint64_t count = 0;           // all fragments of the line, inside or not
};
// Same preconditions and InvalidInput as bresenham_line / dda_line /
// diamond_exit_line; width, height >= 1.
ClippedLine bresenham_line_in(Pixel p0, Pixel p1, int width, int height);
ClippedLine dda_line_in(double x0, double y0, double x1, double y1, int width, int height);
ClippedLine diamond_exit_line_in(std::int32_t xa, std::int32_t ya, std::int32_t xb, std::int32_t yb,
                                 int frac_bits, int width, int height);
// Appends a segment's clipped fragments to a strip's (a polyline drawn as one
// line): indices move by the strip's count. With drop_first, the segment's
// fragment 0 (the vertex it shares with the previous segment, already the
// previous one's last fragment) is not part of the strip.
void append_segment(ClippedLine& strip, const ClippedLine& segment, bool drop_first);
// draw_fragments for a clipped strip: fragment index k of count gets the
// colour and the stipple bit of fragment k of the whole strip, and the
// stipple counter advances by count (mod 2^32, as when every fragment is
// stepped). Returns the number of fragments written.
std::size_t draw_fragments(Framebuffer& fb, const ClippedLine& strip, const LineStyle& style,
                           std::uint32_t& stipple_counter);

namespace detail {
// Validates one DDA endpoint coordinate; returns it as an integer.
std::int32_t dda_coordinate(double v, const char* which);
// The DDA's minor-axis offset at major step k of a line of `steps` steps
// with minor delta `minor`: t_k = fl(k * minor / steps) rounded half up.
inline std::int32_t dda_minor_offset(std::int64_t k, double minor, double steps) {
  if (steps == 0) return 0;
  const double t = (static_cast<double>(k) * minor) / steps;  // the only rounding
  const double fl = std::floor(t);
  return static_cast<std::int32_t>(fl) + ((t - fl) >= 0.5 ? 1 : 0);
}
}  // namespace detail

template <class Emit>
void for_each_dda_pixel(double x0d, double y0d, double x1d, double y1d, Emit&& emit) {
  const std::int32_t x0 = detail::dda_coordinate(x0d, "x0"), y0 = detail::dda_coordinate(y0d, "y0");
  detail::dda_coordinate(x1d, "x1");
  detail::dda_coordinate(y1d, "y1");
  const double dx = x1d - x0d, dy = y1d - y0d;  // exact: integers below 2^26
  const bool x_major = (dx < 0 ? -dx : dx) >= (dy < 0 ? -dy : dy);
  const double major = x_major ? dx : dy, minor = x_major ? dy : dx;
  const double steps = major < 0 ? -major : major;
  const std::int32_t smajor = major < 0 ? -1 : 1;
  const std::int32_t n = static_cast<std::int32_t>(steps);
  for (std::int32_t k = 0; k <= n; ++k) {
    const std::int32_t offset = detail::dda_minor_offset(k, minor, steps);
    const std::int32_t a = (x_major ? x0 : y0) + k * smajor, b = (x_major ? y0 : x0) + offset;
    emit(x_major ? Pixel{a, b} : Pixel{b, a});
  }
}

}  // namespace clipkit::raster
