// Sutherland-Hodgman polygon clipping (polygon_clip_impl.hpp) for the lazy
// exact kernel, and the exact kernel's polygons and members clipped through
// it (here, not in polygon_clip.cpp: the conversions would change GCC's
// inlining of the other kernels' code there).
#include "polygon_clip_impl.hpp"

namespace clipkit {

namespace {
// The exact kernel's geometry as lazy numbers and back (kEvaluatesLazily).
template <class G>
auto lazy_of(const G& g) {
  return map_points(g, lazy_point);
}
Box2<Lazy> lazy_of(const Box2<Rational>& b) {
  return {Lazy(b.xmin), Lazy(b.ymin), Lazy(b.xmax), Lazy(b.ymax)};
}
ConvexWindow<LazyKernel> lazy_of(const ConvexWindow<ExactKernel>& w) {
  return ConvexWindow<LazyKernel>::make(map_points(w.vertices(), lazy_point));
}
MultiPolygon<Rational> exact_of(const MultiPolygon<Lazy>& mp) {
  return map_points(mp, exact_point);
}
}  // namespace

MultiPolygon<Rational> detail::clip_polygon_lazy(const Polygon<Rational>& p,
                                                 const Box2<Rational>& w,
                                                 const PolygonClipOptions& opt) {
  return exact_of(clip_polygon<LazyKernel>(lazy_of(p), lazy_of(w), opt));
}
MultiPolygon<Rational> detail::clip_polygon_lazy(const Polygon<Rational>& p,
                                                 const ConvexWindow<ExactKernel>& w,
                                                 const PolygonClipOptions& opt) {
  return exact_of(clip_polygon<LazyKernel>(lazy_of(p), lazy_of(w), opt));
}
MultiPolygon<Rational> detail::clip_each_lazy(const MultiPolygon<Rational>& mp,
                                              const Box2<Rational>& w,
                                              const PolygonClipOptions& opt) {
  return exact_of(detail::clip_each<LazyKernel>(lazy_of(mp), lazy_of(w), opt));
}
MultiPolygon<Rational> detail::clip_each_lazy(const MultiPolygon<Rational>& mp,
                                              const ConvexWindow<ExactKernel>& w,
                                              const PolygonClipOptions& opt) {
  return exact_of(detail::clip_each<LazyKernel>(lazy_of(mp), lazy_of(w), opt));
}

CLIPKIT_INSTANTIATE_POLYGON_CLIP(LazyKernel)

}  // namespace clipkit
