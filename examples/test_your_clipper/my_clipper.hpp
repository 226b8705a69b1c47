// "Your" clipper: a deliberately plain textbook Liang-Barsky in double
// arithmetic, the kind of code clipkit's testing tools are meant to check.
#pragma once

namespace my {

struct Segment {
  double x0, y0, x1, y1;
};
struct Window {
  double xmin, ymin, xmax, ymax;
};
enum class Status { rejected, accepted, clipped };
struct Result {
  Status status;
  Segment segment;
};

// Liang & Barsky (1984): the segment is x = x0 + t dx, t in [0, 1]; each
// window edge i gives p_i t <= q_i and narrows [t0, t1].
inline Result liang_barsky(const Segment& s, const Window& w) {
  const double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {s.x0 - w.xmin, w.xmax - s.x0, s.y0 - w.ymin, w.ymax - s.y0};
  double t0 = 0, t1 = 1;
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {  // parallel to edge i: inside or outside it everywhere
      if (q[i] < 0) return {Status::rejected, s};
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0) {  // entering
      if (r > t1) return {Status::rejected, s};
      if (r > t0) t0 = r;
    } else {  // leaving
      if (r < t0) return {Status::rejected, s};
      if (r < t1) t1 = r;
    }
  }
  if (t0 == 0 && t1 == 1) return {Status::accepted, s};
  return {Status::clipped, {s.x0 + t0 * dx, s.y0 + t0 * dy, s.x0 + t1 * dx, s.y0 + t1 * dy}};
}

}  // namespace my
