// The float kernel's batch rectangle clip, four segments at a time
// (docs/ALGORITHMS.md, "Batch line clipping").
//
// The same decisions and the same roundings as liang_barsky<FloatKernel>,
// lane by lane: outcodes, the three exact parameter orderings by the
// orientation filter of fp::diff_det_sign, and FloatKernel::coord_at's
// nearer-end interpolation, certificate and clamps, written once over vectors
// of four doubles. A lane whose filter or certificate fails, or that touches
// a window corner, is recomputed by the scalar clipper; every other lane is
// decided here, so the result equals the scalar one bit for bit.
//
// The vector type is GCC's generic one, compiled for AVX2 and for AVX-512VL
// (four lanes each) and chosen at run time; without AVX2 the loop runs the
// scalar clipper.
// Floating-point contraction is off for the library (CMakeLists.txt), so no
// fused multiply-add changes a rounding in either build.
#include <cstdint>
#include <cstring>
#include <span>

#include "clipkit/clip/line_clip.hpp"

// Every function taking or returning a vector is internal and inlined, so the
// calling convention GCC warns about (-Wpsabi: AVX vectors by value in an SSE2
// build) never crosses a call (CMakeLists.txt compiles this file with
// -Wno-psabi, which also silences GCC's accompanying note).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace clipkit::detail {
namespace {

// N lanes of doubles and of lane masks (-1 or 0).
template <int N>
struct Lanes {
  typedef double d __attribute__((vector_size(8 * N)));
  typedef std::int64_t m __attribute__((vector_size(8 * N)));
};
template <class V>
CLIPKIT_ALWAYS_INLINE V vabs(V v) {
  using M = decltype(v < v);
  return (V)((M)v & 0x7fffffffffffffff);
}
// std::max(a, b) and std::min(a, b), operand order included.
template <class V>
CLIPKIT_ALWAYS_INLINE V vmax(V a, V b) {
  return a < b ? b : a;
}
template <class V>
CLIPKIT_ALWAYS_INLINE V vmin(V a, V b) {
  return b < a ? b : a;
}

// N lanes of fp::diff_det_sign's filter for sign((xb - px)(qy - py) -
// (yb - py)(qx - px)): `certain` where the filter decides, `positive` the sign
// there.
template <class V>
struct Filtered {
  decltype(V{} < V{}) certain, positive;
};
template <class V>
CLIPKIT_ALWAYS_INLINE Filtered<V> compare_xy(V xb, V yb, V px, V py, V qx, V qy) {
  constexpr double kBound = (3.0 + 16.0 * fp::kEps) * fp::kEps;
  const V l = (xb - px) * (qy - py);
  const V r = (yb - py) * (qx - px);
  const V det = l - r;
  const V err = kBound * (vabs(l) + vabs(r));
  return {vabs(det) > err, det > 0.0};
}

// FloatKernel::coord_at on N lanes; `failed` where its certificate does not
// hold (the scalar kernel then takes the exact path).
template <class V, class M>
CLIPKIT_ALWAYS_INLINE V coord_at(V u1, V v1, V u2, V v2, V u, M& failed) {
  const M swap = (u1 > u2) | ((u1 == u2) & (v1 > v2));
  const V au = swap ? u2 : u1, av = swap ? v2 : v1;
  const V bu = swap ? u1 : u2, bv = swap ? v1 : v2;
  const M from_a = u - au <= bu - u;
  const V ou = from_a ? au : bu, ov = from_a ? av : bv;
  const V fu = from_a ? bu : au, fv = from_a ? bv : av;
  const V t = (u - ou) / (fu - ou);
  const V p = t * (fv - ov);
  const V vt = ov + p;
  const V m = vmax(vmax(vmax(vabs(u1), vabs(u2)), vmax(vabs(v1), vabs(v2))), vabs(u));
  constexpr double k5 = 5.01 * fp::kEps, k1 = 1.01 * fp::kEps, k4 = 4.0 * fp::kEps;
  const V bound = k5 * vabs(p) + k1 * vabs(vt);
  failed = ~(bound <= k4 * m);
  // clamp_between(vt, v1, v2): std::clamp(vt, min(v1, v2), max(v1, v2)).
  const V lo = vmin(v1, v2), hi = vmax(v1, v2);
  const V c = vmax(vt, lo);
  return vmin(c, hi);
}

// One endpoint moved to boundary b (on x = b where on_x, else y = b) on the
// lanes in `active`; the others get a stand-in line, so nothing divides by 0.
template <class V, class M>
CLIPKIT_ALWAYS_INLINE void hit(M active, M on_x, V b, V px, V py, V qx, V qy, V xmin, V xmax,
                               V ymin, V ymax, V& hx, V& hy, M& failed) {
  const V zero = V{}, one = V{} + 1.0;
  const V pu = active ? (on_x ? px : py) : zero;
  const V pv = active ? (on_x ? py : px) : zero;
  const V qu = active ? (on_x ? qx : qy) : one;
  const V qv = active ? (on_x ? qy : qx) : zero;
  const V u = active ? b : zero;
  M f;
  V v = coord_at(pu, pv, qu, qv, u, f);
  failed = f & active;
  // clamp_kernel(v, lo, hi) on the other axis's window range.
  const V lo = on_x ? ymin : xmin, hi = on_x ? ymax : xmax;
  v = v < lo ? lo : (v > hi ? hi : v);
  hx = on_x ? b : v;
  hy = on_x ? v : b;
}

// N segments: their clipped endpoints, which survive, and which lanes the
// scalar clipper must decide.
template <class V, class M>
CLIPKIT_ALWAYS_INLINE void clip_lanes(V px, V py, V qx, V qy, const Box2<double>& w, V& ax, V& ay,
                                      V& bx, V& by, M& keep, M& slow) {
  const V xmin = V{} + w.xmin, xmax = V{} + w.xmax, ymin = V{} + w.ymin, ymax = V{} + w.ymax;
  const M pl = px<xmin, pr = px> xmax, pb = py<ymin, pa = py> ymax;
  const M ql = qx<xmin, qr = qx> xmax, qb = qy<ymin, qa = qy> ymax;
  const M rejected = (pl & ql) | (pr & qr) | (pb & qb) | (pa & qa);
  // Entry boundaries (where p is beyond) and exit boundaries (where q is).
  const M has_ex = pl | pr, has_ey = pb | pa, has_lx = ql | qr, has_ly = qb | qa;
  const V exv = pl ? xmin : xmax, eyv = pb ? ymin : ymax;
  const V lxv = ql ? xmin : xmax, lyv = qb ? ymin : ymax;
  // sign(dx) sign(dy) < 0 flips every ordering (it is never 0 where one is used).
  const M flip = (qx < px) ^ (qy < py);
  const Filtered<V> fe = compare_xy(exv, eyv, px, py, qx, qy);
  const Filtered<V> fl = compare_xy(lxv, lyv, px, py, qx, qy);
  const M both_e = has_ex & has_ey, both_l = has_lx & has_ly;
  const M ge = fe.positive ^ flip, gl = fl.positive ^ flip;  // t(x) > t(y)
  const M enter_x = has_ex & ~(both_e & ~ge), enter_y = has_ey & ~(both_e & ge);
  const M leave_x = has_lx & ~(both_l & gl), leave_y = has_ly & ~(both_l & ~gl);
  const M enter = enter_x | enter_y, leave = leave_x | leave_y;
  // Entry after exit rejects; it needs the ordering only across axes.
  const M mixed = enter & leave & ~(enter_x & leave_x) & ~(enter_y & leave_y);
  const Filtered<V> fm = compare_xy(enter_x ? exv : lxv, enter_x ? lyv : eyv, px, py, qx, qy);
  const M gm = fm.positive ^ flip;
  const M exit_first = mixed & ~(gm ^ enter_x);
  slow = (both_e & ~fe.certain) | (both_l & ~fl.certain) | (mixed & ~fm.certain);
  keep = ~(rejected | exit_first);
  M fa, fb;
  V hx, hy;
  hit(enter & keep, enter_x, enter_x ? exv : eyv, px, py, qx, qy, xmin, xmax, ymin, ymax, hx, hy,
      fa);
  ax = enter ? hx : px;
  ay = enter ? hy : py;
  hit(leave & keep, leave_x, leave_x ? lxv : lyv, px, py, qx, qy, xmin, xmax, ymin, ymax, hx, hy,
      fb);
  bx = leave ? hx : qx;
  by = leave ? hy : qy;
  slow = (slow | fa | fb) & ~rejected;
}

// Four vectors of one coordinate each to four rows (a.x, a.y, b.x, b.y): a
// 4 x 4 transpose.
template <class V>
CLIPKIT_ALWAYS_INLINE void transpose(V r0, V r1, V r2, V r3, V& c0, V& c1, V& c2, V& c3) {
  const V t0 = __builtin_shufflevector(r0, r1, 0, 4, 2, 6);
  const V t1 = __builtin_shufflevector(r0, r1, 1, 5, 3, 7);
  const V t2 = __builtin_shufflevector(r2, r3, 0, 4, 2, 6);
  const V t3 = __builtin_shufflevector(r2, r3, 1, 5, 3, 7);
  c0 = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  c1 = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  c2 = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  c3 = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}

template <int N, bool kKeepIndex>
CLIPKIT_ALWAYS_INLINE std::size_t run(std::span<const Segment2<double>> in, const Box2<double>& w,
                                      Segment2<double>* out, std::uint32_t* kept) {
  static_assert(N == 4, "the transposes are written for four lanes");
  using V = typename Lanes<N>::d;
  using M = typename Lanes<N>::m;
  std::size_t n = 0, i = 0;
  for (; i + N <= in.size(); i += N) {
    V px, py, qx, qy, ax, ay, bx, by;
    M keep, slow;
    // Lane loads in; a transpose out (the other way round measured slower on
    // AVX2: it spills registers).
    for (int j = 0; j < N; ++j) {
      px[j] = in[i + j].a.x;
      py[j] = in[i + j].a.y;
      qx[j] = in[i + j].b.x;
      qy[j] = in[i + j].b.y;
    }
    clip_lanes(px, py, qx, qy, w, ax, ay, bx, by, keep, slow);
    V row[N];
    transpose(ax, ay, bx, by, row[0], row[1], row[2], row[3]);
    const std::int64_t any_slow = slow[0] | slow[1] | slow[2] | slow[3];
    for (int j = 0; j < N; ++j) {
      if (any_slow != 0 && slow[j] != 0) [[unlikely]] {
        const LineClipResult<FloatKernel> r = liang_barsky<FloatKernel>(in[i + j], w);
        out[n] = r.segment;
        keep[j] = r.status != ClipStatus::rejected ? -1 : 0;
      } else {
        std::memcpy(static_cast<void*>(&out[n]), &row[j], sizeof row[j]);
      }
      if constexpr (kKeepIndex) kept[n] = static_cast<std::uint32_t>(i + j);
      n += keep[j] != 0;
    }
  }
  return n + clip_one_by_one<FloatKernel>(in.subspan(i), w, out + n,
                                          kKeepIndex ? kept + n : nullptr, i);
}

__attribute__((target("avx2"))) std::size_t run_avx2(std::span<const Segment2<double>> in,
                                                     const Box2<double>& w, Segment2<double>* out,
                                                     std::uint32_t* kept) {
  return kept ? run<4, true>(in, w, out, kept) : run<4, false>(in, w, out, kept);
}

// The same four lanes with AVX-512VL's 32 registers and mask registers: fewer
// spills (eight lanes were slower: GCC converts between mask and vector
// registers at every select).
__attribute__((target("avx512f,avx512vl,avx512dq"))) std::size_t run_avx512(
    std::span<const Segment2<double>> in, const Box2<double>& w, Segment2<double>* out,
    std::uint32_t* kept) {
  return kept ? run<4, true>(in, w, out, kept) : run<4, false>(in, w, out, kept);
}

// FloatKernel::in_domain of every coordinate, one segment (four doubles) at
// a time (NaN fails both comparisons).
CLIPKIT_ALWAYS_INLINE bool in_domain(std::span<const Segment2<double>> in) {
  using V = Lanes<4>::d;
  using M = Lanes<4>::m;
  static_assert(sizeof(Segment2<double>) == sizeof(V));
  M ok = M{} - 1;
  for (const Segment2<double>& s : in) {
    V x;
    std::memcpy(&x, static_cast<const void*>(&s), sizeof x);
    const V a = vabs(x);
    ok &= (a <= FloatKernel::kMaxMagnitude) & ((a >= FloatKernel::kMinMagnitude) | (a == 0.0));
  }
  return (ok[0] & ok[1] & ok[2] & ok[3]) != 0;
}

__attribute__((target("avx2"))) bool in_domain_avx2(std::span<const Segment2<double>> in) {
  return in_domain(in);
}

LineBatchIsa g_forced = LineBatchIsa::automatic;

}  // namespace

