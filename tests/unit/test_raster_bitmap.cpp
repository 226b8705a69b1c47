// Framebuffer, logic ops, raster position, glBitmap, and the seed's XOR program.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "clipkit/core/error.hpp"
#include "clipkit/raster/bitmap.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "raster_test_util.hpp"

namespace ck = clipkit;
namespace rs = clipkit::raster;
using rs::LogicOp;
using rs::Rgba8;

namespace {

const Rgba8 kYellow{255, 255, 0, 255};
const Rgba8 kRed{255, 0, 0, 255};
// red XOR yellow, channel by channel: (255^255, 0^255, 0^0, 255^255)
const Rgba8 kGreenAlpha0{0, 255, 0, 0};

// The op from its truth table alone: result bit = bit (3 - 2s - d) of the code.
std::uint8_t by_truth_table(unsigned code, std::uint8_t s, std::uint8_t d) {
  unsigned r = 0;
  for (int b = 0; b < 8; ++b) {
    const unsigned sb = (s >> b) & 1u, db = (d >> b) & 1u;
    r |= ((code >> (3 - 2 * sb - db)) & 1u) << b;
  }
  return static_cast<std::uint8_t>(r);
}

using rs::test::random_framebuffer;

// Packs a logical bitmap (bit(r, c), r from the bottom) the way glBitmap reads it.
std::vector<std::uint8_t> pack(int w, int h, int alignment, bool lsb_first,
                               const std::vector<std::vector<bool>>& bit) {
  const std::size_t stride = rs::bitmap_row_stride(w, alignment);
  std::vector<std::uint8_t> out(stride * static_cast<std::size_t>(h), 0);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      if (bit[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]) {
        const int b = lsb_first ? c % 8 : 7 - c % 8;
        out[static_cast<std::size_t>(r) * stride + static_cast<std::size_t>(c / 8)] |=
            static_cast<std::uint8_t>(1u << b);
      }
  return out;
}

std::vector<std::vector<bool>> random_bits(int w, int h, std::mt19937& rng) {
  std::vector<std::vector<bool>> bit(static_cast<std::size_t>(h),
                                     std::vector<bool>(static_cast<std::size_t>(w)));
  std::bernoulli_distribution coin(0.5);
  for (auto& row : bit)
    for (std::size_t c = 0; c < row.size(); ++c) row[c] = coin(rng);
  return bit;
}

// Expected framebuffer: `before` with colour op'd into pixel (xll + c, yll + r)
// for every 1-bit that lands inside.
rs::Framebuffer expected_blit(const rs::Framebuffer& before, int xll, int yll,
                              const std::vector<std::vector<bool>>& bit, Rgba8 colour, LogicOp op) {
  rs::Framebuffer want = before;
  for (std::size_t r = 0; r < bit.size(); ++r)
    for (std::size_t c = 0; c < bit[r].size(); ++c) {
      const int i = xll + static_cast<int>(c), j = yll + static_cast<int>(r);
      if (bit[r][c] && i >= 0 && j >= 0 && i < want.width() && j < want.height())
        want.set_pixel(i, j, rs::apply_logic_op(op, colour, want.pixel(i, j)));
    }
  return want;
}

bool is_board_bit(int c, int r) {
  return ((r / 8 + c / 8) % 2) == 1;
}

// The seed's state: yellow, with the checkerboard XORed in at (x0, y0).
void expect_seed_state(const rs::Framebuffer& fb, int x0, int y0) {
  ASSERT_EQ(fb.width(), 500);
  ASSERT_EQ(fb.height(), 500);
  int mismatches = 0;
  for (int j = 0; j < 500; ++j)
    for (int i = 0; i < 500; ++i) {
      const int c = i - x0, r = j - y0;
      const bool on = c >= 0 && c < 64 && r >= 0 && r < 64 && is_board_bit(c, r);
      const Rgba8 want = on ? kGreenAlpha0 : kYellow;
      mismatches += fb.pixel(i, j) != want;
    }
  EXPECT_EQ(mismatches, 0) << "board at " << x0 << ", " << y0;
}

int count(const rs::Framebuffer& fb, Rgba8 c) {
  int n = 0;
  for (const Rgba8& p : fb.colors()) n += p == c;
  return n;
}

}  // namespace

