// glBitmap-style blits: the current raster position, bitmaps, and the seed
// chapter's bitmap/XOR program.
//
// Source: the OpenGL 2.1 specification, sections "Current Raster Position",
// "Unpacking" (of pixel rectangles) and "Bitmaps", and the glBitmap,
// glRasterPos and glPixelStore reference pages (KhronosGroup/OpenGL-Refpages,
// gl2.1). What is modelled:
//
// Raster position (glRasterPos2d/2f/2i, z = 0, w = 1). The point goes through
// the projection (here always a gluOrtho2D(left, right, bottom, top) with an
// identity modelview) into clip coordinates; if it is outside the clip volume
// the raster position becomes INVALID and every glBitmap is ignored (nothing
// drawn, raster position not advanced) until a new valid one is set. For
// gluOrtho2D the clip test -w <= x_c <= w reduces exactly to "x between left
// and right, inclusive" (and y between bottom and top); z = 0 is always inside
// because gluOrtho2D uses near = -1, far = 1. A valid point is mapped to
// window coordinates by the viewport transform,
//     x_w = vx + (x - left) * vw / (right - left),
//     y_w = vy + (y - bottom) * vh / (top - bottom).
// clipkit keeps x_w, y_w as exact rationals (GL stores floats; on the seed's
// integer inputs the two agree). Setting the raster position also latches the
// current colour (glColor) as the raster colour, which glBitmap writes.
//
// Bitmap (glBitmap(width, height, xorig, yorig, xmove, ymove, bits)). With a
// valid raster position (x_r, y_r), the bitmap's lower-left corner goes to
//     x_ll = floor(x_r - xorig),  y_ll = floor(y_r - yorig)       (computed exactly)
// and bit (r, c) — row r counted from the BOTTOM row (r = 0 is the first row
// in memory), column c from the left — produces a fragment at pixel
// (x_ll + c, y_ll + r) if the bit is 1; 0-bits produce nothing, so those
// pixels keep their value. Row r starts at byte r * stride, where
//     stride = alignment * ceil(ceil(width / 8) / alignment)   (GL_UNPACK_ALIGNMENT,
// default 4), and column c is bit (c mod 8) of byte c / 8: most significant
// bit first by default (bit 7 - c mod 8), least significant first with
// GL_UNPACK_LSB_FIRST. Each fragment writes the raster colour through the
// framebuffer's logic op (Framebuffer::write), fragments outside the
// framebuffer are clipped away, and afterwards the raster position moves by
// (xmove, ymove) — it stays valid even if it leaves the window.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "clipkit/core/rational.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "clipkit/raster/viewport.hpp"

namespace clipkit::raster {

// gluOrtho2D(left, right, bottom, top): finite, left != right, bottom != top.
struct Ortho2D {
  double left = -1, right = 1, bottom = -1, top = 1;
};

// glViewport(x, y, width, height): width, height >= 0 (Viewport is
// raster/viewport.hpp's; its depth range plays no part here).

// glPixelStorei(GL_UNPACK_ALIGNMENT / GL_UNPACK_LSB_FIRST, ...).
struct PixelStore {
  int unpack_alignment = 4;  // 1, 2, 4 or 8
  bool unpack_lsb_first = false;
};

// Bytes per bitmap row: alignment * ceil(ceil(width / 8) / alignment).
// Throws InvalidInput for a negative width or an alignment not in {1, 2, 4, 8}.
std::size_t bitmap_row_stride(int width, int alignment);

// The GL state glRasterPos and glBitmap read and write. Initial state as in
// GL: raster position (0, 0) valid, current and raster colour (1, 1, 1, 1).
class RasterState {
 public:
  // Throws InvalidInput for a degenerate or non-finite projection or a
  // negative viewport size.
  RasterState(Ortho2D projection, Viewport viewport);

  void set_projection(Ortho2D projection);
  void set_viewport(Viewport viewport);
  const Ortho2D& projection() const { return proj_; }
  const Viewport& viewport() const { return vp_; }

  // glColor: the current colour, latched as raster colour by raster_pos().
  void set_color(Rgba8 c) { current_color_ = c; }
  Rgba8 color() const { return current_color_; }

