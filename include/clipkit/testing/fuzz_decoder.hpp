// Byte decoders for libFuzzer harnesses: turn the fuzzer's bytes into valid,
// structured clipping inputs, biased to the same degeneracies as the RapidCheck
// generators (generators.hpp): small-grid coordinates most of the time, values
// copied from window bounds and vertices or one step away from them,
// zero-length and axis-parallel segments, lines through window corners and
// along window edges, huge and tiny magnitudes, and raw 8-byte doubles.
//
// Header-only and independent of clang's FuzzedDataProvider and of RapidCheck,
// so it builds with any compiler. Every decoder returns std::nullopt for bytes
// that do not decode to a valid input (an empty or zero-area window, a window
// ConvexWindow::make rejects, the homogeneous origin); whatever it does return
// is inside the kernel's domain, so it may go straight to the unchecked
// algorithms. Public (target clipkit::testing):
//
//   extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
//     clipkit::testing::ByteReader r(data, size);
//     if (auto c = clipkit::testing::decode_rect_case<clipkit::FloatKernel>(r)) { ... }
//     return 0;
//   }
//
// Reading past the end yields zero bytes, and a zero byte always selects the
// most common choice (a small grid value), so short inputs decode too.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "clipkit/clip/line_clip.hpp"
#include "clipkit/testing/hull.hpp"

namespace clipkit::testing {

// ---------------------------------------------------------------------------
// ByteReader: consumes a byte buffer from the front.
// ---------------------------------------------------------------------------
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::size_t remaining() const { return size_ - pos_; }
  bool empty() const { return pos_ == size_; }

  // The next byte, or 0 past the end.
  std::uint8_t consume_byte() { return pos_ < size_ ? data_[pos_++] : 0; }

