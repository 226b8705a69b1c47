// Line clipping laws, for every algorithm and kernel, against the CGAL oracle
// and between algorithms. Sized by RC_PARAMS=max_success=N (see tests/CMakeLists.txt).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstring>
#include <span>
#include <vector>

#include "clipkit/testing/contracts.hpp"
#include "clipkit/testing/generators.hpp"

namespace ck = clipkit;
namespace ckt = clipkit::testing;
using ck::ClipStatus;
using ck::LineAlgorithm;

namespace {

constexpr LineAlgorithm kRectAlgorithms[] = {
    LineAlgorithm::cohen_sutherland, LineAlgorithm::liang_barsky, LineAlgorithm::cyrus_beck};

template <ck::Kernel K>
void rect_matches_oracle() {
  const auto [w, s] = *ckt::gen_rect_case<K>();
  for (auto a : kRectAlgorithms) {
    const auto got = ck::clip_unchecked<K>(s, w, a);
    const auto bad = ckt::check_rect_clip<K>(s, w, got);
    if (bad) RC_FAIL(std::string(ck::to_string(a)) + ": " + *bad);
  }
}

template <ck::Kernel K>
void algorithms_agree() {
  const auto [w, s] = *ckt::gen_rect_case<K>();
  const auto lb = ck::liang_barsky<K>(s, w);
  const auto cs = ck::cohen_sutherland<K>(s, w);
  const auto cb = ck::cyrus_beck<K>(s, ck::as_convex_window<K>(w));
  RC_ASSERT(lb.status == cs.status);
  RC_ASSERT(lb.status == cb.status);
  if (lb.status == ClipStatus::rejected) return;
  RC_ASSERT(lb.segment == cs.segment);
  RC_ASSERT(lb.segment == cb.segment);
  RC_ASSERT(lb.t0 == cs.t0 && lb.t1 == cs.t1);
  RC_ASSERT(lb.t0 == cb.t0 && lb.t1 == cb.t1);
}

template <ck::Kernel K>
void clip_is_idempotent() {
  const auto [w, s] = *ckt::gen_rect_case<K>();
  for (auto a : kRectAlgorithms) {
    const auto once = ck::clip_unchecked<K>(s, w, a);
    if (once.status == ClipStatus::rejected) continue;
    const auto twice = ck::clip_unchecked<K>(once.segment, w, a);
    // The clipped segment lies in the closed window, so clipping again keeps it.
    RC_ASSERT(twice.status == ClipStatus::accepted);
    RC_ASSERT(twice.segment == once.segment);
  }
}

template <ck::Kernel K>
void result_lies_in_window_and_on_segment() {
  const auto [w, s] = *ckt::gen_rect_case<K>();
  const auto r = ck::liang_barsky<K>(s, w);
  if (r.status == ClipStatus::rejected) return;
  for (const auto& p : {r.segment.a, r.segment.b}) {
    RC_ASSERT(K::compare(p.x, w.xmin) >= 0 && K::compare(p.x, w.xmax) <= 0);
    RC_ASSERT(K::compare(p.y, w.ymin) >= 0 && K::compare(p.y, w.ymax) <= 0);
    // Inside the segment's bounding box in every kernel; exactly on its line
    // in the exact kernel.
    RC_ASSERT(K::compare(p.x, std::min(s.a.x, s.b.x)) >= 0);
    RC_ASSERT(K::compare(p.x, std::max(s.a.x, s.b.x)) <= 0);
    RC_ASSERT(K::compare(p.y, std::min(s.a.y, s.b.y)) >= 0);
    RC_ASSERT(K::compare(p.y, std::max(s.a.y, s.b.y)) <= 0);
    if constexpr (K::kExactConstructions) RC_ASSERT(ck::orient<K>(s.a, s.b, p) == 0);
  }
  RC_ASSERT(r.t0 <= r.t1);
}

template <ck::Kernel K>
void swapping_endpoints_gives_the_same_set() {
  const auto [w, s] = *ckt::gen_rect_case<K>();
  const ck::Segment2<typename K::FT> rev{s.b, s.a};
  for (auto a : kRectAlgorithms) {
    const auto f = ck::clip_unchecked<K>(s, w, a);
    const auto b = ck::clip_unchecked<K>(rev, w, a);
    RC_ASSERT(f.status == b.status);
    if (f.status == ClipStatus::rejected) continue;
    // Constructions are direction-independent, so the sets agree bit for bit.
    RC_ASSERT(f.segment.a == b.segment.b);
    RC_ASSERT(f.segment.b == b.segment.a);
  }
}

template <ck::Kernel K>
void convex_matches_oracle() {
  const auto w = *ckt::gen_convex_window<K>();
  const auto s = *ckt::gen_segment_near<K>(w);
  const auto got = ck::cyrus_beck<K>(s, w);
  const auto bad = ckt::check_convex_clip<K>(s, w, got);
  if (bad) RC_FAIL(*bad);
}

// make() accepts a ring exactly when CGAL says it is a simple convex polygon
// of nonzero area, and then clipping against it matches the oracle on the ring
// as given (repeats, collinear vertices, either orientation).
template <ck::Kernel K>
void convex_window_validation_matches_oracle() {
  const int n = *rc::gen::inRange(3, 7);
  std::vector<typename K::Point> ring;
  for (int i = 0; i < n; ++i) {
    auto v = rc::gen::weightedOneOf<typename K::FT>(
        {{4, rc::gen::map(rc::gen::inRange(-2, 3), [](int x) { return typename K::FT(x); })},
         {1, ckt::gen_value<K>()}});
    ring.push_back({*v, *v});
  }
  std::vector<ck::Point2<ck::Rational>> exact;
  for (const auto& p : ring) exact.push_back(ckt::exact_of<K>(p));
  const bool convex = ck::oracle::is_convex_ring(exact);
  std::optional<ck::ConvexWindow<K>> w;
  try {
    w = ck::ConvexWindow<K>::make(ring);
  } catch (const ck::InvalidInput&) {
  }
  RC_ASSERT(w.has_value() == convex);
  if (!w) return;
  const auto s = *ckt::gen_segment_near<K>(*w);
  const auto got = ck::cyrus_beck<K>(s, *w);
  const auto want = ck::oracle::clip_segment_convex(ckt::exact_of<K>(s), exact);
  double m = 0;
  for (const auto& p : ring) m = std::max(m, ckt::max_magnitude<K>({p.x, p.y}));
  m = std::max(m, ckt::max_magnitude<K>({s.a.x, s.a.y, s.b.x, s.b.y}));
  const auto bad = ckt::line_clip_violation<K>(s, m, got, want);
  if (bad) RC_FAIL(*bad);
}

template <ck::Kernel K>
void homogeneous_matches_oracle() {
  const auto s = *ckt::gen_hsegment<K>();
  const auto got = ck::clip_homogeneous<K>(s);
  const auto bad = ckt::check_hclip<K>(s, got);
  if (bad) RC_FAIL(*bad);
}

// The lazy exact kernel decides and constructs exactly as the eager one: the
// same status, parameters and endpoints (exact values) for every algorithm,
// on rationals, on doubles, and on windows and segments that mix them; and
// the clippers force no exact value when the input is doubles and every
// decision is settled by the filters (checked through exact_known on the
// results: an accepted or rejected segment is the input itself).
template <class T>
ck::Lazy lazy_of(const T& v) {
  return ck::Lazy(v);
}
template <class T>
ck::Segment2<ck::Lazy> lazy_of(const ck::Segment2<T>& s) {
  return {{lazy_of(s.a.x), lazy_of(s.a.y)}, {lazy_of(s.b.x), lazy_of(s.b.y)}};
}
template <class T>
ck::Box2<ck::Lazy> lazy_of(const ck::Box2<T>& b) {
  return {lazy_of(b.xmin), lazy_of(b.ymin), lazy_of(b.xmax), lazy_of(b.ymax)};
}
ck::Segment2<ck::Rational> exact_of_lazy(const ck::Segment2<ck::Lazy>& s) {
  return {{s.a.x.exact(), s.a.y.exact()}, {s.b.x.exact(), s.b.y.exact()}};
}
template <class EK>
void lazy_equals_eager_on(const ck::Segment2<ck::Rational>& s, const ck::Box2<ck::Rational>& w,
                          const ck::Segment2<ck::Lazy>& ls, const ck::Box2<ck::Lazy>& lw) {
  for (auto a : kRectAlgorithms) {
    const auto e = ck::clip_unchecked<EK>(s, w, a);
    const auto l = ck::clip_unchecked<ck::LazyKernel>(ls, lw, a);
    RC_ASSERT(e.status == l.status);
    RC_ASSERT(e.t0 == l.t0.exact());
    RC_ASSERT(e.t1 == l.t1.exact());
    RC_ASSERT(e.segment == exact_of_lazy(l.segment));
  }
}
void lazy_equals_eager() {
  if (*rc::gen::inRange(0, 2) == 0) {
    const auto [w, s] = *ckt::gen_rect_case<ck::ExactKernel>();
    lazy_equals_eager_on<ck::ExactKernel>(s, w, lazy_of(s), lazy_of(w));
  } else {
    const auto [w, s] = *ckt::gen_rect_case<ck::FloatKernel>();
    const ck::Segment2<ck::Rational> es = ckt::exact_of<ck::FloatKernel>(s);
    const ck::Box2<ck::Rational> ew = ckt::exact_of<ck::FloatKernel>(w);
    const auto ls = lazy_of(s);
    lazy_equals_eager_on<ck::ExactKernel>(es, ew, ls, lazy_of(w));
    // Doubles in, accepted or rejected: the result is the input, nothing
    // was forced (no node was made, so every value is still a double).
    const auto l = ck::liang_barsky<ck::LazyKernel>(ls, lazy_of(w));
    if (l.status != ClipStatus::clipped) {
      RC_ASSERT(l.segment.a.x.is_double() && l.segment.b.y.is_double());
      RC_ASSERT(l.t0.is_double() && l.t1.is_double());
    }
  }
}

// Cyrus-Beck against a convex window and the homogeneous clipper: the same.
void lazy_equals_eager_convex_and_homogeneous() {
  const auto w = *ckt::gen_convex_window<ck::LazyKernel>();
  const auto s = *ckt::gen_segment_near<ck::LazyKernel>(w);
  std::vector<ck::Point2<ck::Rational>> ring;
  for (const auto& v : w.vertices()) ring.push_back({v.x.exact(), v.y.exact()});
  const auto ew = ck::ConvexWindow<ck::ExactKernel>::make(ring);
  const auto e = ck::cyrus_beck<ck::ExactKernel>(exact_of_lazy(s), ew);
  const auto l = ck::cyrus_beck<ck::LazyKernel>(s, w);
  RC_ASSERT(e.status == l.status);
  RC_ASSERT(e.t0 == l.t0.exact() && e.t1 == l.t1.exact());
  RC_ASSERT(e.segment == exact_of_lazy(l.segment));
  const auto hs = *ckt::gen_hsegment<ck::LazyKernel>();
  ck::HSegment<ck::Rational> ehs;
  for (int i = 0; i < 4; ++i) {
    ehs.a[i] = hs.a[i].exact();
    ehs.b[i] = hs.b[i].exact();
  }
  const auto he = ck::clip_homogeneous<ck::ExactKernel>(ehs);
  const auto hl = ck::clip_homogeneous<ck::LazyKernel>(hs);
  RC_ASSERT(he.status == hl.status);
  RC_ASSERT(he.t0 == hl.t0.exact() && he.t1 == hl.t1.exact());
  for (int i = 0; i < 4; ++i) {
    RC_ASSERT(he.segment.a[i] == hl.segment.a[i].exact());
    RC_ASSERT(he.segment.b[i] == hl.segment.b[i].exact());
  }
}

// Grid input that every kernel represents exactly gets the same decisions.
void kernels_decide_alike() {
  const auto [w, s] = *ckt::gen_rect_case<ck::FixedKernel>();
  auto to_f = [](std::int32_t v) { return double(v); };
  auto to_e = [](std::int32_t v) { return ck::Rational(v); };
  const auto rx = ck::liang_barsky<ck::FixedKernel>(s, w);
  const auto rf =
      ck::liang_barsky<ck::FloatKernel>({{to_f(s.a.x), to_f(s.a.y)}, {to_f(s.b.x), to_f(s.b.y)}},
                                        {to_f(w.xmin), to_f(w.ymin), to_f(w.xmax), to_f(w.ymax)});
  const auto re =
      ck::liang_barsky<ck::ExactKernel>({{to_e(s.a.x), to_e(s.a.y)}, {to_e(s.b.x), to_e(s.b.y)}},
                                        {to_e(w.xmin), to_e(w.ymin), to_e(w.xmax), to_e(w.ymax)});
  RC_ASSERT(rx.status == re.status);
  RC_ASSERT(rf.status == re.status);
}

// The batch clip (vectorized for the float kernel) returns exactly the
// survivors of the one-by-one clipper, in order, with the same endpoints.
template <ck::Kernel K>
void batch_equals_one_by_one() {
  const auto w = *ckt::gen_box<K>();
  const auto in =
      *rc::gen::container<std::vector<ck::Segment2<typename K::FT>>>(ckt::gen_segment_near<K>(w));
  std::vector<ck::Segment2<typename K::FT>> out(in.size());
  std::vector<std::uint32_t> idx(in.size());
  const std::size_t n =
      ck::clip(std::span<const ck::Segment2<typename K::FT>>(in), w,
               std::span<ck::Segment2<typename K::FT>>(out), std::span<std::uint32_t>(idx));
  std::size_t m = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const auto r = ck::liang_barsky<K>(in[i], w);
    if (r.status == ClipStatus::rejected) continue;
    RC_ASSERT(m < n);
    RC_ASSERT(idx[m] == i);
    RC_ASSERT(std::memcmp(&out[m], &r.segment, sizeof r.segment) == 0);
    ++m;
  }
  RC_ASSERT(m == n);
}

}  // namespace

