// The CGAL anchors (see cgal_anchor.hpp).
#include "cgal_anchor.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <type_traits>
#include <vector>

namespace clipkit_bench {

struct CgalLineClip::Impl {
  virtual ~Impl() = default;
  virtual Totals run() const = 0;
  virtual std::size_t size() const = 0;
};

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

// Epick coordinates are doubles; Epeck's are lazy exact numbers, read through
// the stored interval approximation (no exact evaluation, no new lazy nodes).
template <class K>
double coord_sum(const typename K::Point_2& p) {
  if constexpr (std::is_same_v<K, Epeck>)
    return p.approx().x().inf() + p.approx().y().inf();
  else
    return p.x() + p.y();
}
template <class K>
double coord_sum(const typename K::Segment_2& s) {
  if constexpr (std::is_same_v<K, Epeck>) {
    const auto& a = s.approx();
    return a.source().x().inf() + a.source().y().inf() + a.target().x().inf() +
           a.target().y().inf();
  } else {
    return s.source().x() + s.source().y() + s.target().x() + s.target().y();
  }
}

template <class K>
struct KernelClip final : CgalLineClip::Impl {
  std::vector<typename K::Segment_2> segments;
  typename K::Iso_rectangle_2 window;

  KernelClip(std::span<const clipkit::Segment2<double>> in, const clipkit::Box2<double>& w)
      : window(typename K::Point_2(w.xmin, w.ymin), typename K::Point_2(w.xmax, w.ymax)) {
    segments.reserve(in.size());
    for (const auto& s : in)
      segments.emplace_back(typename K::Point_2(s.a.x, s.a.y), typename K::Point_2(s.b.x, s.b.y));
  }

  Totals run() const override {
    Totals t;
    for (const auto& s : segments) {
      const auto r = CGAL::intersection(s, window);
      if (!r) continue;
      ++t.nonempty;
      if (const auto* seg = boost::get<typename K::Segment_2>(&*r))
        t.checksum += coord_sum<K>(*seg);
      else if (const auto* pt = boost::get<typename K::Point_2>(&*r))
        t.checksum += 2 * coord_sum<K>(*pt);
    }
    return t;
  }
  std::size_t size() const override { return segments.size(); }
};

}  // namespace

CgalLineClip::CgalLineClip(CgalKernel kernel, std::span<const clipkit::Segment2<double>> segments,
                           const clipkit::Box2<double>& window) {
  if (kernel == CgalKernel::epick)
    impl_ = std::make_unique<KernelClip<Epick>>(segments, window);
  else
    impl_ = std::make_unique<KernelClip<Epeck>>(segments, window);
}

CgalLineClip::~CgalLineClip() = default;

Totals CgalLineClip::run() const {
  return impl_->run();
}
std::size_t CgalLineClip::size() const {
  return impl_->size();
}

}  // namespace clipkit_bench
