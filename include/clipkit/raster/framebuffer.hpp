// RGBA8 framebuffer with a depth plane and the 16 OpenGL logic ops.
//
// Coordinates are OpenGL window coordinates: the origin is the lower-left
// corner, pixel (i, j) covers [i, i + 1) x [j, j + 1) and has its centre at
// (i + 1/2, j + 1/2); row j = 0 is the bottom row. Storage is row-major from
// the bottom row up (row j starts at index j * width), like glReadPixels.
//
// Writes of fragments go through the framebuffer's logic op (glLogicOp with
// GL_COLOR_LOGIC_OP enabled), applied bitwise to every channel of RGBA8,
// alpha included. The default op is COPY, which is what a framebuffer with
// logic ops disabled (and no blending) does.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "clipkit/core/geometry.hpp"

namespace clipkit::raster {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

// glColor4f-style conversion of a [0, 1] colour component to 8 bits: the GL
// spec maps c to c * (2^8 - 1) rounded to the nearest integer; clipkit computes
// that product exactly and breaks an exact tie to even (the only double with
// one is 0.5 -> 127.5 -> 128). Throws InvalidInput for NaN or a value outside [0, 1].
std::uint8_t unorm8(double c);
Rgba8 rgba_from_unit(double r, double g, double b, double a = 1.0);

// The 16 logic ops (and_, or_, xor_ carry an underscore: and/or/xor are
// C++ alternative tokens). The enumerator's value is the low nibble of the GL enum
// (GL_CLEAR = 0x1500 ... GL_SET = 0x150F) and is also the op's truth table:
// bit 3 - 2*s - d of the value (s = source bit, d = destination bit) is the
// result, i.e. bit 0 is the result for (s, d) = (1, 1), bit 1 for (1, 0),
// bit 2 for (0, 1), bit 3 for (0, 0).
enum class LogicOp : std::uint8_t {
  clear = 0x0,          // 0
  and_ = 0x1,           // s & d
  and_reverse = 0x2,    // s & ~d
  copy = 0x3,           // s
  and_inverted = 0x4,   // ~s & d
  noop = 0x5,           // d
  xor_ = 0x6,           // s ^ d
  or_ = 0x7,            // s | d
  nor = 0x8,            // ~(s | d)
  equiv = 0x9,          // ~(s ^ d)
  invert = 0xA,         // ~d
  or_reverse = 0xB,     // s | ~d
  copy_inverted = 0xC,  // ~s
  or_inverted = 0xD,    // ~s | d
  nand = 0xE,           // ~(s & d)
  set = 0xF,            // all ones
};

// The OpenGL enum value (0x1500 + op).
inline unsigned gl_enum(LogicOp op) {
  return 0x1500u + static_cast<unsigned>(op);
}
// "CLEAR", "AND", ..., "SET" (the GL names without the GL_ prefix).
std::string_view to_string(LogicOp op);

// One byte through an op: s is the incoming (source) value, d the stored one.
std::uint8_t apply_logic_op(LogicOp op, std::uint8_t s, std::uint8_t d);
Rgba8 apply_logic_op(LogicOp op, Rgba8 s, Rgba8 d);

// The depth buffer's number format. float32: IEEE single, the fragment's
// depth rounded to nearest float. fixed24 / fixed32: an unsigned N-bit
// integer D standing for D / (2^N - 1) (the GL convention for fixed-point
// depth buffers), the fragment's depth converted by depth_to_fixed.
enum class DepthFormat : std::uint8_t { float32, fixed24, fixed32 };
// "float", "fixed24", "fixed32".
std::string_view to_string(DepthFormat f);
// Bits of a fixed format (24, 32); 0 for float32.
inline int depth_bits(DepthFormat f) {
  return f == DepthFormat::fixed24 ? 24 : f == DepthFormat::fixed32 ? 32 : 0;
}
// The largest stored value of an N-bit fixed format, 2^N - 1.
inline std::uint32_t depth_fixed_max(int bits) {
  return bits >= 32 ? 0xFFFFFFFFu : (std::uint32_t{1} << bits) - 1u;
}

// z in [0, 1] to N-bit fixed point: z (2^N - 1) rounded to the nearest
// integer, ties to even, computed exactly (the double's 53-bit significand
// times the 32-bit scale in 128-bit integers). z is clamped to [0, 1] first
// (NaN -> 0). 1 <= bits <= 32.
inline std::uint32_t depth_to_fixed(double z, int bits) {
  const std::uint32_t top = depth_fixed_max(bits);
  if (!(z > 0.0)) return 0;
  if (z >= 1.0) return top;
  const std::uint64_t b = std::bit_cast<std::uint64_t>(z);
  const int biased = static_cast<int>((b >> 52) & 0x7FF);
  std::uint64_t mant = b & ((std::uint64_t{1} << 52) - 1);
  int e;  // z = mant * 2^e exactly
  if (biased == 0) {
    e = -1074;
  } else {
    mant |= std::uint64_t{1} << 52;
    e = biased - 1075;
  }
  const int sh = -e;       // z < 1 and mant < 2^53: sh > 0
  if (sh > 100) return 0;  // z top < 2^-60 * 2^32 < 1/2
  const clipkit::uint128 p = static_cast<clipkit::uint128>(mant) * top;
  const clipkit::uint128 q = p >> sh;
  const clipkit::uint128 rem = p - (q << sh);
  const clipkit::uint128 half = static_cast<clipkit::uint128>(1) << (sh - 1);
  const bool up = rem > half || (rem == half && (q & 1) != 0);
  return static_cast<std::uint32_t>(q) + (up ? 1u : 0u);
}

// The number a fixed depth value stands for, D / (2^N - 1) (correctly rounded).
inline double depth_from_fixed(std::uint32_t d, int bits) {
  return static_cast<double>(d) / static_cast<double>(depth_fixed_max(bits));
}

// glDepthFunc. The enumerator's value is the low bits of the GL enum
// (GL_NEVER = 0x0200 ... GL_ALWAYS = 0x0207) and a truth table: a fragment
// with depth z passes against the stored d iff bit 0 is set and z < d, or
// bit 1 and z == d, or bit 2 and z > d (compared in the buffer's format).
enum class DepthFunc : std::uint8_t {
  never = 0,
  less = 1,
  equal = 2,
  lequal = 3,
  greater = 4,
  notequal = 5,
  gequal = 6,
  always = 7,
};
// "NEVER", "LESS", ... (GL names without the GL_ prefix).
std::string_view to_string(DepthFunc f);
template <class T>
inline bool depth_passes(DepthFunc f, T z, T d) {
  const unsigned bit = z < d ? 1u : (z == d ? 2u : 4u);
  return (static_cast<unsigned>(f) & bit) != 0;
}

class Framebuffer {
 public:
  // Limits: 1 <= width, height <= 65536 and width * height <= 2^28 pixels.
  // Throws InvalidInput otherwise. Colour starts as (0, 0, 0, 0), depth as 1
  // (the far plane: 2^N - 1 in a fixed format).
  Framebuffer(int width, int height, DepthFormat format = DepthFormat::float32);