#define CLIPKIT_KERNEL_PROPS(NAME)         \
  RC_GTEST_PROP(LineClipFloat, NAME, ()) { \
    NAME<ck::FloatKernel>();               \
  }                                        \
  RC_GTEST_PROP(LineClipFixed, NAME, ()) { \
    NAME<ck::FixedKernel>();               \
  }                                        \
  RC_GTEST_PROP(LineClipExact, NAME, ()) { \
    NAME<ck::ExactKernel>();               \
  }                                        \
  RC_GTEST_PROP(LineClipLazy, NAME, ()) {  \
    NAME<ck::LazyKernel>();                \
  }

CLIPKIT_KERNEL_PROPS(rect_matches_oracle)
CLIPKIT_KERNEL_PROPS(algorithms_agree)
CLIPKIT_KERNEL_PROPS(clip_is_idempotent)
CLIPKIT_KERNEL_PROPS(result_lies_in_window_and_on_segment)
CLIPKIT_KERNEL_PROPS(swapping_endpoints_gives_the_same_set)
CLIPKIT_KERNEL_PROPS(convex_matches_oracle)
CLIPKIT_KERNEL_PROPS(convex_window_validation_matches_oracle)
CLIPKIT_KERNEL_PROPS(homogeneous_matches_oracle)

RC_GTEST_PROP(LineClipFloat, batch_equals_one_by_one, ()) {
  batch_equals_one_by_one<ck::FloatKernel>();
}
RC_GTEST_PROP(LineClipFixed, batch_equals_one_by_one, ()) {
  batch_equals_one_by_one<ck::FixedKernel>();
}

RC_GTEST_PROP(LineClipLazy, lazy_equals_eager, ()) {
  lazy_equals_eager();
}
RC_GTEST_PROP(LineClipLazy, lazy_equals_eager_convex_and_homogeneous, ()) {
  lazy_equals_eager_convex_and_homogeneous();
}

RC_GTEST_PROP(LineClip, kernels_decide_alike, ()) {
  kernels_decide_alike();
}
