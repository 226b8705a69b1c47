// Image output: PNG round trips through libpng, netpbm headers and rasters,
// atomic writes and error messages.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "clipkit/core/error.hpp"
#include "clipkit/io/image.hpp"
#include "clipkit/raster/bitmap.hpp"
#include "raster_test_util.hpp"

namespace ck = clipkit;
namespace rs = clipkit::raster;
namespace io = clipkit::io;
namespace fs = std::filesystem;
using rs::Rgba8;

namespace {

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("clipkit-image-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(path_)) out.push_back(e.path().filename());
    return out;
  }

 private:
  fs::path path_;
};

std::vector<std::uint8_t> slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

rs::Framebuffer random_framebuffer(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  rs::Framebuffer fb = rs::test::random_framebuffer(w, h, rng);
  fb.set_pixel(0, 0, Rgba8{0, 255, 0, 0});  // colour under alpha 0 must survive too
  return fb;
}

// Reads a PNG with libpng's simplified API as 8-bit RGBA, file order (top row
// first). Fails the test (and returns empty) on a libpng error.
std::vector<Rgba8> read_png(const std::string& path, int& w, int& h, bool& has_alpha) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&img, path.c_str()) == 0) {
    ADD_FAILURE() << "libpng: " << img.message;
    return {};
  }
  has_alpha = (img.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  img.format = PNG_FORMAT_RGBA;
  w = static_cast<int>(img.width);
  h = static_cast<int>(img.height);
  std::vector<Rgba8> px(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  if (png_image_finish_read(&img, nullptr, px.data(), 0, nullptr) == 0) {
    ADD_FAILURE() << "libpng: " << img.message;
    return {};
  }
  return px;
}

}  // namespace

TEST(ImageFormat, ChosenByExtension) {
  EXPECT_EQ(io::image_format_for_path("out.png"), io::ImageFormat::png);
  EXPECT_EQ(io::image_format_for_path("a/b.c/OUT.PPM"), io::ImageFormat::ppm);
  EXPECT_EQ(io::image_format_for_path("x.pgm"), io::ImageFormat::pgm);
  EXPECT_EQ(io::image_format_for_path("x.Pbm"), io::ImageFormat::pbm);
  EXPECT_THROW(io::image_format_for_path("x.jpg"), ck::InvalidInput);
  EXPECT_THROW(io::image_format_for_path("dir.png/file"), ck::InvalidInput);
  EXPECT_THROW(io::image_format_for_path("png"), ck::InvalidInput);
  try {
    io::image_format_for_path("pics/a.gif");
    FAIL();
  } catch (const ck::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("'pics/a.gif': unsupported extension 'gif'"),
              std::string::npos)
        << e.what();
  }
}

TEST(Png, RoundTripRgbaBottomRowLast) {
  TempDir dir;
  const rs::Framebuffer fb = random_framebuffer(7, 5, 1);
  const std::string path = dir.file("fb.png");
  io::write_image(path, fb);
  const auto bytes = slurp(path);
  ASSERT_GE(bytes.size(), 8u);
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 8),
            (std::vector<std::uint8_t>{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}));
  int w = 0, h = 0;
  bool alpha = false;
  const auto px = read_png(path, w, h, alpha);
  ASSERT_EQ(w, 7);
  ASSERT_EQ(h, 5);
  EXPECT_TRUE(alpha);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 7; ++i)  // file row 0 is framebuffer row 4
      EXPECT_EQ(px[static_cast<std::size_t>((4 - j) * 7 + i)], fb.pixel(i, j)) << i << "," << j;
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"fb.png"});  // no temporary left behind
}

TEST(Png, RgbWithoutAlpha) {
  TempDir dir;
  const rs::Framebuffer fb = random_framebuffer(3, 4, 2);
  const std::string path = dir.file("fb.png");
  io::write_image(path, fb, io::ImageOptions{false});
  int w = 0, h = 0;
  bool alpha = true;
  const auto px = read_png(path, w, h, alpha);
  ASSERT_EQ(px.size(), 12u);
  EXPECT_FALSE(alpha);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 3; ++i) {
      const Rgba8 want = fb.pixel(i, j);
      EXPECT_EQ(px[static_cast<std::size_t>((3 - j) * 3 + i)],
                (Rgba8{want.r, want.g, want.b, 255}));
    }
}

TEST(Png, SeedProgramStateRoundTrips) {
  TempDir dir;
  const auto states = rs::seed_bitmap_states();
  const std::string path = dir.file("bitmap-2.png");
  io::write_image(path, states[2]);
  int w = 0, h = 0;
  bool alpha = false;
  const auto px = read_png(path, w, h, alpha);
  ASSERT_EQ(px.size(), 500u * 500u);
  std::vector<Rgba8> bottom_up;
  for (int j = 499; j >= 0; --j)
    for (int i = 0; i < 500; ++i) bottom_up.push_back(px[static_cast<std::size_t>(j * 500 + i)]);
  EXPECT_EQ(bottom_up, states[2].colors());
}

