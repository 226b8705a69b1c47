// Writing framebuffers as images: PNG (libpng) or netpbm, chosen by extension.
//
//   .png  8-bit RGBA (or RGB with ImageOptions::png_alpha = false), non-interlaced
//   .ppm  binary P6, RGB (alpha dropped), maxval 255
//   .pgm  binary P5, luma = round-half-up((299 R + 587 G + 114 B) / 1000) (Rec. 601)
//   .pbm  binary P4, a pixel is 1 (black) iff its luma is < 128; rows padded to bytes
// Extensions are matched case-insensitively. Images are written top row first
// (file order), i.e. framebuffer row height - 1 first, since framebuffer row
// 0 is the bottom (OpenGL window coordinates).
//
// Nothing is half-written: the image goes to a temporary file in the target's
// directory (path + ".tmp-" + six random characters, made by mkstemp), which
// is flushed, closed and then renamed over `path`; on any failure the
// temporary file is removed and the previous content of `path`, if any, is
// untouched. Replacing an existing file keeps its permission bits (a new
// file gets 0644); if `path` is a symbolic link, the file it points to is
// replaced (temporary file next to it) and the link is kept.
//
// Errors: clipkit::InvalidInput whose message names the path and the reason
// (an unsupported extension, a directory that cannot be written, a write
// error with its strerror text, a libpng error message).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "clipkit/raster/framebuffer.hpp"

namespace clipkit::io {

enum class ImageFormat : std::uint8_t { png, ppm, pgm, pbm };

std::string_view to_string(ImageFormat f);  // "png", "ppm", "pgm", "pbm"

// The format for a path's extension; InvalidInput naming the path otherwise.
ImageFormat image_format_for_path(std::string_view path);

struct ImageOptions {
  bool png_alpha = true;  // PNG: write the alpha channel (RGBA) or drop it (RGB)
};

// The luma used for .pgm and .pbm (see above), exact integer arithmetic.
std::uint8_t luma(raster::Rgba8 c);

// The complete netpbm file (header and raster) for ppm, pgm or pbm
// (InvalidInput for png).
std::vector<std::uint8_t> encode_netpbm(const raster::Framebuffer& fb, ImageFormat format);

// Writes fb to path in the format its extension names (atomically, see above).
// Throws std::bad_alloc, writing nothing, if GMP ran out of memory on this
// thread since the last check (core/gmp_memory.hpp).
void write_image(const std::string& path, const raster::Framebuffer& fb,
                 const ImageOptions& options = {});

}  // namespace clipkit::io
