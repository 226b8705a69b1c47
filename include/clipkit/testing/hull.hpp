// Exact convex hull for the testing helpers (generators and fuzz decoders).
#pragma once

#include <algorithm>
#include <vector>

#include "clipkit/core/kernel.hpp"

namespace clipkit::testing {

// Counter-clockwise strictly convex hull (Andrew's monotone chain), exact:
// collinear and repeated points are dropped.
template <Kernel K>
std::vector<typename K::Point> convex_hull(std::vector<typename K::Point> pts) {
  auto less = [](const typename K::Point& a, const typename K::Point& b) {
    const int c = K::compare(a.x, b.x);
    return c < 0 || (c == 0 && K::compare(a.y, b.y) < 0);
  };
  std::sort(pts.begin(), pts.end(), less);
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<typename K::Point> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {  // lower chain
    while (k >= 2 && orient<K>(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i > 0; --i) {  // upper chain
    while (k >= lower && orient<K>(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace clipkit::testing
