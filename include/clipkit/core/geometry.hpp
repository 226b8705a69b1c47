// Plain geometric value types, templated on the coordinate type of a kernel.
#pragma once

#include <array>
#include <bit>
#include <compare>
#include <cstdint>
#include <type_traits>

// Hot inner-loop helpers are forced inline: the compiler's heuristics keep them
// out of line inside the (large) explicitly instantiated algorithms.
#if defined(__GNUC__) || defined(__clang__)
#define CLIPKIT_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define CLIPKIT_ALWAYS_INLINE inline
#endif

namespace clipkit {

// c ? a : b without a branch, for pointers, integers and doubles: on random
// data such choices are coin flips, and a mispredicted branch costs more than
// computing both sides. (Compilers turn a plain ?: into a branch more often
// than not.)
template <class T>
CLIPKIT_ALWAYS_INLINE T select(bool c, T a, T b) {
  if constexpr (std::is_pointer_v<T>) {
    const std::uintptr_t m = -std::uintptr_t(c);
    return reinterpret_cast<T>((reinterpret_cast<std::uintptr_t>(a) & m) |
                               (reinterpret_cast<std::uintptr_t>(b) & ~m));
  } else if constexpr (std::is_floating_point_v<T>) {
    static_assert(sizeof(T) == sizeof(std::uint64_t));
    const std::uint64_t m = -std::uint64_t(c);
    return std::bit_cast<T>((std::bit_cast<std::uint64_t>(a) & m) |
                            (std::bit_cast<std::uint64_t>(b) & ~m));
  } else {
    static_assert(std::is_integral_v<T>);
    using U = std::make_unsigned_t<T>;
    const U m = -U(c);
    return static_cast<T>((U(a) & m) | (U(b) & ~m));
  }
}

// 128-bit integers for exact fixed-point predicates (GCC and Clang).
__extension__ typedef __int128 int128;
__extension__ typedef unsigned __int128 uint128;

template <class T>
struct Point2 {
  T x{}, y{};
  friend bool operator==(const Point2&, const Point2&) = default;
};

// A directed segment from `a` to `b`; a == b is a valid (zero-length) segment.
template <class T>
struct Segment2 {
  Point2<T> a, b;
  friend bool operator==(const Segment2&, const Segment2&) = default;
};

// Closed axis-aligned box [xmin, xmax] x [ymin, ymax].
template <class T>
struct Box2 {
  T xmin{}, ymin{}, xmax{}, ymax{};
  friend bool operator==(const Box2&, const Box2&) = default;
};

// A point in homogeneous clip coordinates (x, y, z, w).
template <class T>
struct HPoint {
  T x{}, y{}, z{}, w{};
  const T& operator[](int i) const { return i == 0 ? x : i == 1 ? y : i == 2 ? z : w; }
  T& operator[](int i) { return i == 0 ? x : i == 1 ? y : i == 2 ? z : w; }
  friend bool operator==(const HPoint&, const HPoint&) = default;
};

template <class T>
struct HSegment {
  HPoint<T> a, b;
  friend bool operator==(const HSegment&, const HSegment&) = default;
};

}  // namespace clipkit