// ---- logic ops ----

TEST(LogicOps, AllSixteenMatchTheirTruthTablesOnEveryBytePair) {
  for (unsigned code = 0; code < 16; ++code) {
    const auto op = static_cast<LogicOp>(code);
    int bad = 0;
    for (unsigned s = 0; s < 256; ++s)
      for (unsigned d = 0; d < 256; ++d) {
        const auto s8 = static_cast<std::uint8_t>(s), d8 = static_cast<std::uint8_t>(d);
        bad += rs::apply_logic_op(op, s8, d8) != by_truth_table(code, s8, d8);
      }
    EXPECT_EQ(bad, 0) << rs::to_string(op);
  }
}

TEST(LogicOps, PerChannelOnRandomRgbaIncludingAlpha) {
  std::mt19937 rng(16);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int t = 0; t < 2000; ++t) {
    const unsigned code = static_cast<unsigned>(t % 16);
    const Rgba8 s{static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)),
                  static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng))};
    const Rgba8 d{static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)),
                  static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng))};
    const Rgba8 got = rs::apply_logic_op(static_cast<LogicOp>(code), s, d);
    EXPECT_EQ(got.r, by_truth_table(code, s.r, d.r));
    EXPECT_EQ(got.g, by_truth_table(code, s.g, d.g));
    EXPECT_EQ(got.b, by_truth_table(code, s.b, d.b));
    EXPECT_EQ(got.a, by_truth_table(code, s.a, d.a));
  }
}

TEST(LogicOps, GlEnumsAndNames) {
  EXPECT_EQ(rs::gl_enum(LogicOp::clear), 0x1500u);
  EXPECT_EQ(rs::gl_enum(LogicOp::xor_), 0x1506u);
  EXPECT_EQ(rs::gl_enum(LogicOp::set), 0x150Fu);
  EXPECT_EQ(rs::to_string(LogicOp::and_reverse), "AND_REVERSE");
  EXPECT_EQ(rs::to_string(LogicOp::copy_inverted), "COPY_INVERTED");
  EXPECT_EQ(rs::to_string(LogicOp::or_inverted), "OR_INVERTED");
  // spot values straight from the GL spec's table
  EXPECT_EQ(rs::apply_logic_op(LogicOp::and_inverted, 0xF0, 0xCC), 0x0C);
  EXPECT_EQ(rs::apply_logic_op(LogicOp::or_reverse, 0xF0, 0xCC), 0xF3);
  EXPECT_EQ(rs::apply_logic_op(LogicOp::equiv, 0xF0, 0xCC), 0xC3);
  EXPECT_EQ(rs::apply_logic_op(LogicOp::xor_, kRed, kYellow), kGreenAlpha0);
}

TEST(LogicOps, XorBitmapTwiceRestoresTheFramebuffer) {
  std::mt19937 rng(2);
  for (int t = 0; t < 20; ++t) {
    rs::Framebuffer fb = random_framebuffer(37, 23, rng);
    const rs::Framebuffer before = fb;
    fb.set_logic_op(LogicOp::xor_);
    rs::RasterState st(rs::Ortho2D{0, 37, 0, 23}, rs::Viewport{0, 0, 37, 23});
    std::uniform_int_distribution<int> byte(0, 255), pos(0, 37);
    st.set_color(Rgba8{static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)),
                       static_cast<std::uint8_t>(byte(rng) | 1)});  // never all zero
    st.raster_pos(pos(rng), pos(rng) % 24);
    const auto bits = pack(29, 19, 4, false, random_bits(29, 19, rng));
    rs::draw_bitmap(fb, st, 29, 19, 3, 4, 0, 0, bits);
    EXPECT_NE(fb, before);
    rs::draw_bitmap(fb, st, 29, 19, 3, 4, 0, 0, bits);
    EXPECT_EQ(fb, before);
  }
}

// ---- framebuffer ----

