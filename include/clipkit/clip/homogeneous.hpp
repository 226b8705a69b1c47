// Clipping a segment in homogeneous clip coordinates against the view volume
// -w <= x, y, z <= w, before the perspective division (Angel, sec. 7.3-7.4;
// Blinn & Newell 1978). Liang-Barsky in four dimensions: plane k keeps
// d_k = w + s_k coord >= 0; t_k = d_k(a) / (d_k(a) - d_k(b)). Parameters of two
// planes are ordered by the exact sign of d_j(a) d_i(b) - d_i(a) d_j(b).
//
// The six closed half-spaces already imply w >= 0, and w = 0 only at the 4D
// origin, which is rejected as an input point. A segment whose endpoints are
// antipodal (b = -c a, c > 0) passes through the origin; if the origin is all
// that remains of it, the segment is rejected (the w > 0 guard).
#pragma once

#include "clipkit/clip/line_result.hpp"

namespace clipkit {

template <Kernel K>
void validate_hpoint(const HPoint<typename K::FT>& h, std::string_view where) {
  for (int i = 0; i < 4; ++i) K::validate(h[i], where);
  if (K::sign(h.x) == 0 && K::sign(h.y) == 0 && K::sign(h.z) == 0 && K::sign(h.w) == 0)
    throw InvalidInput(std::string(where) +
                       ": (0, 0, 0, 0) is not a homogeneous point (w = 0 with x = y = z = 0)");
}

template <Kernel K>
HClipResult<K> clip_homogeneous(const HSegment<typename K::FT>& s) {
  const auto& p = s.a;
  const auto& q = s.b;
  HClipResult<K> r;
  r.segment = s;
  // Entering planes (outside at a, inside at b) and leaving planes.
  int enter[kNumClipPlanes], leave[kNumClipPlanes];
  int ne = 0, nl = 0;
  for (int k = 0; k < kNumClipPlanes; ++k) {
    const int sa = plane_side<K>(p, k), sb = plane_side<K>(q, k);
    if (sa < 0 && sb < 0) return r;
    if (sa < 0) enter[ne++] = k;
    if (sb < 0) leave[nl++] = k;
  }
  // Largest entering parameter (all ties kept: the entry point lies on each).
  // For entering planes d(a) - d(b) < 0; for leaving ones > 0.
  int best_in[kNumClipPlanes], nbi = 0;
  for (int i = 0; i < ne; ++i) {
    const int c = nbi == 0 ? 1 : plane_param_det<K>(p, q, enter[i], best_in[0]);
    if (c > 0) nbi = 0;
    if (c >= 0) best_in[nbi++] = enter[i];
  }
  int best_out[kNumClipPlanes], nbo = 0;
  for (int i = 0; i < nl; ++i) {
    const int c = nbo == 0 ? -1 : plane_param_det<K>(p, q, leave[i], best_out[0]);
    if (c < 0) nbo = 0;
    if (c <= 0) best_out[nbo++] = leave[i];
  }
  bool single = false;
  if (nbi > 0 && nbo > 0) {
    // sign(t_in - t_out) = -det for an entering/leaving pair.
    const int c = -plane_param_det<K>(p, q, best_in[0], best_out[0]);
    if (c > 0) return r;
    single = c == 0;
  }
  if (single) {
    // The 4D origin is the only point with w = 0 in the volume: reject it.
    bool antipodal = true;
    for (int i = 0; i < 4 && antipodal; ++i)
      for (int j = i + 1; j < 4 && antipodal; ++j)
        antipodal = K::diff_det_sign(p[i], typename K::FT(0), q[j], typename K::FT(0), p[j],
                                     typename K::FT(0), q[i], typename K::FT(0)) == 0;
    if (antipodal) {
      // Parallel as 4-vectors; antipodal iff they point in opposite directions.
      int dot = 0;
      for (int i = 0; i < 4 && dot == 0; ++i) dot = K::sign(p[i]) * K::sign(q[i]);
      if (dot < 0) return r;
    }
  }
  auto build = [&](const int* planes, int count, typename K::HP& out, typename K::Param& t) {
    out = K::hpoint(p, q, planes[0]);
    t = K::hparam(p, q, planes[0]);
    for (int i = 1; i < count; ++i) {  // exactly on every tied plane too
      const int k = planes[i];
      out[plane_axis(k)] = plane_sign(k) > 0 ? K::neg(out.w) : out.w;
    }
  };
  r.t0 = typename K::Param(0);
  r.t1 = typename K::Param(1);
  if (nbi > 0) build(best_in, nbi, r.segment.a, r.t0);
  if (nbo > 0) {
    if (single) {
      // One point: on every plane that is tight there.
      int all[2 * kNumClipPlanes], na = 0;
      for (int i = 0; i < nbi; ++i) all[na++] = best_in[i];
      for (int i = 0; i < nbo; ++i) all[na++] = best_out[i];
      build(all, na, r.segment.a, r.t0);
      r.segment.b = r.segment.a;
      r.t1 = r.t0;
    } else {
      build(best_out, nbo, r.segment.b, r.t1);
    }
  }
  r.status = (nbi > 0 || nbo > 0) ? ClipStatus::clipped : ClipStatus::accepted;
  return r;
}

}  // namespace clipkit
