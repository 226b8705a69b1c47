// libFuzzer harness for line clipping. The first byte picks the mode:
//
//   mode % 3 == 0  rectangle window:  Cohen-Sutherland, Liang-Barsky and
//                  Cyrus-Beck (through clip_unchecked), each against the oracle,
//                  all three identical (status, segment, t0, t1), each idempotent;
//                  the batch clip (float: vectorized) equal to Liang-Barsky;
//   mode % 3 == 1  convex window:     Cyrus-Beck against the oracle; Liang-Barsky
//                  too when the window happens to be an axis-aligned rectangle;
//   mode % 3 == 2  homogeneous:       clip_homogeneous against the oracle.
//
// The remaining bytes are decoded once per kernel (float, fixed, exact), each
// kernel reading the same bytes, so every input exercises all three. The
// float and exact decodings are then run again in the lazy exact kernel
// (core/lazy.hpp), whose status, parameters and endpoints must equal the
// eager exact kernel's on the same numbers, exactly.
//
// Idempotence is a contract wherever the clipped endpoints are exactly on the
// window: rectangles in every kernel (endpoints are clamped onto the axis-
// aligned boundary), convex windows and the clip volume in the exact kernel.
// A float or fixed point rounded onto a slanted edge or a clip plane may lie
// just outside it, so clipping again may move it; that is no violation.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <span>
#include <string>

#include "fuzz_common.hpp"

namespace ck = clipkit;
namespace ckt = clipkit::testing;
using ck::ClipStatus;
using ck::LineAlgorithm;
using ck::fuzz::CaseChecker;

