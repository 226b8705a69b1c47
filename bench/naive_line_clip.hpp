// Textbook line clippers in plain doubles: the speed baseline, NOT robust.
//
// These are the versions found in the textbooks (Foley et al. sec. 3.12;
// Angel sec. 7.4; the Wikipedia pseudocode): decisions are made on rounded
// quotients, so a segment that passes within rounding error of a window
// corner or edge can be accepted or rejected wrongly, and a Cohen-Sutherland
// re-test reads the outcode of a rounded intersection point. They are here
// only to measure what robustness costs; clipkit never uses them.
#pragma once

#include "clipkit/core/geometry.hpp"

namespace clipkit_bench::naive {

using Segment = clipkit::Segment2<double>;
using Box = clipkit::Box2<double>;

// Liang-Barsky: for each boundary, p_k t <= q_k; entering boundaries raise t0,
// leaving ones lower t1; reject when t0 > t1.
inline bool liang_barsky(const Segment& s, const Box& w, Segment& out) {
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {s.a.x - w.xmin, w.xmax - s.a.x, s.a.y - w.ymin, w.ymax - s.a.y};
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;  // parallel to this boundary and outside it
      continue;
    }
    const double r = q[k] / p[k];
    if (p[k] < 0.0) {  // entering
      if (r > t1) return false;
      if (r > t0) t0 = r;
    } else {  // leaving
      if (r < t0) return false;
      if (r < t1) t1 = r;
    }
  }
  out.a = {s.a.x + t0 * dx, s.a.y + t0 * dy};
  out.b = {s.a.x + t1 * dx, s.a.y + t1 * dy};
  return true;
}

enum : int { kInside = 0, kLeft = 1, kRight = 2, kBottom = 4, kTop = 8 };

inline int outcode(double x, double y, const Box& w) {
  int c = kInside;
  if (x < w.xmin)
    c |= kLeft;
  else if (x > w.xmax)
    c |= kRight;
  if (y < w.ymin)
    c |= kBottom;
  else if (y > w.ymax)
    c |= kTop;
  return c;
}

// Cohen-Sutherland: trivially accept or reject on outcodes, otherwise move
// an outside endpoint to the boundary it is beyond and re-test.
inline bool cohen_sutherland(const Segment& s, const Box& w, Segment& out) {
  double x0 = s.a.x, y0 = s.a.y, x1 = s.b.x, y1 = s.b.y;
  int c0 = outcode(x0, y0, w), c1 = outcode(x1, y1, w);
  for (;;) {
    if ((c0 | c1) == 0) {
      out.a = {x0, y0};
      out.b = {x1, y1};
      return true;
    }
    if ((c0 & c1) != 0) return false;
    const int c = c0 != 0 ? c0 : c1;
    double x, y;
    if (c & kTop) {
      x = x0 + (x1 - x0) * (w.ymax - y0) / (y1 - y0);
      y = w.ymax;
    } else if (c & kBottom) {
      x = x0 + (x1 - x0) * (w.ymin - y0) / (y1 - y0);
      y = w.ymin;
    } else if (c & kRight) {
      y = y0 + (y1 - y0) * (w.xmax - x0) / (x1 - x0);
      x = w.xmax;
    } else {
      y = y0 + (y1 - y0) * (w.xmin - x0) / (x1 - x0);
      x = w.xmin;
    }
    if (c == c0) {
      x0 = x;
      y0 = y;
      c0 = outcode(x0, y0, w);
    } else {
      x1 = x;
      y1 = y;
      c1 = outcode(x1, y1, w);
    }
  }
}

}  // namespace clipkit_bench::naive