TEST(Framebuffer, ClearGetSetDepthAndErrors) {
  rs::Framebuffer fb(4, 3);
  EXPECT_EQ(fb.pixel(3, 2), (Rgba8{0, 0, 0, 0}));
  EXPECT_EQ(fb.depth(0, 0), 1.0f);
  fb.clear(kYellow);
  fb.set_pixel(1, 2, kRed);
  EXPECT_EQ(fb.pixel(1, 2), kRed);
  EXPECT_EQ(fb.pixel(2, 1), kYellow);
  EXPECT_EQ(fb.colors()[2 * 4 + 1], kRed);  // bottom row first
  fb.clear_depth(0.25f);
  fb.set_depth(3, 0, 0.5f);
  EXPECT_EQ(fb.depth(3, 0), 0.5f);
  EXPECT_EQ(fb.depth(2, 0), 0.25f);
  fb.write(-1, 0, kRed);  // clipped, not an error
  fb.write(4, 0, kRed);
  EXPECT_THROW(fb.pixel(4, 0), ck::InvalidInput);
  EXPECT_THROW(fb.set_pixel(0, -1, kRed), ck::InvalidInput);
  EXPECT_THROW(fb.set_depth(0, 0, 1.5f), ck::InvalidInput);
  EXPECT_THROW(fb.clear_depth(std::numeric_limits<float>::quiet_NaN()), ck::InvalidInput);
  EXPECT_THROW(rs::Framebuffer(0, 5), ck::InvalidInput);
  EXPECT_THROW(rs::Framebuffer(70000, 1), ck::InvalidInput);
  try {
    (void)fb.pixel(9, 1);
    FAIL();
  } catch (const ck::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("(9, 1) is outside the 4x3"), std::string::npos)
        << e.what();
  }
}

TEST(Framebuffer, Unorm8RoundsExactlyTiesToEven) {
  EXPECT_EQ(rs::unorm8(0.0), 0);
  EXPECT_EQ(rs::unorm8(1.0), 255);
  EXPECT_EQ(rs::unorm8(0.5), 128);                       // 127.5 -> even
  EXPECT_EQ(rs::unorm8(std::nextafter(0.5, 0.0)), 127);  // 127.49999999999997: no tie
  EXPECT_EQ(rs::unorm8(0.2), 51);
  EXPECT_THROW(rs::unorm8(-0.0001), ck::InvalidInput);
  EXPECT_THROW(rs::unorm8(std::nan("")), ck::InvalidInput);
  EXPECT_EQ(rs::rgba_from_unit(1, 1, 0, 1), kYellow);
}

// ---- raster position and bitmaps ----

TEST(RasterPos, ProjectionViewportAndValidity) {
  rs::RasterState st(rs::Ortho2D{0, 10, 0, 10}, rs::Viewport{0, 0, 20, 40});
  st.raster_pos(2.25, 3.0);
  EXPECT_TRUE(st.valid());
  EXPECT_EQ(st.window_x(), ck::Rational(9, 2));
  EXPECT_EQ(st.window_y(), ck::Rational(12));
  st.raster_pos(10, 10);  // on the boundary of the view volume: valid
  EXPECT_TRUE(st.valid());
  st.raster_pos(10.000001, 5.0);
  EXPECT_FALSE(st.valid());
  st.raster_pos(0.0, -1e-300);
  EXPECT_FALSE(st.valid());
  // inverted projection: x runs right to left
  rs::RasterState inv(rs::Ortho2D{10, 0, 0, 10}, rs::Viewport{0, 0, 10, 10});
  inv.raster_pos(2, 0);
  EXPECT_TRUE(inv.valid());
  EXPECT_EQ(inv.window_x(), ck::Rational(8));
  EXPECT_THROW(rs::RasterState(rs::Ortho2D{1, 1, 0, 1}, rs::Viewport{0, 0, 1, 1}),
               ck::InvalidInput);
  EXPECT_THROW(st.raster_pos(std::nan(""), 0.0), ck::InvalidInput);
}