namespace {

constexpr std::string_view kHarness = "fuzz_line_clip";
constexpr LineAlgorithm kRectAlgorithms[] = {
    LineAlgorithm::cohen_sutherland, LineAlgorithm::liang_barsky, LineAlgorithm::cyrus_beck};

std::string algorithm_name(LineAlgorithm a) {
  return std::string(ck::to_string(a));
}

// ---- rectangle windows ----

template <ck::Kernel K>
void fuzz_rect(ckt::ByteReader& bytes) {
  // Decode.
  const auto decoded = ckt::decode_rect_case<K>(bytes);
  if (!decoded) return;
  const auto& w = decoded->first;  // (clang 14 lambdas cannot capture structured bindings)
  const auto& s = decoded->second;
  const CaseChecker check(kHarness, K::name,
                          [&] { return "rect: " + ck::fuzz::text(w) + "; " + ck::fuzz::text(s); });
  ck::fuzz::expect_valid(check, [&] {
    ck::validate_window<K>(w);
    ck::validate_segment<K>(s, "segment");
  });

  // Run.
  ck::LineClipResult<K> got[3];
  for (int i = 0; i < 3; ++i) got[i] = ck::clip_unchecked<K>(s, w, kRectAlgorithms[i]);

  // Check: the oracle, the other algorithms, idempotence.
  const ck::fuzz::RectOracle<K> oracle(s, w);  // check_rect_clip, with one oracle call
  for (int i = 0; i < 3; ++i) {
    const std::string name = algorithm_name(kRectAlgorithms[i]);
    check.expect(oracle.violation(got[i]), name + " vs oracle");
    check.expect(ck::fuzz::rejected_shape_violation<K>(s, got[i]), name + " rejected result");
  }
  for (int i = 1; i < 3; ++i)
    check.expect_true(
        ck::fuzz::same_result(got[0], got[i]),
        algorithm_name(kRectAlgorithms[0]) + " == " + algorithm_name(kRectAlgorithms[i]),
        [&] { return ck::fuzz::text(got[0]) + " vs " + ck::fuzz::text(got[i]); });
  if constexpr (!std::is_same_v<K, ck::ExactKernel>) {
    // The batch clip (four lanes at a time for the float kernel, then a
    // scalar tail) on segments made of this one's coordinates: the survivors
    // of Liang-Barsky one by one, bit for bit.
    using Seg = ck::Segment2<typename K::FT>;
    const Seg batch[] = {s,
                         {s.b, s.a},
                         {{s.a.x, s.b.y}, {s.b.x, s.a.y}},
                         {s.a, s.a},
                         {{s.b.x, s.a.y}, s.b},
                         {s.b, {s.a.x, s.b.y}}};
    Seg out[std::size(batch)];
    std::uint32_t idx[std::size(batch)];
    const std::size_t n = ck::clip(std::span<const Seg>(batch), w, std::span<Seg>(out),
                                   std::span<std::uint32_t>(idx));
    std::size_t m = 0;
    bool same = true;
    for (std::size_t i = 0; i < std::size(batch); ++i) {
      const auto r = ck::liang_barsky<K>(batch[i], w);
      if (r.status == ClipStatus::rejected) continue;
      same &= m < n && idx[m] == i &&
              std::memcmp(static_cast<const void*>(&out[m]), static_cast<const void*>(&r.segment),
                          sizeof(Seg)) == 0;
      ++m;
    }
    check.expect_true(same && m == n, "batch clip == liang-barsky one by one", [&] {
      return std::to_string(n) + " survivors, " + std::to_string(m) + " one by one";
    });
  }
  for (int i = 0; i < 3; ++i) {
    if (got[i].status == ClipStatus::rejected) continue;
    const auto again = ck::clip_unchecked<K>(got[i].segment, w, kRectAlgorithms[i]);
    check.expect_true(
        again.status == ClipStatus::accepted && again.segment == got[i].segment,
        algorithm_name(kRectAlgorithms[i]) + " idempotence",
        [&] { return "first " + ck::fuzz::text(got[i]) + ", then " + ck::fuzz::text(again); });
  }
}

// ---- convex windows ----

// The window as a box when it is an axis-aligned rectangle.
template <ck::Kernel K>
std::optional<ck::Box2<typename K::FT>> as_box(const ck::ConvexWindow<K>& w) {
  if (w.size() != 4) return std::nullopt;
  auto lo = w[0], hi = w[0];
  for (const auto& p : w.vertices()) {
    if (K::compare(p.x, lo.x) < 0) lo.x = p.x;
    if (K::compare(p.y, lo.y) < 0) lo.y = p.y;
    if (K::compare(p.x, hi.x) > 0) hi.x = p.x;
    if (K::compare(p.y, hi.y) > 0) hi.y = p.y;
  }
  for (const auto& p : w.vertices())
    if ((K::compare(p.x, lo.x) != 0 && K::compare(p.x, hi.x) != 0) ||
        (K::compare(p.y, lo.y) != 0 && K::compare(p.y, hi.y) != 0))
      return std::nullopt;
  return ck::Box2<typename K::FT>{lo.x, lo.y, hi.x, hi.y};
}

template <ck::Kernel K>
void fuzz_convex(ckt::ByteReader& bytes) {
  // Decode.
  const auto decoded = ckt::decode_convex_case<K>(bytes);
  if (!decoded) return;
  const auto& w = decoded->first;
  const auto& s = decoded->second;
  const CaseChecker check(
      kHarness, K::name, [&] { return "convex: " + ck::fuzz::text(w) + "; " + ck::fuzz::text(s); });
  ck::fuzz::expect_valid(check, [&] { ck::validate_segment<K>(s, "segment"); });

  // Run.
  const auto got = ck::cyrus_beck<K>(s, w);
  const auto box = as_box<K>(w);

  // Check.
  check.expect(ckt::check_convex_clip<K>(s, w, got), "cyrus-beck (convex) vs oracle");
  check.expect(ck::fuzz::rejected_shape_violation<K>(s, got), "cyrus-beck rejected result");
  if (box) {
    const auto lb = ck::liang_barsky<K>(s, *box);
    check.expect_true(ck::fuzz::same_result(got, lb), "cyrus-beck (convex) == liang-barsky",
                      [&] { return ck::fuzz::text(got) + " vs " + ck::fuzz::text(lb); });
  }
  if constexpr (std::is_same_v<K, ck::ExactKernel>) {
    if (got.status != ClipStatus::rejected) {
      const auto again = ck::cyrus_beck<K>(got.segment, w);
      check.expect_true(again.status == ClipStatus::accepted && again.segment == got.segment,
                        "cyrus-beck (convex) idempotence", [&] {
                          return "first " + ck::fuzz::text(got) + ", then " + ck::fuzz::text(again);
                        });
    }
  }
}

// ---- homogeneous clip volume ----

template <ck::Kernel K>
bool is_origin(const ck::HPoint<typename K::FT>& p) {
  return K::sign(p.x) == 0 && K::sign(p.y) == 0 && K::sign(p.z) == 0 && K::sign(p.w) == 0;
}

template <ck::Kernel K>
void fuzz_homogeneous(ckt::ByteReader& bytes) {
  // Decode.
  const auto s = ckt::decode_hsegment<K>(bytes);
  if (!s) return;
  const CaseChecker check(kHarness, K::name, [&] { return "homogeneous: " + ck::fuzz::text(*s); });
  ck::fuzz::expect_valid(check, [&] {
    ck::validate_hpoint<K>(s->a, "segment start");
    ck::validate_hpoint<K>(s->b, "segment end");
  });

  // Run.
  const auto got = ck::clip_homogeneous<K>(*s);

  // Check.
  check.expect(ckt::check_hclip<K>(*s, got), "clip_homogeneous vs oracle");
  check.expect(ck::fuzz::rejected_shape_violation<K>(*s, got), "clip_homogeneous rejected result");
  // A clipped segment may end at the 4D origin (where it leaves the volume
  // through w = 0), which is no valid input point, so it is not clipped again.
  if constexpr (std::is_same_v<K, ck::ExactKernel>) {
    if (got.status != ClipStatus::rejected && !is_origin<K>(got.segment.a) &&
        !is_origin<K>(got.segment.b)) {
      const auto again = ck::clip_homogeneous<K>(got.segment);
      check.expect_true(again.status == ClipStatus::accepted && again.segment == got.segment,
                        "clip_homogeneous idempotence", [&] {
                          return "first " + ck::fuzz::text(got) + ", then " + ck::fuzz::text(again);
                        });
    }
  }
}

// ---- the lazy exact kernel against eager rationals ----

template <ck::Kernel S>
ck::Lazy lazy_of(const typename S::FT& v) {
  return ck::Lazy(S::exact_value(v));
}
template <ck::Kernel S>
ck::Point2<ck::Lazy> lazy_of(const ck::Point2<typename S::FT>& p) {
  return {lazy_of<S>(p.x), lazy_of<S>(p.y)};
}

bool operator==(const ck::Point2<ck::Lazy>& a, const ck::Point2<ck::Rational>& b) {
  return a.x == b.x && a.y == b.y;
}
bool operator==(const ck::HPoint<ck::Lazy>& a, const ck::HPoint<ck::Rational>& b) {
  for (int i = 0; i < 4; ++i)
    if (!(a[i] == b[i])) return false;
  return true;
}

// Lazy (l) and eager (e) results equal exactly.
template <class LR, class ER>
bool same_exact(const LR& l, const ER& e) {
  if (l.status != e.status || !(l.t0 == e.t0) || !(l.t1 == e.t1)) return false;
  return l.segment.a == e.segment.a && l.segment.b == e.segment.b;
}
template <ck::Kernel S>
ck::Point2<ck::Rational> exact_point(const ck::Point2<typename S::FT>& p) {
  return {S::exact_value(p.x), S::exact_value(p.y)};
}

// The numbers kernel S decoded, clipped by the lazy and the eager exact kernel.
template <ck::Kernel S>
void fuzz_lazy(ckt::ByteReader& bytes, int mode) {
  using L = ck::LazyKernel;
  using E = ck::ExactKernel;
  if (mode == 0) {
    const auto d = ckt::decode_rect_case<S>(bytes);
    if (!d) return;
    const auto& w = d->first;
    const auto& s = d->second;
    const CaseChecker check(
        kHarness, "lazy", [&] { return "rect: " + ck::fuzz::text(w) + "; " + ck::fuzz::text(s); });
    const ck::Box2<ck::Lazy> lw{lazy_of<S>(w.xmin), lazy_of<S>(w.ymin), lazy_of<S>(w.xmax),
                                lazy_of<S>(w.ymax)};
    const ck::Box2<ck::Rational> ew{S::exact_value(w.xmin), S::exact_value(w.ymin),
                                    S::exact_value(w.xmax), S::exact_value(w.ymax)};
    const ck::Segment2<ck::Lazy> ls{lazy_of<S>(s.a), lazy_of<S>(s.b)};
    const ck::Segment2<ck::Rational> es{exact_point<S>(s.a), exact_point<S>(s.b)};
    for (const auto a : kRectAlgorithms)
      check.expect_true(
          same_exact(ck::clip_unchecked<L>(ls, lw, a), ck::clip_unchecked<E>(es, ew, a)),
          "lazy == exact, " + algorithm_name(a), [] { return std::string(); });
  } else if (mode == 1) {
    const auto d = ckt::decode_convex_case<S>(bytes);
    if (!d) return;
    const auto& w = d->first;
    const auto& s = d->second;
    const CaseChecker check(kHarness, "lazy", [&] {
      return "convex: " + ck::fuzz::text(w) + "; " + ck::fuzz::text(s);
    });
    std::vector<L::Point> lr;
    std::vector<E::Point> er;
    for (const auto& p : w.vertices()) {
      lr.push_back(lazy_of<S>(p));
      er.push_back(exact_point<S>(p));
    }
    const auto lw = ck::ConvexWindow<L>::make(lr);
    const auto ew = ck::ConvexWindow<E>::make(er);
    const ck::Segment2<ck::Lazy> ls{lazy_of<S>(s.a), lazy_of<S>(s.b)};
    const ck::Segment2<ck::Rational> es{exact_point<S>(s.a), exact_point<S>(s.b)};
    check.expect_true(same_exact(ck::cyrus_beck<L>(ls, lw), ck::cyrus_beck<E>(es, ew)),
                      "lazy == exact, cyrus-beck (convex)", [] { return std::string(); });
  } else {
    const auto hs = ckt::decode_hsegment<S>(bytes);
    if (!hs) return;
    const CaseChecker check(kHarness, "lazy",
                            [&] { return "homogeneous: " + ck::fuzz::text(*hs); });
    ck::HSegment<ck::Lazy> ls;
    ck::HSegment<ck::Rational> es;
    for (int i = 0; i < 4; ++i) {
      ls.a[i] = lazy_of<S>(hs->a[i]);
      ls.b[i] = lazy_of<S>(hs->b[i]);
      es.a[i] = S::exact_value(hs->a[i]);
      es.b[i] = S::exact_value(hs->b[i]);
    }
    check.expect_true(same_exact(ck::clip_homogeneous<L>(ls), ck::clip_homogeneous<E>(es)),
                      "lazy == exact, clip_homogeneous", [] { return std::string(); });
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int mode = data[0] % 3;
  ck::fuzz::for_each_kernel([&]<ck::Kernel K>() {
    ckt::ByteReader bytes(data + 1, size - 1);
    switch (mode) {
      case 0:
        fuzz_rect<K>(bytes);
        break;
      case 1:
        fuzz_convex<K>(bytes);
        break;
      default:
        fuzz_homogeneous<K>(bytes);
        break;
    }
  });
  for (int k = 0; k < 2; ++k) {
    ckt::ByteReader bytes(data + 1, size - 1);
    k == 0 ? fuzz_lazy<ck::FloatKernel>(bytes, mode) : fuzz_lazy<ck::ExactKernel>(bytes, mode);
  }
  return 0;
}
