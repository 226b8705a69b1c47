// Result and window types shared by the line clippers.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "clipkit/core/kernel.hpp"

namespace clipkit {

enum class ClipStatus : std::uint8_t {
  rejected,  // no point of the segment is in the window
  accepted,  // the whole segment is in the (closed) window: returned unchanged
  clipped,   // part of it is: the segment was shortened (possibly to one point)
};

std::string_view to_string(ClipStatus s);

// segment ∩ window. `segment` keeps the input direction; t0 <= t1 are the
// parameters of its endpoints on the input segment a + t (b - a). For a
// rejected segment, t0 = t1 = 0 and `segment` is the input.
template <Kernel K>
struct LineClipResult {
  ClipStatus status = ClipStatus::rejected;
  typename K::Param t0{}, t1{};
  Segment2<typename K::FT> segment{};
};

template <Kernel K>
struct HClipResult {
  ClipStatus status = ClipStatus::rejected;
  typename K::Param t0{}, t1{};
  HSegment<typename K::FT> segment{};
};

template <Kernel K>
void validate_segment(const Segment2<typename K::FT>& s, std::string_view where) {
  K::validate(s.a.x, where);
  K::validate(s.a.y, where);
  K::validate(s.b.x, where);
  K::validate(s.b.y, where);
}

// A validated axis-aligned window: xmin < xmax and ymin < ymax (zero-area and
// inverted windows are InvalidInput).
template <Kernel K>
void validate_window(const Box2<typename K::FT>& w, std::string_view where = "window") {
  K::validate(w.xmin, where);
  K::validate(w.ymin, where);
  K::validate(w.xmax, where);
  K::validate(w.ymax, where);
  if (K::compare(w.xmin, w.xmax) >= 0 || K::compare(w.ymin, w.ymax) >= 0)
    throw InvalidInput(std::string(where) +
                       ": window must have xmin < xmax and ymin < ymax (it is empty or inverted)");
}

// A strictly convex window polygon, stored counter-clockwise. Built by
// make(): repeated and collinear vertices are dropped, either orientation is
// accepted; fewer than 3 remaining vertices, a reflex turn or a polygon that
// winds more than once is InvalidInput.
template <Kernel K>
class ConvexWindow {
 public:
  using Point = typename K::Point;
  static ConvexWindow make(std::vector<Point> ring, std::string_view where = "window");
  const std::vector<Point>& vertices() const { return v_; }
  std::size_t size() const { return v_.size(); }
  const Point& operator[](std::size_t i) const { return v_[i]; }

 private:
  std::vector<Point> v_;
};

template <Kernel K>
ConvexWindow<K> ConvexWindow<K>::make(std::vector<Point> ring, std::string_view where) {
  const std::string w(where);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const std::string at = w + " vertex " + std::to_string(i + 1);
    K::validate(ring[i].x, at);
    K::validate(ring[i].y, at);
  }
  if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();  // closed ring
  // Drop repeated and collinear vertices in one pass (a stack of kept
  // vertices), then fix up the wrap-around at the start of the ring. A
  // collinear vertex where the ring reverses direction is not droppable: the
  // ring doubles back, and that is not a convex polygon.
  std::vector<Point> v;
  std::vector<std::size_t> id;  // input index of each kept vertex, for messages
  v.reserve(ring.size());
  auto drop_middle = [&](const Point& a, const Point& m, const Point& c, std::size_t at) {
    if (orient<K>(a, m, c) != 0) return false;
    if (dot_sign<K>(a, m, m, c) < 0)
      throw InvalidInput(w + ": window is not convex (the ring doubles back at vertex " +
                         std::to_string(at + 1) + ")");
    return true;
  };
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const auto& p = ring[i];
    if (!v.empty() && v.back() == p) continue;
    while (v.size() >= 2 && drop_middle(v[v.size() - 2], v.back(), p, id.back())) {
      v.pop_back();
      id.pop_back();
    }
    v.push_back(p);
    id.push_back(i);
  }
  for (bool changed = true; changed && v.size() >= 3;) {
    changed = false;
    if (v.front() == v.back()) {
      v.pop_back();
      id.pop_back();
      changed = true;
    } else if (drop_middle(v[v.size() - 2], v.back(), v.front(), id.back())) {
      v.pop_back();
      id.pop_back();
      changed = true;
    } else if (drop_middle(v.back(), v.front(), v[1], id.front())) {
      v.erase(v.begin());
      id.erase(id.begin());
      changed = true;
    }
  }
  if (v.size() < 3)
    throw InvalidInput(w + ": convex window needs at least 3 non-collinear vertices");
  const std::size_t n = v.size();
  int turn = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int o = orient<K>(v[i], v[(i + 1) % n], v[(i + 2) % n]);
    if (turn == 0) turn = o;
    if (o != turn)
      throw InvalidInput(w + ": window is not convex (turn at vertex " +
                         std::to_string((i + 1) % n + 1) + " has the opposite sense)");
  }
  // All turns agree; it is convex iff it winds once: the x-direction of the
  // edges changes sign exactly twice around the ring.
  int changes = 0, last = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < n; ++i) {
      const int d = K::compare(v[(i + 1) % n].x, v[i].x);
      if (d == 0) continue;
      if (last != 0 && d != last && pass == 1) ++changes;
      last = d;
    }
  if (changes != 2) throw InvalidInput(w + ": window polygon winds more than once");
  if (turn < 0) std::reverse(v.begin(), v.end());
  ConvexWindow out;
  out.v_ = std::move(v);
  return out;
}

}  // namespace clipkit