TEST(RasterPos, ColourIsLatchedWhenThePositionIsSet) {
  rs::Framebuffer fb(4, 4);
  rs::RasterState st(rs::Ortho2D{0, 4, 0, 4}, rs::Viewport{0, 0, 4, 4});
  st.set_color(kRed);
  st.raster_pos(1, 1);
  st.set_color(kYellow);  // too late for this raster position
  const std::uint8_t one[4] = {0x80, 0, 0, 0};
  rs::draw_bitmap(fb, st, 1, 1, 0, 0, 0, 0, one);
  EXPECT_EQ(fb.pixel(1, 1), kRed);
}

TEST(Bitmap, InvalidRasterPositionIgnoresTheDrawAndTheAdvance) {
  rs::Framebuffer fb(8, 8);
  fb.clear(kYellow);
  const rs::Framebuffer before = fb;
  rs::RasterState st(rs::Ortho2D{0, 8, 0, 8}, rs::Viewport{0, 0, 8, 8});
  st.raster_pos(-1, 2);
  ASSERT_FALSE(st.valid());
  const std::vector<std::uint8_t> ones(4 * 8, 0xff);
  rs::draw_bitmap(fb, st, 8, 8, 0, 0, 5, 5, ones);
  EXPECT_EQ(fb, before);
  EXPECT_FALSE(st.valid());
  // a valid position that the advance carries out of the window stays valid
  st.raster_pos(7, 7);
  rs::draw_bitmap(fb, st, 0, 0, 0, 0, 5, -1.5, {});
  EXPECT_TRUE(st.valid());
  EXPECT_EQ(st.window_x(), ck::Rational(12));
  EXPECT_EQ(st.window_y(), ck::Rational(11, 2));
}

TEST(Bitmap, ClippedAtAllFourFramebufferEdges) {
  std::mt19937 rng(4);
  const int W = 12, H = 9, bw = 20, bh = 13;
  const auto bit = random_bits(bw, bh, rng);
  const auto bits = pack(bw, bh, 4, false, bit);
  // (raster position, origin) -> lower-left corner
  struct Case {
    double xr, yr, xo, yo;
    int xll, yll;
  };
  for (const Case k :
       {Case{0, 0, 3, 2, -3, -2}, Case{7, 5, 0, 0, 7, 5}, Case{12, 9, 25, 16, -13, -7},
        Case{5, 4, 10, 7, -5, -3}, Case{12, 9, -1, 0, 13, 9}}) {
    rs::Framebuffer fb = random_framebuffer(W, H, rng);
    const rs::Framebuffer before = fb;
    fb.set_logic_op(LogicOp::copy);
    rs::RasterState st(rs::Ortho2D{0, W, 0, H}, rs::Viewport{0, 0, W, H});
    st.set_color(kRed);
    st.raster_pos(k.xr, k.yr);
    ASSERT_TRUE(st.valid());
    rs::draw_bitmap(fb, st, bw, bh, k.xo, k.yo, 0, 0, bits);
    EXPECT_EQ(fb, expected_blit(before, k.xll, k.yll, bit, kRed, LogicOp::copy))
        << k.xr << " " << k.yr << " " << k.xo << " " << k.yo;
  }
}

// x_ll = floor(x_r - xorig): fractional positions and origins, both signs.
TEST(Bitmap, LowerLeftCornerIsTheFloorOfPositionMinusOrigin) {
  rs::RasterState st(rs::Ortho2D{0, 10, 0, 10}, rs::Viewport{0, 0, 20, 20});
  const std::uint8_t two_ones[4] = {0xC0, 0, 0, 0};  // a 2x1 bitmap "11"
  struct Case {
    double x, y, xo, yo;
    int xll, yll;
  };
  for (const Case k : {Case{2.25, 3, 0.75, 0, 3, 6}, Case{2.25, 3, 0.5, 0, 4, 6},
                       Case{0.25, 0.25, 1, 0.75, -1, -1}, Case{1, 1, -0.25, -0.5, 2, 2}}) {
    rs::Framebuffer fb(20, 20);
    st.set_color(kRed);
    st.raster_pos(k.x, k.y);
    rs::draw_bitmap(fb, st, 2, 1, k.xo, k.yo, 0, 0, two_ones);
    EXPECT_EQ(fb, expected_blit(rs::Framebuffer(20, 20), k.xll, k.yll, {{true, true}}, kRed,
                                LogicOp::copy))
        << k.x << " " << k.xo;
  }
}

