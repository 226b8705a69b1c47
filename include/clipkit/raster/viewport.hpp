// glViewport and glDepthRange: the one Viewport of the 3D pipeline
// (raster/pipeline.hpp) and of the raster position (raster/bitmap.hpp).
// The bitmap path uses x, y, width and height (width, height >= 0) and
// ignores the depth range; the pipeline uses all of it (width, height >= 1,
// near and far in [0, 1]). (They were two structs of the same name, which
// could not be included together and broke the one-definition rule.)
#pragma once

namespace clipkit::raster {

struct Viewport {
  int x = 0, y = 0, width = 1, height = 1;  // glViewport
  double near = 0.0, far = 1.0;             // glDepthRange, each in [0, 1]
};

}  // namespace clipkit::raster
