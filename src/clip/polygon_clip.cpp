// Sutherland-Hodgman polygon clipping (polygon_clip_impl.hpp) for the float,
// fixed and exact kernels (lazy: polygon_clip_lazy.cpp).
#include "polygon_clip_impl.hpp"

namespace clipkit {

std::string_view to_string(PolygonClipMode m) {
  return m == PolygonClipMode::raw ? "raw" : "split";
}

std::string_view to_string(PolygonPath p) {
  switch (p) {
    case PolygonPath::rejected_by_box:
      return "rejected_by_box";
    case PolygonPath::accepted_by_box:
      return "accepted_by_box";
    case PolygonPath::boolean:
      return "boolean";
    case PolygonPath::clipped:
      break;
  }
  return "clipped";
}

CLIPKIT_INSTANTIATE_POLYGON_CLIP(FloatKernel)
CLIPKIT_INSTANTIATE_POLYGON_CLIP(FixedKernel)
CLIPKIT_INSTANTIATE_POLYGON_CLIP(ExactKernel)

}  // namespace clipkit