  int width() const { return width_; }
  int height() const { return height_; }
  bool contains(int i, int j) const { return i >= 0 && j >= 0 && i < width_ && j < height_; }

  DepthFormat depth_format() const { return format_; }

  // glClear(GL_COLOR_BUFFER_BIT) / (GL_DEPTH_BUFFER_BIT): not affected by the
  // logic op (as in GL). Depth must be in [0, 1] (InvalidInput otherwise);
  // a fixed format stores depth_to_fixed(z). clear_depth_far() clears to the
  // far value 1 (standard), clear_depth_near() to 0 (reverse-Z's far).
  void clear(Rgba8 c);
  void clear_depth(double z);
  void clear_depth_far() { clear_depth(1.0); }
  void clear_depth_near() { clear_depth(0.0); }

  // Checked access: InvalidInput naming (i, j) and the size when outside.
  Rgba8 pixel(int i, int j) const;
  void set_pixel(int i, int j, Rgba8 c);  // raw store, ignores the logic op
  // The stored depth as a number in [0, 1]: the float, or D / (2^N - 1)
  // (depth_value exactly rounded to double; depth rounded to float).
  float depth(int i, int j) const;
  double depth_value(int i, int j) const;
  void set_depth(int i, int j, double z);  // z in [0, 1], converted to the format
  // Fixed formats only (InvalidInput for float32): the stored integer D.
  std::uint32_t depth_fixed(int i, int j) const;

