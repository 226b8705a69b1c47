// Sutherland-Hodgman polygon clipping (polygon_clip_impl.hpp) for the lazy
// exact kernel, and the exact kernel's polygons and members clipped through
// it (here, not in polygon_clip.cpp: the conversions would change GCC's
// inlining of the other kernels' code there).
#include "polygon_clip_impl.hpp"

namespace clipkit {

namespace {
// The exact kernel's geometry as lazy numbers and back (kEvaluatesLazily).
Ring<Lazy> lazy_of(const Ring<Rational>& r) {
  Ring<Lazy> out;
  out.reserve(r.size());
  for (const auto& p : r) out.push_back({Lazy(p.x), Lazy(p.y)});
  return out;
}
Polygon<Lazy> lazy_of(const Polygon<Rational>& p) {
  std::vector<Ring<Lazy>> holes;
  holes.reserve(p.holes().size());
  for (const auto& h : p.holes()) holes.push_back(lazy_of(h));
  return Polygon<Lazy>(lazy_of(p.outer()), std::move(holes));
}
MultiPolygon<Lazy> lazy_of(const MultiPolygon<Rational>& mp) {
  MultiPolygon<Lazy> out;
  out.reserve(mp.size());
  for (const auto& p : mp) out.push_back(lazy_of(p));
  return out;
}
Box2<Lazy> lazy_of(const Box2<Rational>& b) {
  return {Lazy(b.xmin), Lazy(b.ymin), Lazy(b.xmax), Lazy(b.ymax)};
}
ConvexWindow<LazyKernel> lazy_of(const ConvexWindow<ExactKernel>& w) {
  return ConvexWindow<LazyKernel>::make(lazy_of(Ring<Rational>(w.vertices())));
}
Ring<Rational> exact_of(const Ring<Lazy>& r) {
  Ring<Rational> out;
  out.reserve(r.size());
  for (const auto& p : r) out.push_back({p.x.exact(), p.y.exact()});
  return out;
}
MultiPolygon<Rational> exact_of(const MultiPolygon<Lazy>& mp) {
  MultiPolygon<Rational> out;
  out.reserve(mp.size());
  for (const auto& p : mp) {
    std::vector<Ring<Rational>> holes;
    holes.reserve(p.holes().size());
    for (const auto& h : p.holes()) holes.push_back(exact_of(h));
    out.emplace_back(exact_of(p.outer()), std::move(holes));
  }
  return out;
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
