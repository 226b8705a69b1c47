#include "clipkit/raster/framebuffer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "clipkit/core/error.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit::raster {

namespace {
std::string fmt(double v) {
  return format_double(v);
}
}  // namespace

std::uint8_t unorm8(double c) {
  if (!(c >= 0.0 && c <= 1.0))  // also rejects NaN
    throw InvalidInput("colour component " + fmt(c) + " is not in [0, 1]");
  // Exact c * 255, rounded to nearest, ties to even.
  const Rational v = rational_from_double(c) * 255;
  mpz_class fl;
  mpz_fdiv_q(fl.get_mpz_t(), v.get_num_mpz_t(), v.get_den_mpz_t());
  const Rational frac = v - Rational(fl);
  const int c2 = cmp(frac, Rational(1, 2));
  if (c2 > 0 || (c2 == 0 && mpz_odd_p(fl.get_mpz_t()))) fl += 1;
  return static_cast<std::uint8_t>(fl.get_ui());
}

Rgba8 rgba_from_unit(double r, double g, double b, double a) {
  return {unorm8(r), unorm8(g), unorm8(b), unorm8(a)};
}

std::string_view to_string(LogicOp op) {
  switch (op) {
    case LogicOp::clear:
      return "CLEAR";
    case LogicOp::and_:
      return "AND";
    case LogicOp::and_reverse:
      return "AND_REVERSE";
    case LogicOp::copy:
      return "COPY";
    case LogicOp::and_inverted:
      return "AND_INVERTED";
    case LogicOp::noop:
      return "NOOP";
    case LogicOp::xor_:
      return "XOR";
    case LogicOp::or_:
      return "OR";
    case LogicOp::nor:
      return "NOR";
    case LogicOp::equiv:
      return "EQUIV";
    case LogicOp::invert:
      return "INVERT";
    case LogicOp::or_reverse:
      return "OR_REVERSE";
    case LogicOp::copy_inverted:
      return "COPY_INVERTED";
    case LogicOp::or_inverted:
      return "OR_INVERTED";
    case LogicOp::nand:
      return "NAND";
    case LogicOp::set:
      return "SET";
  }
  return "?";
}

std::uint8_t apply_logic_op(LogicOp op, std::uint8_t s8, std::uint8_t d8) {
  const unsigned s = s8, d = d8;
  unsigned r = 0;
  switch (op) {
    case LogicOp::clear:
      r = 0;
      break;
    case LogicOp::and_:
      r = s & d;
      break;
    case LogicOp::and_reverse:
      r = s & ~d;
      break;
    case LogicOp::copy:
      r = s;
      break;
    case LogicOp::and_inverted:
      r = ~s & d;
      break;
    case LogicOp::noop:
      r = d;
      break;
    case LogicOp::xor_:
      r = s ^ d;
      break;
    case LogicOp::or_:
      r = s | d;
      break;
    case LogicOp::nor:
      r = ~(s | d);
      break;
    case LogicOp::equiv:
      r = ~(s ^ d);
      break;
    case LogicOp::invert:
      r = ~d;
      break;
    case LogicOp::or_reverse:
      r = s | ~d;
      break;
    case LogicOp::copy_inverted:
      r = ~s;
      break;
    case LogicOp::or_inverted:
      r = ~s | d;
      break;
    case LogicOp::nand:
      r = ~(s & d);
      break;
    case LogicOp::set:
      r = 0xFFu;
      break;
  }
  return static_cast<std::uint8_t>(r & 0xFFu);
}

Rgba8 apply_logic_op(LogicOp op, Rgba8 s, Rgba8 d) {
  return {apply_logic_op(op, s.r, d.r), apply_logic_op(op, s.g, d.g), apply_logic_op(op, s.b, d.b),
          apply_logic_op(op, s.a, d.a)};
}

std::string_view to_string(DepthFormat f) {
  switch (f) {
    case DepthFormat::float32:
      return "float";
    case DepthFormat::fixed24:
      return "fixed24";
    case DepthFormat::fixed32:
      return "fixed32";
  }
  return "?";
}

std::string_view to_string(DepthFunc f) {
  static constexpr std::string_view names[8] = {"NEVER",   "LESS",     "EQUAL",  "LEQUAL",
                                                "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS"};
  return names[static_cast<unsigned>(f) & 7u];
}

Framebuffer::Framebuffer(int width, int height, DepthFormat format)
    : width_(width), height_(height), format_(format) {
  if (width < 1 || height < 1 || width > 65536 || height > 65536 ||
      static_cast<long long>(width) * height > (1LL << 28))
    throw InvalidInput("framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                       " is invalid: need 1 <= width, height <= 65536 and at most 2^28 pixels");
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  color_.assign(n, Rgba8{});
  if (format == DepthFormat::float32)
    depth_.assign(n, 1.0f);
  else
    depth_fixed_.assign(n, depth_fixed_max(depth_bits(format)));
}

void Framebuffer::check(int i, int j, const char* what) const {
  if (!contains(i, j))
    throw InvalidInput(std::string(what) + ": pixel (" + std::to_string(i) + ", " +
                       std::to_string(j) + ") is outside the " + std::to_string(width_) + "x" +
                       std::to_string(height_) + " framebuffer");
}

namespace {
void check_depth(double z, const char* what) {
  if (!(z >= 0.0f && z <= 1.0f))
    throw InvalidInput(std::string(what) + ": depth " + fmt(z) + " is not in [0, 1]");
}
}  // namespace

void Framebuffer::clear(Rgba8 c) {
  color_.assign(color_.size(), c);
}

void Framebuffer::clear_depth(double z) {
  check_depth(z, "Framebuffer::clear_depth");
  if (format_ == DepthFormat::float32)
    depth_.assign(depth_.size(), static_cast<float>(z));
  else
    depth_fixed_.assign(depth_fixed_.size(), depth_to_fixed(z, depth_bits(format_)));
}

Rgba8 Framebuffer::pixel(int i, int j) const {
  check(i, j, "Framebuffer::pixel");
  return color_[index(i, j)];
}

void Framebuffer::set_pixel(int i, int j, Rgba8 c) {
  check(i, j, "Framebuffer::set_pixel");
  color_[index(i, j)] = c;
}

float Framebuffer::depth(int i, int j) const {
  check(i, j, "Framebuffer::depth");
  if (format_ == DepthFormat::float32) return depth_[index(i, j)];
  return static_cast<float>(depth_value(i, j));
}

double Framebuffer::depth_value(int i, int j) const {
  check(i, j, "Framebuffer::depth_value");
  if (format_ == DepthFormat::float32) return depth_[index(i, j)];
  return depth_from_fixed(depth_fixed_[index(i, j)], depth_bits(format_));
}

std::uint32_t Framebuffer::depth_fixed(int i, int j) const {
  check(i, j, "Framebuffer::depth_fixed");
  if (format_ == DepthFormat::float32)
    throw InvalidInput("Framebuffer::depth_fixed: the depth buffer is float, not fixed-point");
  return depth_fixed_[index(i, j)];
}

void Framebuffer::set_depth(int i, int j, double z) {
  check(i, j, "Framebuffer::set_depth");
  check_depth(z, "Framebuffer::set_depth");
  if (format_ == DepthFormat::float32)
    depth_[index(i, j)] = static_cast<float>(z);
  else
    depth_fixed_[index(i, j)] = depth_to_fixed(z, depth_bits(format_));
}

void Framebuffer::write_run(Rgba8* p, std::size_t n, Rgba8 c) {
  for (std::size_t k = 0; k < n; ++k) p[k] = apply_logic_op(op_, c, p[k]);
}

}  // namespace clipkit::raster
