// Boolean operations for the lazy exact kernel (include/clipkit/clip/boolean.hpp):
// for now the exact kernel's on the operands' exact values. A translation
// unit of its own, so that boolean.cpp compiles the other kernels as before.
#include "clipkit/clip/boolean.hpp"

#include <utility>
#include <vector>

namespace clipkit {

namespace {
BooleanResult<Lazy> lazy_result(BooleanResult<Rational>&& e) {
  BooleanResult<Lazy> out;
  out.polygons = map_points(e.polygons, lazy_point);
  out.parent = std::move(e.parent);
  out.parent_hole = std::move(e.parent_hole);
  out.path = e.path;
  return out;
}
std::vector<Ring<Rational>> exact_rings(std::span<const Ring<Lazy>> rings) {
  std::vector<Ring<Rational>> out;
  out.reserve(rings.size());
  for (const auto& r : rings) out.push_back(map_points(r, exact_point));
  return out;
}
}  // namespace

template <>
BooleanResult<Lazy> boolean_op<LazyKernel>(BooleanOp op, std::span<const Ring<Lazy>> subject,
                                           std::span<const Ring<Lazy>> clip,
                                           const BooleanOptions& opts) {
  const auto a = exact_rings(subject), b = exact_rings(clip);
  return lazy_result(boolean_op<ExactKernel>(op, std::span<const Ring<Rational>>(a),
                                             std::span<const Ring<Rational>>(b), opts));
}

template <>
BooleanResult<Lazy> boolean_op<LazyKernel>(BooleanOp op, const MultiPolygon<Lazy>& subject,
                                           const MultiPolygon<Lazy>& clip,
                                           const BooleanOptions& opts) {
  return lazy_result(boolean_op<ExactKernel>(op, map_points(subject, exact_point),
                                             map_points(clip, exact_point), opts));
}

}  // namespace clipkit