  // Fragment write through the logic op: pixel = op(c, pixel). Pixels outside
  // the framebuffer are ignored (clipped), as GL discards such fragments.
  void write(int i, int j, Rgba8 c) {
    if (contains(i, j)) {
      Rgba8& p = color_[index(i, j)];
      p = apply_logic_op(op_, c, p);
    }
  }

  // Fragment writes of pixels x0 .. x1 - 1 of row y, the part inside the
  // framebuffer only (the rest is clipped, as write() does). COPY stores c
  // without reading the pixels.
  void write_span(int y, int x0, int x1, Rgba8 c) {
    if (y < 0 || y >= height_) return;
    x0 = x0 < 0 ? 0 : x0;
    x1 = x1 > width_ ? width_ : x1;
    if (x0 >= x1) return;
    Rgba8* p = color_.data() + index(x0, y);
    const std::size_t n = static_cast<std::size_t>(x1 - x0);
    if (op_ != LogicOp::copy) {
      write_run(p, n, c);
      return;
    }
    // COPY: fixed-size copies of a block of c (compilers emit wide stores
    // for them, where a loop over 4-byte structs stores a pixel at a time);
    // the last copy may overlap the previous one, harmless as every pixel
    // gets the same value. The block is local, so threads may write spans of
    // distinct rows at once (the banded fill does).
    Rgba8 block_[16];
    for (auto& q : block_) q = c;
    if (n >= 16) {
      std::size_t k = 0;
      for (; k + 16 <= n; k += 16) std::memcpy(p + k, block_, sizeof block_);
      if (k < n) std::memcpy(p + n - 16, block_, sizeof block_);
    } else if (n >= 4) {
      std::size_t k = 0;
      for (; k + 4 <= n; k += 4) std::memcpy(p + k, block_, 4 * sizeof(Rgba8));
      if (k < n) std::memcpy(p + n - 4, block_, 4 * sizeof(Rgba8));
    } else {
      for (std::size_t k = 0; k < n; ++k) p[k] = c;
    }
  }

  // Unchecked row access for rasterizer inner loops: row j (0 <= j <
  // height()) starts at the returned pointer, width() entries. Writes through
  // color_row bypass the logic op (callers apply it: apply_logic_op).
  // depth_row: float32 format only; depth_row_fixed: fixed formats only.
  Rgba8* color_row(int j) { return color_.data() + index(0, j); }
  float* depth_row(int j) { return depth_.data() + index(0, j); }
  std::uint32_t* depth_row_fixed(int j) { return depth_fixed_.data() + index(0, j); }

  LogicOp logic_op() const { return op_; }
  void set_logic_op(LogicOp op) { op_ = op; }

  // Bottom row first, width() pixels per row.
  const std::vector<Rgba8>& colors() const { return color_; }
  // The depth plane of the format in use (the other one is empty).
  const std::vector<float>& depths() const { return depth_; }
  const std::vector<std::uint32_t>& depths_fixed() const { return depth_fixed_; }

  friend bool operator==(const Framebuffer& a, const Framebuffer& b) {
    return a.width_ == b.width_ && a.height_ == b.height_ && a.format_ == b.format_ &&
           a.color_ == b.color_ && a.depth_ == b.depth_ && a.depth_fixed_ == b.depth_fixed_;
  }

 private:
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(i);
  }
  void check(int i, int j, const char* what) const;
  void write_run(Rgba8* p, std::size_t n, Rgba8 c);  // n pixels from p through the op

  int width_, height_;
  DepthFormat format_;
  LogicOp op_ = LogicOp::copy;
  std::vector<Rgba8> color_;
  std::vector<float> depth_;                // float32
  std::vector<std::uint32_t> depth_fixed_;  // fixed24, fixed32
};

}  // namespace clipkit::raster