TEST(Bitmap, AdvanceMovesTheRasterPositionExactly) {
  rs::Framebuffer fb(40, 10);
  rs::RasterState st(rs::Ortho2D{0, 40, 0, 10}, rs::Viewport{0, 0, 40, 10});
  st.set_color(kRed);
  st.raster_pos(0, 0);
  const std::uint8_t one[4] = {0x80, 0, 0, 0};
  for (int n = 0; n < 4; ++n) rs::draw_bitmap(fb, st, 1, 1, 0, 0, 2.5, 0.25, one);
  EXPECT_EQ(st.window_x(), ck::Rational(10));
  EXPECT_EQ(st.window_y(), ck::Rational(1));
  // drawn at floor(0), floor(2.5), floor(5), floor(7.5) in row 0
  for (int i = 0; i < 40; ++i)
    EXPECT_EQ(fb.pixel(i, 0) == kRed, i == 0 || i == 2 || i == 5 || i == 7) << i;
}

TEST(Bitmap, AlignmentAndLsbFirst) {
  std::mt19937 rng(8);
  const int W = 16, H = 12;
  for (const int w : {1, 7, 8, 10, 17}) {
    const auto bit = random_bits(w, 5, rng);
    for (const int alignment : {1, 2, 4, 8})
      for (const bool lsb : {false, true}) {
        const std::size_t stride = rs::bitmap_row_stride(w, alignment);
        EXPECT_EQ(stride % static_cast<std::size_t>(alignment), 0u);
        EXPECT_GE(stride * 8, static_cast<std::size_t>(w));
        EXPECT_LT(stride, (static_cast<std::size_t>(w) + 7) / 8 + alignment);
        const auto bits = pack(w, 5, alignment, lsb, bit);
        rs::Framebuffer fb(W, H);
        rs::RasterState st(rs::Ortho2D{0, W, 0, H}, rs::Viewport{0, 0, W, H});
        st.set_color(kRed);
        st.raster_pos(2, 3);
        rs::draw_bitmap(fb, st, w, 5, 0, 0, 0, 0, bits, rs::PixelStore{alignment, lsb});
        EXPECT_EQ(fb, expected_blit(rs::Framebuffer(W, H), 2, 3, bit, kRed, LogicOp::copy))
            << "w " << w << " alignment " << alignment << " lsb " << lsb;
      }
  }
  // the same byte read both ways: 0x01 is column 7 MSB-first, column 0 LSB-first
  EXPECT_EQ(rs::bitmap_row_stride(10, 1), 2u);
  EXPECT_EQ(rs::bitmap_row_stride(10, 4), 4u);
  EXPECT_EQ(rs::bitmap_row_stride(10, 8), 8u);
  EXPECT_EQ(rs::bitmap_row_stride(64, 4), 8u);
  for (const bool lsb : {false, true}) {
    rs::Framebuffer fb(8, 1);
    rs::RasterState st(rs::Ortho2D{0, 8, 0, 1}, rs::Viewport{0, 0, 8, 1});
    st.raster_pos(0, 0);
    const std::uint8_t b[1] = {0x01};
    rs::draw_bitmap(fb, st, 8, 1, 0, 0, 0, 0, b, rs::PixelStore{1, lsb});
    for (int i = 0; i < 8; ++i)
      EXPECT_EQ(fb.pixel(i, 0).a == 255, i == (lsb ? 0 : 7)) << lsb << " " << i;
  }
}

