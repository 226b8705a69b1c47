// Embedding clipkit: clip one segment against a window and print the result.
#include <clipkit/clipkit.hpp>

#include <iostream>

int main() {
  const clipkit::Box2<double> window{1, 1, 5, 4};           // xmin, ymin, xmax, ymax
  const clipkit::Segment2<double> segment{{0, 2}, {3, 5}};  // GH of the seed's figure 7.5
  const auto r = clipkit::clip(segment, window);            // Liang-Barsky, float kernel
  std::cout << clipkit::to_string(r.status) << " (" << r.segment.a.x << ", " << r.segment.a.y
            << ") -> (" << r.segment.b.x << ", " << r.segment.b.y << ")\n";
}