  // A little-endian unsigned integer from the next sizeof(T) bytes.
  template <std::unsigned_integral T = std::uint32_t>
  requires(!std::same_as<T, bool>) T consume_uint() {
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) v = T(v | T(T(consume_byte()) << (8 * i)));
    return v;
  }

  // A value in [lo, hi] (lo <= hi), from as few bytes as the range needs.
  template <std::integral T>
  requires(!std::same_as<T, bool>) T consume_in_range(T lo, T hi) {
    const std::uint64_t range = std::uint64_t(hi) - std::uint64_t(lo);
    std::uint64_t v = 0;
    for (std::uint64_t left = range; left != 0; left >>= 8) v = (v << 8) | consume_byte();
    if (range != UINT64_MAX) v %= range + 1;
    return T(std::uint64_t(lo) + v);
  }

  bool consume_bool() { return (consume_byte() & 1) != 0; }

  // Eight raw bytes as a double: any bit pattern, NaN and infinities included.
  double consume_double_bits() { return std::bit_cast<double>(consume_uint<std::uint64_t>()); }

  // Index i with probability weights[i] / sum (one byte when the sum is <= 256).
  std::size_t consume_weighted(std::initializer_list<unsigned> weights) {
    unsigned sum = 0;
    for (unsigned w : weights) sum += w;
    unsigned v = sum <= 256 ? consume_byte() % sum : consume_in_range(0u, sum - 1);
    std::size_t i = 0;
    for (unsigned w : weights) {
      if (v < w) return i;
      v -= w;
      ++i;
    }
    return weights.size() - 1;
  }

  // One element of a non-empty list.
  template <class T>
  T pick(std::initializer_list<T> items) {
    return *(items.begin() + consume_in_range<std::size_t>(0, items.size() - 1));
  }
  template <class T>
  const T& pick(std::span<const T> items) {
    return items[consume_in_range<std::size_t>(0, items.size() - 1)];
  }
  template <class T>
  const T& pick(const std::vector<T>& items) {
    return pick(std::span<const T>(items));
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

// ---------------------------------------------------------------------------
// Domain helpers: decoded values never leave the kernel's input domain.
// ---------------------------------------------------------------------------

// Maps any double into the float kernel's domain (0 or 2^-200..2^200):
// in-domain values unchanged, NaN to 0, infinities to +-2^200, and other
// values keep sign and mantissa with the binary exponent wrapped into range.
inline double into_float_domain(double v) {
  if (FloatKernel::in_domain(v)) return v;
  if (std::isnan(v)) return 0.0;
  if (std::isinf(v)) return std::copysign(FloatKernel::kMaxMagnitude, v);
  int e = 0;
  const double m = std::frexp(v, &e);                       // v = m 2^e, 1/2 <= |m| < 1
  const int wrapped = ((e + 199) % 400 + 400) % 400 - 199;  // in [-199, 200]
  return std::ldexp(m, wrapped);                            // |.| in [2^-200, 2^200)
}

namespace detail {

// r as a kernel value when it is exactly representable and in the domain.
template <Kernel K>
std::optional<typename K::FT> exact_value(const Rational& r) {
  return K::exactly(r);
}

template <Kernel K>
Rational as_rational(const typename K::FT& v) {
  return K::to_rational(v, 0);
}

// 2c - p (p mirrored about c), when representable.
template <Kernel K>
std::optional<typename K::Point> reflect(const typename K::Point& c, const typename K::Point& p) {
  const auto x = exact_value<K>(2 * as_rational<K>(c.x) - as_rational<K>(p.x));
  const auto y = exact_value<K>(2 * as_rational<K>(c.y) - as_rational<K>(p.y));
  if (!x || !y) return std::nullopt;
  return typename K::Point{*x, *y};
}

// (a + b) / 2, when representable.
template <Kernel K>
std::optional<typename K::Point> midpoint(const typename K::Point& a, const typename K::Point& b) {
  const auto x = exact_value<K>((as_rational<K>(a.x) + as_rational<K>(b.x)) / 2);
  const auto y = exact_value<K>((as_rational<K>(a.y) + as_rational<K>(b.y)) / 2);
  if (!x || !y) return std::nullopt;
  return typename K::Point{*x, *y};
}

}  // namespace detail

// ---------------------------------------------------------------------------
// Scalar values
// ---------------------------------------------------------------------------

// One coordinate. `related` holds values the input should often reuse (window
// bounds, earlier vertices): some values are copies of them or one step off.
template <Kernel K>
typename K::FT decode_value(ByteReader& r, std::span<const typename K::FT> related = {});

template <>
inline double decode_value<FloatKernel>(ByteReader& r, std::span<const double> related) {
  auto small = [&] { return double(r.consume_in_range(-6, 6)); };
  switch (r.consume_weighted({8, 4, 3, 2, 2, 1, 1, 1})) {
    case 0:
      return small();
    case 1:  // a copy of a related value
      return related.empty() ? small() : r.pick(related);
    case 2:  // eighths: exact, on a finer grid
      return r.consume_in_range(-64, 64) / 8.0;
    case 3:  // tenths: not representable, rounded
      return r.consume_in_range(-1000, 1000) / 10.0;
    case 4: {  // one ulp off a related value (or off a small value)
      const double v = related.empty() ? small() : r.pick(related);
      const double n = std::nextafter(v, r.consume_bool() ? 0x1p300 : -0x1p300);
      return FloatKernel::in_domain(n) ? n : v;
    }
    case 5: {  // huge and tiny magnitudes, including the domain limits
      if (r.consume_bool())
        return r.pick({0x1p200, -0x1p200, 0x1p-200, -0x1p-200, std::nextafter(0x1p200, 0.0),
                       std::nextafter(0x1p-200, 1.0), 0x1p100, 0x1p-100});
      const double d =
          std::ldexp(double(r.consume_in_range(-1000000, 1000000)), r.consume_in_range(-180, 180));
      return FloatKernel::in_domain(d) ? d : 0.0;
    }
    case 6: {  // a full 53-bit mantissa near 1
      const int k = r.consume_in_range(1, (1 << 30) - 1);
      const double d = 1.0 + std::ldexp(double(k), -30) + std::ldexp(double(k % 977), -52);
      return r.consume_bool() ? -d : d;
    }
    default:  // eight raw bytes, mapped into the domain
      return into_float_domain(r.consume_double_bits());
  }
}

template <>
inline std::int32_t decode_value<FixedKernel>(ByteReader& r,
                                              std::span<const std::int32_t> related) {
  constexpr std::int32_t kMax = 2147483647;
  auto small = [&] { return r.consume_in_range<std::int32_t>(-6, 6); };
  switch (r.consume_weighted({8, 4, 3, 2, 1, 1})) {
    case 0:
      return small();
    case 1:
      return related.empty() ? small() : r.pick(related);
    case 2:
      return r.consume_in_range<std::int32_t>(-300, 300);
    case 3: {  // one or two grid units off a related value
      const std::int64_t v = related.empty() ? small() : r.pick(related);
      const std::int64_t n = v + r.pick<std::int64_t>({-1, 1, -2, 2});
      return n < -kMax || n > kMax ? std::int32_t(v) : std::int32_t(n);
    }
    case 4:  // the range limits
      return r.pick<std::int32_t>(
          {kMax, -kMax, kMax - 1, -(kMax - 1), 1 << 30, -(1 << 30), 1 << 24, -(1 << 24)});
    default: {  // any int32 except the excluded -2^31
      const auto v = std::int32_t(r.consume_uint<std::uint32_t>());
      return v < -kMax ? -kMax : v;
    }
  }
}

template <>
inline Rational decode_value<ExactKernel>(ByteReader& r, std::span<const Rational> related) {
  auto small = [&] { return Rational(r.consume_in_range(-6, 6)); };
  auto fraction = [](const mpz_class& p, const mpz_class& q) {
    Rational v(p, q);
    v.canonicalize();
    return v;
  };
  switch (r.consume_weighted({8, 4, 3, 2, 1, 1, 1})) {
    case 0:
      return small();
    case 1:
      return related.empty() ? small() : r.pick(related);
    case 2:  // p/q with small q
      return fraction(r.consume_in_range(-40, 40), r.consume_in_range(1, 7));
    case 3: {  // a tiny step off a related value
      const Rational v = related.empty() ? small() : r.pick(related);
      const Rational step = fraction(1, mpz_class(1) << r.consume_in_range(1, 70));
      return r.consume_bool() ? Rational(v + step) : Rational(v - step);
    }
    case 4:  // large numerators over awkward denominators
      return fraction(mpz_class(r.consume_in_range(-1000000, 1000000)) * 1000000000000,
                      r.consume_in_range(1, 1000000));
    case 5:  // tenths
      return fraction(r.consume_in_range(-1000, 1000), 10);
    default: {  // the exact value of a raw finite double (any magnitude)
      const double d = r.consume_double_bits();
      return std::isfinite(d) ? rational_from_double(d) : Rational(0);
    }
  }
}

// ---------------------------------------------------------------------------
// Rectangle cases
// ---------------------------------------------------------------------------

// A window xmin < xmax, ymin < ymax; nullopt when the bytes give an empty one.
template <Kernel K>
std::optional<Box2<typename K::FT>> decode_box(ByteReader& r) {
  using FT = typename K::FT;
  FT v[4];
  v[0] = decode_value<K>(r);
  v[1] = decode_value<K>(r);
  // y bounds often reuse x bounds (square windows, shared corners).
  v[2] = decode_value<K>(r, std::span<const FT>(v, 2));
  v[3] = decode_value<K>(r, std::span<const FT>(v, 3));
  if (K::compare(v[0], v[1]) == 0 || K::compare(v[2], v[3]) == 0) return std::nullopt;
  if (K::compare(v[0], v[1]) > 0) std::swap(v[0], v[1]);
  if (K::compare(v[2], v[3]) > 0) std::swap(v[2], v[3]);
  return Box2<FT>{v[0], v[2], v[1], v[3]};
}

// A coordinate related to the bounds lo, hi: one of them (often) or a value
// near them.
template <Kernel K>
typename K::FT decode_coordinate_near(ByteReader& r, const typename K::FT& lo,
                                      const typename K::FT& hi) {
  const typename K::FT bounds[2] = {lo, hi};
  if (r.consume_weighted({4, 3}) == 1) return r.pick(std::span<const typename K::FT>(bounds));
  return decode_value<K>(r, bounds);
}

template <Kernel K>
typename K::Point decode_point_near(ByteReader& r, const Box2<typename K::FT>& w) {
  const auto x = decode_coordinate_near<K>(r, w.xmin, w.xmax);
  return {x, decode_coordinate_near<K>(r, w.ymin, w.ymax)};
}

// A segment around window w: free endpoints, endpoints on edges and corners,
// zero-length, axis-parallel, and lines through a corner.
template <Kernel K>
Segment2<typename K::FT> decode_segment_near(ByteReader& r, const Box2<typename K::FT>& w) {
  using Seg = Segment2<typename K::FT>;
  const std::size_t kind = r.consume_weighted({5, 1, 1, 1, 2, 1});
  if (kind == 5) {  // corner to corner: a window diagonal or edge
    const typename K::Point a{r.pick({w.xmin, w.xmax}), r.pick({w.ymin, w.ymax})};
    return Seg{a, {r.pick({w.xmin, w.xmax}), r.pick({w.ymin, w.ymax})}};
  }
  const auto p = decode_point_near<K>(r, w);
  switch (kind) {
    case 1:
      return Seg{p, p};  // zero length
    case 2:
      return Seg{p, {p.x, decode_coordinate_near<K>(r, w.ymin, w.ymax)}};  // vertical
    case 3:
      return Seg{p, {decode_coordinate_near<K>(r, w.xmin, w.xmax), p.y}};  // horizontal
    case 4: {  // through a corner c: p and its mirror image about c (or c itself)
      const typename K::Point c{r.pick({w.xmin, w.xmax}), r.pick({w.ymin, w.ymax})};
      const auto q = detail::reflect<K>(c, p);
      return Seg{p, q && r.consume_weighted({3, 1}) == 0 ? *q : c};
    }
    default:
      return Seg{p, decode_point_near<K>(r, w)};
  }
}

// A window and a segment related to it.
template <Kernel K>
std::optional<std::pair<Box2<typename K::FT>, Segment2<typename K::FT>>> decode_rect_case(
    ByteReader& r) {
  const auto w = decode_box<K>(r);
  if (!w) return std::nullopt;
  const auto s = decode_segment_near<K>(r, *w);
  return std::make_pair(*w, s);
}

// ---------------------------------------------------------------------------
// Convex-window cases
// ---------------------------------------------------------------------------

// The hull of 3..8 decoded points (coordinates often shared between points),
// sometimes with a repeated or collinear extra vertex and sometimes clockwise,
// validated by ConvexWindow::make. nullopt when the hull has no area.
template <Kernel K>
std::optional<ConvexWindow<K>> decode_convex_window(ByteReader& r) {
  using FT = typename K::FT;
  const int n = r.consume_in_range(3, 8);
  std::vector<FT> seen;
  std::vector<typename K::Point> pts;
  for (int i = 0; i < n; ++i) {
    const FT x = decode_value<K>(r, seen);
    seen.push_back(x);
    const FT y = decode_value<K>(r, seen);
    seen.push_back(y);
    pts.push_back({x, y});
  }
  auto ring = convex_hull<K>(std::move(pts));
  if (ring.size() < 3) return std::nullopt;
  const std::size_t i = r.consume_in_range<std::size_t>(0, ring.size() - 1);
  switch (r.consume_weighted({4, 1, 1})) {
    case 1:  // a repeated vertex
      ring.insert(ring.begin() + std::ptrdiff_t(i), ring[i]);
      break;
    case 2:  // a collinear vertex: the midpoint of an edge
      if (auto m = detail::midpoint<K>(ring[i], ring[(i + 1) % ring.size()]))
        ring.insert(ring.begin() + std::ptrdiff_t(i) + 1, *m);
      break;
    default:
      break;
  }
  if (r.consume_bool()) std::reverse(ring.begin(), ring.end());  // clockwise
  try {
    return ConvexWindow<K>::make(std::move(ring));
  } catch (const InvalidInput&) {
    return std::nullopt;
  }
}

// A segment around a convex window: endpoints at vertices, edge midpoints or
// free values related to the vertices; zero-length, through a vertex, along
// an edge's line, axis-parallel.
template <Kernel K>
Segment2<typename K::FT> decode_segment_near(ByteReader& r, const ConvexWindow<K>& w) {
  using FT = typename K::FT;
  using Seg = Segment2<FT>;
  std::vector<FT> coords;
  for (const auto& v : w.vertices()) {
    coords.push_back(v.x);
    coords.push_back(v.y);
  }
  auto vertex = [&] { return r.consume_in_range<std::size_t>(0, w.size() - 1); };
  auto end = [&]() -> typename K::Point {
    switch (r.consume_weighted({4, 3, 2})) {
      case 1:
        return w[vertex()];
      case 2: {
        const std::size_t i = vertex();
        if (auto m = detail::midpoint<K>(w[i], w[(i + 1) % w.size()])) return *m;
        return w[i];
      }
      default: {
        const FT x = decode_value<K>(r, coords);
        return {x, decode_value<K>(r, coords)};
      }
    }
  };
  const std::size_t kind = r.consume_weighted({5, 1, 2, 2, 1});
  const auto p = end();
  switch (kind) {
    case 1:
      return Seg{p, p};
    case 2: {  // through a vertex
      const auto& c = w[vertex()];
      const auto q = detail::reflect<K>(c, p);
      return Seg{p, q && r.consume_weighted({3, 1}) == 0 ? *q : c};
    }
    case 3: {  // on an edge's line: its endpoints, or beyond them
      const std::size_t i = vertex();
      const auto& a = w[i];
      const auto& b = w[(i + 1) % w.size()];
      const auto before = detail::reflect<K>(a, b), after = detail::reflect<K>(b, a);
      const auto u = before && r.consume_bool() ? *before : a;
      const auto v = after && r.consume_bool() ? *after : b;
      return r.consume_bool() ? Seg{u, v} : Seg{v, u};
    }
    case 4: {  // axis-parallel
      const FT t = decode_value<K>(r, coords);
      return r.consume_bool() ? Seg{p, {p.x, t}} : Seg{p, {t, p.y}};
    }
    default:
      return Seg{p, end()};
  }
}

template <Kernel K>
std::optional<std::pair<ConvexWindow<K>, Segment2<typename K::FT>>> decode_convex_case(
    ByteReader& r) {
  auto w = decode_convex_window<K>(r);
  if (!w) return std::nullopt;
  auto s = decode_segment_near<K>(r, *w);
  return std::make_pair(std::move(*w), s);
}

// ---------------------------------------------------------------------------
// Homogeneous cases
// ---------------------------------------------------------------------------

// A point in clip coordinates: small integers, often exactly on a clip plane
// (coord = +-w), sometimes a fraction or an extreme value; never the 4D origin.
template <Kernel K>
std::optional<HPoint<typename K::FT>> decode_hpoint(ByteReader& r) {
  using FT = typename K::FT;
  HPoint<FT> p;
  p.w = r.consume_weighted({6, 1}) == 0 ? FT(r.consume_in_range(-2, 5)) : decode_value<K>(r);
  for (int i = 0; i < 3; ++i) {
    switch (r.consume_weighted({3, 2, 2, 1})) {
      case 1:
        p[i] = p.w;
        break;
      case 2:
        p[i] = K::neg(p.w);
        break;
      case 3:
        p[i] = decode_value<K>(r, std::span<const FT>(&p.w, 1));
        break;
      default:
        p[i] = FT(r.consume_in_range(-7, 7));
        break;
    }
  }
  // Sometimes a non-integer coordinate (the bytes are read in every kernel so
  // that the kernels decode the rest of the input alike).
  const bool fraction = r.consume_weighted({5, 1}) == 1;
  const int at = fraction ? r.consume_in_range(0, 3) : 0;
  if (fraction)  // (never representable in the fixed kernel)
    if (auto v = K::exactly(K::exact_value(p[at]) + Rational(1, 4))) p[at] = *v;
  if (K::sign(p.x) == 0 && K::sign(p.y) == 0 && K::sign(p.z) == 0 && K::sign(p.w) == 0)
    return std::nullopt;
  return p;
}

// Two points, or: zero-length, antipodal (through the 4D origin), a positive
// multiple of the start (the same projected point), or the start with one
// coordinate changed.
template <Kernel K>
std::optional<HSegment<typename K::FT>> decode_hsegment(ByteReader& r) {
  using FT = typename K::FT;
  const std::size_t kind = r.consume_weighted({5, 1, 1, 1, 1});
  const auto a = decode_hpoint<K>(r);
  if (!a) return std::nullopt;
  HPoint<FT> b = *a;
  switch (kind) {
    case 1:
      break;
    case 2:
      for (int i = 0; i < 4; ++i) b[i] = K::neg((*a)[i]);
      break;
    case 3: {
      const int c = r.consume_in_range(2, 3);
      for (int i = 0; i < 4; ++i) {
        const auto v = detail::exact_value<K>(c * detail::as_rational<K>((*a)[i]));
        if (!v) return std::nullopt;
        b[i] = *v;
      }
      break;
    }
    case 4: {
      const int i = r.consume_in_range(0, 3);
      b[i] = decode_value<K>(r, std::span<const FT>(&(*a)[i], 1));
      if (K::sign(b.x) == 0 && K::sign(b.y) == 0 && K::sign(b.z) == 0 && K::sign(b.w) == 0)
        return std::nullopt;
      break;
    }
    default: {
      const auto q = decode_hpoint<K>(r);
      if (!q) return std::nullopt;
      b = *q;
      break;
    }
  }
  return HSegment<FT>{*a, b};
}

}  // namespace clipkit::testing
