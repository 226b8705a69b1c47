#include "clipkit/raster/bitmap.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "clipkit/core/error.hpp"

namespace clipkit::raster {

namespace {

void check_finite(double v, const char* what, const char* where) {
  if (!std::isfinite(v))
    throw InvalidInput(std::string(where) + ": " + what + " = " + format_double(v) +
                       " is not finite");
}

void validate(const Ortho2D& p) {
  check_finite(p.left, "left", "gluOrtho2D");
  check_finite(p.right, "right", "gluOrtho2D");
  check_finite(p.bottom, "bottom", "gluOrtho2D");
  check_finite(p.top, "top", "gluOrtho2D");
  if (p.left == p.right || p.bottom == p.top)
    throw InvalidInput("gluOrtho2D(" + format_double(p.left) + ", " + format_double(p.right) +
                       ", " + format_double(p.bottom) + ", " + format_double(p.top) +
                       "): left == right or bottom == top (a degenerate view volume)");
}

void validate(const Viewport& v) {
  if (v.width < 0 || v.height < 0)
    throw InvalidInput("glViewport: negative size " + std::to_string(v.width) + "x" +
                       std::to_string(v.height));
}

// Exact "v lies between a and b inclusive" in either order.
bool between(const Rational& v, const Rational& a, const Rational& b) {
  return a <= b ? (a <= v && v <= b) : (b <= v && v <= a);
}

Rational floor_q(const Rational& v) {
  mpz_class f;
  mpz_fdiv_q(f.get_mpz_t(), v.get_num_mpz_t(), v.get_den_mpz_t());
  return Rational(f);
}

}  // namespace

std::size_t bitmap_row_stride(int width, int alignment) {
  if (width < 0) throw InvalidInput("bitmap: negative width " + std::to_string(width));
  if (alignment != 1 && alignment != 2 && alignment != 4 && alignment != 8)
    throw InvalidInput("GL_UNPACK_ALIGNMENT " + std::to_string(alignment) +
                       " is not one of 1, 2, 4, 8");
  const std::size_t bytes = (static_cast<std::size_t>(width) + 7) / 8;
  const std::size_t a = static_cast<std::size_t>(alignment);
  return (bytes + a - 1) / a * a;
}

RasterState::RasterState(Ortho2D projection, Viewport viewport) : proj_(projection), vp_(viewport) {
  validate(proj_);
  validate(vp_);
}

void RasterState::set_projection(Ortho2D projection) {
  validate(projection);
  proj_ = projection;
}

void RasterState::set_viewport(Viewport viewport) {
  validate(viewport);
  vp_ = viewport;
}

void RasterState::raster_pos(double x, double y) {
  check_finite(x, "x", "glRasterPos");
  check_finite(y, "y", "glRasterPos");
  raster_color_ = current_color_;
  const Rational qx = rational_from_double(x), qy = rational_from_double(y);
  const Rational l = rational_from_double(proj_.left), r = rational_from_double(proj_.right);
  const Rational b = rational_from_double(proj_.bottom), t = rational_from_double(proj_.top);
  valid_ = between(qx, l, r) && between(qy, b, t);
  if (!valid_) return;
  xw_ = Rational(vp_.x) + (qx - l) * vp_.width / (r - l);
  yw_ = Rational(vp_.y) + (qy - b) * vp_.height / (t - b);
  xw_.canonicalize();
  yw_.canonicalize();
}

void RasterState::advance(const Rational& dx, const Rational& dy) {
  if (!valid_) return;
  xw_ += dx;
  yw_ += dy;
}

void draw_bitmap(Framebuffer& fb, RasterState& rs, int width, int height, double xorig,
                 double yorig, double xmove, double ymove, std::span<const std::uint8_t> bits,
                 const PixelStore& store) {
  if (width < 0 || height < 0)
    throw InvalidInput("glBitmap: negative size " + std::to_string(width) + "x" +
                       std::to_string(height));
  check_finite(xorig, "xorig", "glBitmap");
  check_finite(yorig, "yorig", "glBitmap");
  check_finite(xmove, "xmove", "glBitmap");
  check_finite(ymove, "ymove", "glBitmap");
  const std::size_t stride = bitmap_row_stride(width, store.unpack_alignment);
  const std::size_t need = stride * static_cast<std::size_t>(height);
  if (bits.size() < need)
    throw InvalidInput("glBitmap: " + std::to_string(width) + "x" + std::to_string(height) +
                       " bitmap with GL_UNPACK_ALIGNMENT " +
                       std::to_string(store.unpack_alignment) + " needs " + std::to_string(need) +
                       " bytes, got " + std::to_string(bits.size()));
  if (!rs.valid()) return;  // GL: the bitmap is ignored, the position not advanced

  if (width > 0 && height > 0) {
    const Rational xll = floor_q(rs.window_x() - rational_from_double(xorig));
    const Rational yll = floor_q(rs.window_y() - rational_from_double(yorig));
    // Visible columns c with 0 <= xll + c < fb.width(), rows likewise.
    const Rational c0 = std::max(Rational(0), Rational(-xll));
    const Rational c1 = std::min(Rational(width), Rational(Rational(fb.width()) - xll));
    const Rational r0 = std::max(Rational(0), Rational(-yll));
    const Rational r1 = std::min(Rational(height), Rational(Rational(fb.height()) - yll));
    if (c0 < c1 && r0 < r1) {
      // All four are now integers in [0, width] / [0, height], and xll + c,
      // yll + r are inside the framebuffer, so they fit in int.
      const int cb = static_cast<int>(c0.get_num().get_si());
      const int ce = static_cast<int>(c1.get_num().get_si());
      const int rb = static_cast<int>(r0.get_num().get_si());
      const int re = static_cast<int>(r1.get_num().get_si());
      const long x0 = Rational(xll + c0).get_num().get_si() - cb;  // == xll, in long range now
      const long y0 = Rational(yll + r0).get_num().get_si() - rb;
      const Rgba8 colour = rs.raster_color();
      for (int r = rb; r < re; ++r) {
        const std::uint8_t* row = bits.data() + static_cast<std::size_t>(r) * stride;
        for (int c = cb; c < ce; ++c) {
          const unsigned bit = store.unpack_lsb_first ? (c & 7) : 7 - (c & 7);
          if ((row[c >> 3] >> bit) & 1u)
            fb.write(static_cast<int>(x0 + c), static_cast<int>(y0 + r), colour);
        }
      }
    }
  }
  rs.advance(rational_from_double(xmove), rational_from_double(ymove));
}

// ---- the seed's program ----

std::array<std::uint8_t, 512> seed_checkerboard() {
  const std::uint8_t wb[2] = {0x00, 0xff};
  std::array<std::uint8_t, 512> check{};
  for (int i = 0; i < 64; i++)
    for (int j = 0; j < 8; j++) check[static_cast<std::size_t>(i * 8 + j)] = wb[(i / 8 + j) % 2];
  return check;
}

SeedBitmapProgram::SeedBitmapProgram(int window_height)
    : check_(seed_checkerboard()),
      fb_(500, 500),
      rs_(Ortho2D{0.0, 500.0, 0.0, 500.0}, Viewport{0, 0, 500, 500}),
      ww_(window_height) {
  // main(): glEnable(GL_COLOR_LOGIC_OP); glLogicOp(GL_XOR); then glutMainLoop
  // calls display() for the first time.
  fb_.set_logic_op(LogicOp::xor_);
  display();
}

void SeedBitmapProgram::display() {
  fb_.clear(rgba_from_unit(1.0, 1.0, 0.0, 1.0));  // init(): glClearColor(1, 1, 0, 1)
  rs_.set_color(rgba_from_unit(1.0, 0.0, 0.0));   // glColor3f(1, 0, 0): alpha 1
  rs_.raster_pos(0.0, 0.0);                       // glRasterPos2f(0, 0)
  draw_bitmap(fb_, rs_, 64, 64, 0.0, 0.0, 0.0, 0.0, check_);
}

void SeedBitmapProgram::mouse_left_down(int x, int y) {
  draw_bitmap(fb_, rs_, 64, 64, 0.0, 0.0, 0.0, 0.0, check_);
  // glRasterPos2i(x, ww - y), the subtraction done without int overflow.
  rs_.raster_pos(static_cast<double>(x), static_cast<double>(ww_) - static_cast<double>(y));
  draw_bitmap(fb_, rs_, 64, 64, 0.0, 0.0, 0.0, 0.0, check_);
}

std::vector<Framebuffer> seed_bitmap_states() {
  SeedBitmapProgram p;
  std::vector<Framebuffer> states;
  states.push_back(p.framebuffer());
  p.mouse_left_down(100, 100);
  states.push_back(p.framebuffer());
  p.mouse_left_down(130, 120);
  states.push_back(p.framebuffer());
  return states;
}

}  // namespace clipkit::raster