void set_line_batch_isa(LineBatchIsa isa) {
  g_forced = isa;
}

LineBatchIsa line_batch_isa() {
  if (g_forced != LineBatchIsa::automatic) return g_forced;
  static const LineBatchIsa best =
      __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq")
          ? LineBatchIsa::avx512
      : __builtin_cpu_supports("avx2") ? LineBatchIsa::avx2
                                       : LineBatchIsa::scalar;
  return best;
}

bool float_segments_in_domain(std::span<const Segment2<double>> in) {
  if (line_batch_isa() != LineBatchIsa::scalar) return in_domain_avx2(in);
  bool ok = true;
  for (const auto& s : in)
    ok &= (int(FloatKernel::in_domain(s.a.x)) & int(FloatKernel::in_domain(s.a.y)) &
           int(FloatKernel::in_domain(s.b.x)) & int(FloatKernel::in_domain(s.b.y))) != 0;
  return ok;
}

std::size_t clip_float_batch(std::span<const Segment2<double>> in, const Box2<double>& w,
                             Segment2<double>* out, std::uint32_t* kept) {
  switch (line_batch_isa()) {
    case LineBatchIsa::avx512:
      return run_avx512(in, w, out, kept);
    case LineBatchIsa::avx2:
      return run_avx2(in, w, out, kept);
    default:
      // The baseline: one segment at a time. (GCC's generic vectors need
      // SSE4's 64-bit compares and blends; on SSE2 alone it splits them into
      // scalar code three times slower than this loop.)
      return clip_one_by_one<FloatKernel>(in, w, out, kept);
  }
}

}  // namespace clipkit::detail
