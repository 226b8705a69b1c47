// CGAL anchors behind a CGAL-free interface: cgal_anchor.cpp is the only
// bench translation unit that includes CGAL, so it compiles once and CGAL's
// compile flags stay out of the code that times clipkit.
#pragma once

#include <cstddef>
#include <memory>
#include <span>

#include "bench_common.hpp"
#include "clipkit/core/geometry.hpp"

namespace clipkit_bench {

enum class CgalKernel {
  epick,  // Exact_predicates_inexact_constructions_kernel
  epeck,  // Exact_predicates_exact_constructions_kernel (lazy exact)
};

// The segments converted once to a CGAL kernel; run() intersects each with the
// window (CGAL::intersection(Segment_2, Iso_rectangle_2)).
class CgalLineClip {
 public:
  CgalLineClip(CgalKernel kernel, std::span<const clipkit::Segment2<double>> segments,
               const clipkit::Box2<double>& window);
  ~CgalLineClip();
  CgalLineClip(const CgalLineClip&) = delete;
  CgalLineClip& operator=(const CgalLineClip&) = delete;

  // Non-empty intersections, and a checksum of their (approximate) coordinates.
  Totals run() const;
  std::size_t size() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace clipkit_bench
