#include "clipkit/io/image.hpp"

#include <fcntl.h>
#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "clipkit/core/error.hpp"
#include "clipkit/core/gmp_memory.hpp"

namespace clipkit::io {

using raster::Framebuffer;
using raster::Rgba8;

static_assert(sizeof(Rgba8) == 4, "Rgba8 must be 4 packed bytes (it is handed to libpng)");

std::string_view to_string(ImageFormat f) {
  switch (f) {
    case ImageFormat::png:
      return "png";
    case ImageFormat::ppm:
      return "ppm";
    case ImageFormat::pgm:
      return "pgm";
    case ImageFormat::pbm:
      return "pbm";
  }
  return "?";
}

ImageFormat image_format_for_path(std::string_view path) {
  const std::size_t dot = path.rfind('.');
  const std::size_t slash = path.rfind('/');
  std::string ext;
  if (dot != std::string_view::npos && (slash == std::string_view::npos || dot > slash))
    for (char ch : path.substr(dot + 1))
      ext += (ch >= 'A' && ch <= 'Z') ? static_cast<char>(ch - 'A' + 'a') : ch;
  if (ext == "png") return ImageFormat::png;
  if (ext == "ppm") return ImageFormat::ppm;
  if (ext == "pgm") return ImageFormat::pgm;
  if (ext == "pbm") return ImageFormat::pbm;
  throw InvalidInput("image '" + std::string(path) + "': unsupported extension '" + ext +
                     "' (expected .png, .ppm, .pgm or .pbm)");
}

std::uint8_t luma(Rgba8 c) {
  return static_cast<std::uint8_t>((299u * c.r + 587u * c.g + 114u * c.b + 500u) / 1000u);
}

std::vector<std::uint8_t> encode_netpbm(const Framebuffer& fb, ImageFormat format) {
  const char* magic = nullptr;
  switch (format) {
    case ImageFormat::ppm:
      magic = "P6";
      break;
    case ImageFormat::pgm:
      magic = "P5";
      break;
    case ImageFormat::pbm:
      magic = "P4";
      break;
    case ImageFormat::png:
      throw InvalidInput("encode_netpbm: png is not a netpbm format");
  }
  std::string header = std::string(magic) + "\n" + std::to_string(fb.width()) + " " +
                       std::to_string(fb.height()) + "\n";
  if (format != ImageFormat::pbm) header += "255\n";
  std::vector<std::uint8_t> out(header.begin(), header.end());
  const auto w = static_cast<std::size_t>(fb.width());
  const auto& px = fb.colors();
  for (int j = fb.height() - 1; j >= 0; --j) {  // top row first
    const Rgba8* row = px.data() + static_cast<std::size_t>(j) * w;
    if (format == ImageFormat::ppm) {
      for (std::size_t i = 0; i < w; ++i) {
        out.push_back(row[i].r);
        out.push_back(row[i].g);
        out.push_back(row[i].b);
      }
    } else if (format == ImageFormat::pgm) {
      for (std::size_t i = 0; i < w; ++i) out.push_back(luma(row[i]));
    } else {
      for (std::size_t i = 0; i < w; i += 8) {
        std::uint8_t byte = 0;
        for (std::size_t b = 0; b < 8 && i + b < w; ++b)
          if (luma(row[i + b]) < 128) byte = static_cast<std::uint8_t>(byte | (0x80u >> b));
        out.push_back(byte);
      }
    }
  }
  return out;
}

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw InvalidInput("image '" + path + "': " + why);
}

std::string errno_text(int e) {
  return std::strerror(e);
}

