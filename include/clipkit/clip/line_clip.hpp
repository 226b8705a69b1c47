// The line-clipping facade: validated entry points over the algorithms.
//
//   clip(segment, box)                      Liang-Barsky by default
//   clip(segment, box, LineAlgorithm::...)  any rectangle algorithm
//   clip(segment, convex_window)            Cyrus-Beck
//   clip(hsegment)                          homogeneous clip volume
//   clip(span in, box, span out)            batch, rejected segments dropped
//
// The kernel follows from the coordinate type (double -> FloatKernel,
// int32_t -> FixedKernel, Rational -> ExactKernel) or is given explicitly.
#pragma once

#include <span>
#include <string>

#include "clipkit/clip/cohen_sutherland.hpp"
#include "clipkit/clip/cyrus_beck.hpp"
#include "clipkit/clip/homogeneous.hpp"
#include "clipkit/clip/liang_barsky.hpp"
#include "clipkit/core/lazy.hpp"

namespace clipkit {

enum class LineAlgorithm : std::uint8_t { cohen_sutherland, liang_barsky, cyrus_beck };

std::string_view to_string(LineAlgorithm a);
LineAlgorithm parse_line_algorithm(std::string_view name);  // throws InvalidInput

// KernelFor / KernelFor_t (the kernel of a coordinate type): core/kernel.hpp.

// The rectangle as a 4-vertex convex window (counter-clockwise).
template <Kernel K>
ConvexWindow<K> as_convex_window(const Box2<typename K::FT>& w) {
  return ConvexWindow<K>::make(
      {{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}});
}

template <Kernel K>
LineClipResult<K> clip_unchecked(const Segment2<typename K::FT>& s, const Box2<typename K::FT>& w,
                                 LineAlgorithm a) {
  switch (a) {
    case LineAlgorithm::cohen_sutherland:
      return cohen_sutherland<K>(s, w);
    case LineAlgorithm::cyrus_beck:
      return cyrus_beck<K>(s, as_convex_window<K>(w));
    case LineAlgorithm::liang_barsky:
      break;
  }
  return liang_barsky<K>(s, w);
}

template <class T, Kernel K = KernelFor_t<T>>
LineClipResult<K> clip(const Segment2<T>& s, const Box2<T>& w,
                       LineAlgorithm a = LineAlgorithm::liang_barsky) {
  validate_window<K>(w);
  validate_segment<K>(s, "segment");
  return clip_unchecked<K>(s, w, a);
}

template <class T, Kernel K = KernelFor_t<T>>
LineClipResult<K> clip(const Segment2<T>& s, const ConvexWindow<K>& w) {
  validate_segment<K>(s, "segment");
  return cyrus_beck<K>(s, w);
}

template <class T, Kernel K = KernelFor_t<T>>
HClipResult<K> clip(const HSegment<T>& s) {
  validate_hpoint<K>(s.a, "segment start");
  validate_hpoint<K>(s.b, "segment end");
  return clip_homogeneous<K>(s);
}

// Batch clipping against one rectangle: writes the non-empty results, in input
// order, to the front of `out` (which must be at least as long as `in`) and
// returns how many (elements past that count are unspecified: the loop is
// branch-free and may write there). `kept`, if not empty, receives each
// survivor's input index.
// The whole batch is validated first; an invalid segment throws and nothing is
// written.
std::size_t clip(std::span<const Segment2<double>> in, const Box2<double>& w,
                 std::span<Segment2<double>> out, std::span<std::uint32_t> kept = {});

namespace detail {
// The float batch clip's instruction set: chosen at run time (AVX-512VL where
// the processor has it, else AVX2, else the scalar loop); tests force each to
// compare them. Forcing one the processor lacks is the caller's error.
enum class LineBatchIsa : std::uint8_t { automatic, scalar, avx2, avx512 };
void set_line_batch_isa(LineBatchIsa isa);
LineBatchIsa line_batch_isa();
// FloatKernel::in_domain of every coordinate, vectorized.
bool float_segments_in_domain(std::span<const Segment2<double>> in);
// Liang-Barsky on every segment of `in`, the survivors written to the front
// of `out` (elements past the count may be written too) and, when `kept` is
// not null, their indices plus `first` to `kept`; returns their number. The
// batch loops of every kernel, and the scalar tail of the vectorized one.
template <Kernel K>
std::size_t clip_one_by_one(std::span<const Segment2<typename K::FT>> in,
                            const Box2<typename K::FT>& w, Segment2<typename K::FT>* out,
                            std::uint32_t* kept, std::size_t first = 0) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const LineClipResult<K> r = liang_barsky<K>(in[i], w);
    out[n] = r.segment;  // overwritten by the next survivor if this one is rejected
    if (kept) kept[n] = static_cast<std::uint32_t>(first + i);
    n += r.status != ClipStatus::rejected;
  }
  return n;
}
// The unchecked float batch loop (src/clip/line_batch.cpp); kept may be null.
std::size_t clip_float_batch(std::span<const Segment2<double>> in, const Box2<double>& w,
                             Segment2<double>* out, std::uint32_t* kept);
}  // namespace detail
std::size_t clip(std::span<const Segment2<std::int32_t>> in, const Box2<std::int32_t>& w,
                 std::span<Segment2<std::int32_t>> out, std::span<std::uint32_t> kept = {});

// Compiled once in src/clip/line_clip.cpp for the three kernels and the lazy
// exact kernel (core/lazy.hpp).
#define CLIPKIT_EXTERN_LINE_CLIP(K)                                                                \
  extern template LineClipResult<K> liang_barsky<K>(const Segment2<K::FT>&, const Box2<K::FT>&);   \
  extern template LineClipResult<K> cohen_sutherland<K>(const Segment2<K::FT>&,                    \
                                                        const Box2<K::FT>&);                       \
  extern template LineClipResult<K> cyrus_beck<K>(const Segment2<K::FT>&, const ConvexWindow<K>&); \
  extern template HClipResult<K> clip_homogeneous<K>(const HSegment<K::FT>&);                      \
  extern template ConvexWindow<K> ConvexWindow<K>::make(std::vector<K::Point>, std::string_view);
CLIPKIT_EXTERN_LINE_CLIP(FloatKernel)
CLIPKIT_EXTERN_LINE_CLIP(FixedKernel)
CLIPKIT_EXTERN_LINE_CLIP(ExactKernel)
CLIPKIT_EXTERN_LINE_CLIP(LazyKernel)
#undef CLIPKIT_EXTERN_LINE_CLIP

}  // namespace clipkit