TEST(Bitmap, BadInputIsRejected) {
  rs::Framebuffer fb(8, 8);
  rs::RasterState st(rs::Ortho2D{0, 8, 0, 8}, rs::Viewport{0, 0, 8, 8});
  const std::vector<std::uint8_t> bits(31, 0xff);
  EXPECT_THROW(rs::draw_bitmap(fb, st, -1, 8, 0, 0, 0, 0, bits), ck::InvalidInput);
  EXPECT_THROW(rs::draw_bitmap(fb, st, 8, 8, std::nan(""), 0, 0, 0, bits), ck::InvalidInput);
  EXPECT_THROW(rs::draw_bitmap(fb, st, 8, 8, 0, 0, 0, INFINITY, bits), ck::InvalidInput);
  EXPECT_THROW(rs::draw_bitmap(fb, st, 8, 8, 0, 0, 0, 0, bits, rs::PixelStore{3, false}),
               ck::InvalidInput);
  try {
    rs::draw_bitmap(fb, st, 8, 8, 0, 0, 0, 0, bits);  // needs 4 * 8 = 32 bytes
    FAIL();
  } catch (const ck::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("needs 32 bytes, got 31"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(rs::draw_bitmap(fb, st, 8, 8, 0, 0, 0, 0, bits, rs::PixelStore{1, false}));
}

// ---- the seed's program ----

TEST(SeedBitmapProgram, CheckerboardArray) {
  const auto check = rs::seed_checkerboard();
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 8; ++j)
      EXPECT_EQ(check[static_cast<std::size_t>(i * 8 + j)], ((i / 8 + j) % 2) ? 0xff : 0x00);
  EXPECT_EQ(check[0], 0x00);  // lower-left 8x8 square is clear (stays yellow)
  EXPECT_EQ(check[1], 0xff);
  EXPECT_EQ(check[8 * 8], 0xff);  // row 8, first byte
}

TEST(SeedBitmapProgram, ThreeStatesPixelByPixel) {
  const auto states = rs::seed_bitmap_states();
  ASSERT_EQ(states.size(), 3u);
  expect_seed_state(states[0], 0, 0);      // glRasterPos2f(0, 0)
  expect_seed_state(states[1], 100, 400);  // click (100, 100): (100, 500 - 100)
  expect_seed_state(states[2], 130, 380);  // click (130, 120): (130, 500 - 120)
  for (const auto& fb : states) {
    EXPECT_EQ(count(fb, kGreenAlpha0), 64 * 64 / 2);  // 32 of the 64 8x8 squares
    EXPECT_EQ(count(fb, kYellow), 500 * 500 - 64 * 64 / 2);
  }
  EXPECT_EQ(states[0].pixel(0, 0), kYellow);
  EXPECT_EQ(states[0].pixel(8, 0), kGreenAlpha0);
  EXPECT_EQ(states[0].pixel(63, 63), kYellow);  // square (7, 7): 7 + 7 even
  EXPECT_EQ(states[0].pixel(64, 8), kYellow);   // just right of the board
  EXPECT_EQ(states[2].pixel(130 + 8, 380), kGreenAlpha0);
  EXPECT_EQ(states[2].pixel(100 + 8, 400), kYellow);  // the old board was erased
}

TEST(SeedBitmapProgram, RasterStateAfterClicks) {
  rs::SeedBitmapProgram p;
  EXPECT_EQ(p.framebuffer().logic_op(), LogicOp::xor_);
  EXPECT_EQ(p.raster().raster_color(), kRed);
  p.mouse_left_down(100, 100);
  EXPECT_TRUE(p.raster().valid());
  EXPECT_EQ(p.raster().window_x(), ck::Rational(100));
  EXPECT_EQ(p.raster().window_y(), ck::Rational(400));
  // a click at the very top-right corner still lands inside the view volume
  p.mouse_left_down(500, 0);
  EXPECT_TRUE(p.raster().valid());
  expect_seed_state(p.framebuffer(), 500, 500);  // entirely clipped away
  // display() again (a redraw) resets to the initial picture
  p.display();
  expect_seed_state(p.framebuffer(), 0, 0);
}

// As printed, the seed never assigns `ww`, so ww == 0: the click erases the
// board, then glRasterPos2i(100, -100) is outside the view volume and the
// raster position becomes invalid; later glBitmap calls are all ignored.
TEST(SeedBitmapProgram, UnassignedWindowHeightAsPrinted) {
  rs::SeedBitmapProgram p(0);
  p.mouse_left_down(100, 100);
  EXPECT_FALSE(p.raster().valid());
  rs::Framebuffer yellow(500, 500);
  yellow.clear(kYellow);
  EXPECT_EQ(p.framebuffer(), yellow);
  p.mouse_left_down(130, 120);
  EXPECT_EQ(p.framebuffer(), yellow);
}