// Writes the PNG to an open stream; returns "" or libpng's error message.
std::string write_png(std::FILE* f, const Framebuffer& fb, bool alpha) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(fb.width());
  img.height = static_cast<png_uint_32>(fb.height());
  img.format = alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
  std::vector<std::uint8_t> rgb;
  const void* data = fb.colors().data();
  if (!alpha) {
    rgb.reserve(fb.colors().size() * 3);
    for (const Rgba8& c : fb.colors()) {
      rgb.push_back(c.r);
      rgb.push_back(c.g);
      rgb.push_back(c.b);
    }
    data = rgb.data();
  }
  // A negative row stride tells libpng the buffer is stored bottom-up.
  const auto stride = -static_cast<png_int_32>(fb.width() * (alpha ? 4 : 3));
  if (png_image_write_to_stdio(&img, f, 0, data, stride, nullptr) == 0) {
    std::string msg = img.message;
    png_image_free(&img);
    return msg.empty() ? std::string("libpng failed") : "libpng: " + msg;
  }
  png_image_free(&img);
  return {};
}

}  // namespace

namespace {

// Where writing `path` goes: a symbolic link is followed (to its final
// target, which need not exist yet), so that replacing the image keeps the
// link. Relative link targets are taken from the link's directory.
std::string write_target(const std::string& path) {
  std::string target = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st {};
    if (::lstat(target.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return target;
    std::vector<char> buf(4096);
    const ssize_t n = ::readlink(target.c_str(), buf.data(), buf.size());
    if (n <= 0 || static_cast<std::size_t>(n) >= buf.size()) return target;
    std::string link(buf.data(), static_cast<std::size_t>(n));
    if (link.front() != '/') {
      const std::size_t slash = target.rfind('/');
      if (slash != std::string::npos) link = target.substr(0, slash + 1) + link;
    }
    target = std::move(link);
  }
  fail(path, "too many levels of symbolic links");
}

}  // namespace

void write_image(const std::string& path, const Framebuffer& fb, const ImageOptions& options) {
  gmp_memory::check();  // no image from a computation that ran out of memory in GMP
  const ImageFormat format = image_format_for_path(path);
  // The temporary file goes next to the file that is replaced (the link's
  // target), and the rename replaces that file: atomic, and a symbolic link
  // stays a link.
  const std::string target = write_target(path);
  // An existing file keeps its permission bits; a new one gets 0644 (not
  // mkstemp's 0600: images are meant to be shared; umask() is not asked, as
  // it cannot be read without changing it, which races with other threads).
  mode_t mode = 0644;
  if (struct stat st{}; ::stat(target.c_str(), &st) == 0 && S_ISREG(st.st_mode))
    mode = st.st_mode & 07777;
  std::vector<char> tmpl(target.begin(), target.end());
  const std::string suffix = ".tmp-XXXXXX";  // mkstemp replaces the six X
  tmpl.insert(tmpl.end(), suffix.begin(), suffix.end());
  tmpl.push_back('\0');
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) fail(path, "cannot create a temporary file next to it: " + errno_text(errno));
  const std::string tmp(tmpl.data());
  // mkstemp makes 0600. Failure here is harmless (the image is still written).
  [[maybe_unused]] const int chmod_rc = ::fchmod(fd, mode);
  std::FILE* f = ::fdopen(fd, "wb");
  if (f == nullptr) {
    const int e = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(path, "fdopen of the temporary file failed: " + errno_text(e));
  }
  std::string error;
  if (format == ImageFormat::png) {
    error = write_png(f, fb, options.png_alpha);
  } else {
    const std::vector<std::uint8_t> bytes = encode_netpbm(fb, format);
    if (std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size())
      error = "write failed: " + errno_text(errno);
  }
  if (error.empty() && std::fflush(f) != 0) error = "write failed: " + errno_text(errno);
  if (std::fclose(f) != 0 && error.empty()) error = "close failed: " + errno_text(errno);
  if (error.empty() && std::rename(tmp.c_str(), target.c_str()) != 0)
    error = "rename from '" + tmp + "' failed: " + errno_text(errno);
  if (!error.empty()) {
    ::unlink(tmp.c_str());
    fail(path, error);
  }
}

}  // namespace clipkit::io