TEST(Netpbm, HeadersAndRasters) {
  rs::Framebuffer fb(10, 2);
  fb.clear(Rgba8{255, 255, 255, 255});
  fb.set_pixel(0, 1, Rgba8{10, 20, 30, 40});  // top-left in file order
  fb.set_pixel(9, 1, Rgba8{0, 0, 0, 255});    // top row, last column
  fb.set_pixel(8, 0, Rgba8{255, 0, 0, 255});  // luma 76: black in pbm
  const auto ppm = io::encode_netpbm(fb, io::ImageFormat::ppm);
  const std::string ph = "P6\n10 2\n255\n";
  ASSERT_EQ(ppm.size(), ph.size() + 10 * 2 * 3);
  EXPECT_EQ(std::string(ppm.begin(), ppm.begin() + static_cast<long>(ph.size())), ph);
  EXPECT_EQ(ppm[ph.size()], 10);
  EXPECT_EQ(ppm[ph.size() + 1], 20);
  EXPECT_EQ(ppm[ph.size() + 2], 30);
  EXPECT_EQ(ppm[ph.size() + 30 + 8 * 3], 255);  // second file row = framebuffer row 0
  EXPECT_EQ(ppm[ph.size() + 30 + 8 * 3 + 1], 0);

  const auto pgm = io::encode_netpbm(fb, io::ImageFormat::pgm);
  const std::string gh = "P5\n10 2\n255\n";
  ASSERT_EQ(pgm.size(), gh.size() + 20);
  EXPECT_EQ(std::string(pgm.begin(), pgm.begin() + static_cast<long>(gh.size())), gh);
  EXPECT_EQ(pgm[gh.size()], io::luma(Rgba8{10, 20, 30, 40}));
  EXPECT_EQ(io::luma(Rgba8{10, 20, 30, 40}), 18);  // (2990 + 11740 + 3420 + 500) / 1000
  EXPECT_EQ(io::luma(Rgba8{255, 0, 0, 0}), 76);
  EXPECT_EQ(io::luma(Rgba8{255, 255, 255, 0}), 255);

  const auto pbm = io::encode_netpbm(fb, io::ImageFormat::pbm);
  const std::string bh = "P4\n10 2\n";
  ASSERT_EQ(pbm.size(), bh.size() + 2 * 2);  // 10 bits pad to 2 bytes per row
  EXPECT_EQ(std::string(pbm.begin(), pbm.begin() + static_cast<long>(bh.size())), bh);
  EXPECT_EQ(pbm[bh.size() + 0], 0x80);  // top row: column 0 dark (luma 18)
  EXPECT_EQ(pbm[bh.size() + 1], 0x40);  // column 9 black
  EXPECT_EQ(pbm[bh.size() + 2], 0x00);  // bottom row: columns 0..7 white
  EXPECT_EQ(pbm[bh.size() + 3], 0x80);  // column 8 red -> black
  EXPECT_THROW(io::encode_netpbm(fb, io::ImageFormat::png), ck::InvalidInput);
}

TEST(Netpbm, WrittenByExtension) {
  TempDir dir;
  const rs::Framebuffer fb = random_framebuffer(4, 3, 3);
  for (const auto f : {io::ImageFormat::ppm, io::ImageFormat::pgm, io::ImageFormat::pbm}) {
    const std::string path = dir.file(std::string("img.") + std::string(io::to_string(f)));
    io::write_image(path, fb);
    EXPECT_EQ(slurp(path), io::encode_netpbm(fb, f)) << path;
  }
  EXPECT_EQ(dir.entries().size(), 3u);
}

TEST(ImageWrite, FailuresNameThePathAndLeaveNothingBehind) {
  TempDir dir;
  const rs::Framebuffer fb(2, 2);
  const std::string keep = dir.file("keep.png");
  io::write_image(keep, fb);
  const auto before = slurp(keep);
  // unsupported extension: nothing written
  EXPECT_THROW(io::write_image(dir.file("x.bmp"), fb), ck::InvalidInput);
  // a directory that does not exist
  const std::string missing = dir.file("no/such/dir/out.ppm");
  try {
    io::write_image(missing, fb);
    FAIL();
  } catch (const ck::InvalidInput& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(missing), std::string::npos) << msg;
    EXPECT_NE(msg.find("No such file or directory"), std::string::npos) << msg;
  }
  // the target is a directory: rename fails, the temporary is removed
  fs::create_directory(dir.file("adir.png"));
  fs::create_directory(dir.file("adir.png/inner"));
  EXPECT_THROW(io::write_image(dir.file("adir.png"), fb), ck::InvalidInput);
  auto names = dir.entries();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"adir.png", "keep.png"}));
  EXPECT_EQ(slurp(keep), before);
}