  // glRasterPos2d/2f (pass the float's value) and glRasterPos2i. Throws
  // InvalidInput for NaN or infinity; a point outside the view volume is not
  // an error, it makes the raster position invalid.
  void raster_pos(double x, double y);
  void raster_pos(int x, int y) { raster_pos(static_cast<double>(x), static_cast<double>(y)); }

  bool valid() const { return valid_; }
  // Window coordinates of the raster position (meaningful only when valid()).
  const Rational& window_x() const { return xw_; }
  const Rational& window_y() const { return yw_; }
  Rgba8 raster_color() const { return raster_color_; }

  // Adds (dx, dy) to a valid raster position (glBitmap's advance); no-op when
  // the raster position is invalid.
  void advance(const Rational& dx, const Rational& dy);

 private:
  Ortho2D proj_;
  Viewport vp_;
  Rgba8 current_color_{255, 255, 255, 255};
  Rgba8 raster_color_{255, 255, 255, 255};
  bool valid_ = true;
  Rational xw_ = 0, yw_ = 0;
};

// glBitmap. `bits` holds at least bitmap_row_stride(width, alignment) * height
// bytes (InvalidInput otherwise, and for a negative size or non-finite
// origin/advance). width or height 0 draws nothing but still advances, as in GL.
void draw_bitmap(Framebuffer& fb, RasterState& rs, int width, int height, double xorig,
                 double yorig, double xmove, double ymove, std::span<const std::uint8_t> bits,
                 const PixelStore& store = {});

// ---- the seed chapter's program (bitmap.c, glBitmap under GL_XOR) ----

// The seed's `check`: for (i = 0; i < 64; i++) for (j = 0; j < 8; j++)
// check[i*8 + j] = wb[(i/8 + j) % 2] with wb = {0x00, 0xff}: 64 rows of 8 bytes
// (stride 8 is a multiple of 4, so the default alignment reads it as packed),
// row i = bitmap row i from the bottom, byte j = columns 8j .. 8j+7. So bit
// (r, c) is 1 iff (r/8 + c/8) is odd: 8x8 squares, the lower-left one clear.
std::array<std::uint8_t, 512> seed_checkerboard();

// The program as the GLUT callbacks run it in a 500x500 window: reshape(500,
// 500) (viewport 0 0 500 500, gluOrtho2D(0, 500, 0, 500)), init() (clear colour
// yellow (1, 1, 0, 1)), glEnable(GL_COLOR_LOGIC_OP), glLogicOp(GL_XOR), then
// the first display(): clear, glColor3f(1, 0, 0) (alpha 1), glRasterPos2f(0, 0),
// glBitmap(64, 64, 0, 0, 0, 0, check).
//
// Each set bit XORs red (255, 0, 0, 255) into yellow (255, 255, 0, 255), giving
// (0, 255, 0, 0): green with alpha 0. (A GLUT_RGB window usually has no alpha
// bits, so on screen only the green shows; this framebuffer keeps alpha.)
// Drawing again XORs the same pixels back to yellow.
//
// mouse_left_down(x, y) is the seed's mouse(GLUT_LEFT_BUTTON, GLUT_DOWN, x, y):
// glBitmap at the current raster position (erasing the board: xmove = ymove =
// 0, so the raster position never moved), glRasterPos2i(x, ww - y) with ww the
// window height (GLUT's y runs down from the top), glBitmap again. Note: the
// printed seed declares `int ww;` and never assigns it, so there ww == 0,
// every click with y > 0 makes the raster position invalid and the second
// glBitmap (and all later ones) are ignored — pass window_height = 0 to see
// that; the issue (and the default here) uses ww = 500.
class SeedBitmapProgram {
 public:
  explicit SeedBitmapProgram(int window_height = 500);
  void display();
  void mouse_left_down(int x, int y);
  const Framebuffer& framebuffer() const { return fb_; }
  const RasterState& raster() const { return rs_; }

 private:
  std::array<std::uint8_t, 512> check_;
  Framebuffer fb_;
  RasterState rs_;
  int ww_;
};

// The three states of issue 6: initial, after a click at (100, 100), after a
// further click at (130, 120).
std::vector<Framebuffer> seed_bitmap_states();

}  // namespace clipkit::raster
