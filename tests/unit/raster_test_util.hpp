// Shared by the raster unit tests.
#pragma once

#include <cstdint>
#include <random>

#include "clipkit/raster/framebuffer.hpp"

namespace clipkit::raster::test {

// A w x h framebuffer of random RGBA bytes drawn from rng.
inline Framebuffer random_framebuffer(int w, int h, std::mt19937& rng) {
  Framebuffer fb(w, h);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      fb.set_pixel(
          i, j,
          Rgba8{static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)),
                static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng))});
  return fb;
}

}  // namespace clipkit::raster::test
