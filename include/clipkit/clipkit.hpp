// clipkit: robust clipping, tessellation and rasterization. The one header to include.
#pragma once

#include "clipkit/clip/line_clip.hpp"
#include "clipkit/clip/polygon_clip.hpp"
#include "clipkit/clip/polygon_homogeneous.hpp"
#include "clipkit/core/error.hpp"
#include "clipkit/core/geometry.hpp"
#include "clipkit/core/kernel.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/core/rational.hpp"
#include "clipkit/core/workspace.hpp"
