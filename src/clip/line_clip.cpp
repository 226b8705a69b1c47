#include "clipkit/clip/line_clip.hpp"

#include <algorithm>

namespace clipkit {

#define CLIPKIT_INSTANTIATE_LINE_CLIP(K)                                                      \
  template LineClipResult<K> liang_barsky<K>(const Segment2<K::FT>&, const Box2<K::FT>&);     \
  template LineClipResult<K> cohen_sutherland<K>(const Segment2<K::FT>&, const Box2<K::FT>&); \
  template LineClipResult<K> cyrus_beck<K>(const Segment2<K::FT>&, const ConvexWindow<K>&);   \
  template HClipResult<K> clip_homogeneous<K>(const HSegment<K::FT>&);                        \
  template ConvexWindow<K> ConvexWindow<K>::make(std::vector<K::Point>, std::string_view);
CLIPKIT_INSTANTIATE_LINE_CLIP(FloatKernel)
CLIPKIT_INSTANTIATE_LINE_CLIP(FixedKernel)
CLIPKIT_INSTANTIATE_LINE_CLIP(ExactKernel)
CLIPKIT_INSTANTIATE_LINE_CLIP(LazyKernel)
#undef CLIPKIT_INSTANTIATE_LINE_CLIP

std::string_view to_string(ClipStatus s) {
  switch (s) {
    case ClipStatus::rejected:
      return "rejected";
    case ClipStatus::accepted:
      return "accepted";
    case ClipStatus::clipped:
      return "clipped";
  }
  return "rejected";
}

std::string_view to_string(LineAlgorithm a) {
  switch (a) {
    case LineAlgorithm::cohen_sutherland:
      return "cohen-sutherland";
    case LineAlgorithm::liang_barsky:
      return "liang-barsky";
    case LineAlgorithm::cyrus_beck:
      return "cyrus-beck";
  }
  return "liang-barsky";
}

LineAlgorithm parse_line_algorithm(std::string_view name) {
  if (name == "cohen-sutherland") return LineAlgorithm::cohen_sutherland;
  if (name == "liang-barsky") return LineAlgorithm::liang_barsky;
  if (name == "cyrus-beck") return LineAlgorithm::cyrus_beck;
  throw InvalidInput("unknown algorithm '" + std::string(name) +
                     "' (expected cohen-sutherland, liang-barsky or cyrus-beck)");
}

namespace {

// Per kernel (by coordinate type, not by a branch on the kernel): whether
// every coordinate of a batch is in the kernel's domain, and the unchecked
// loop. The float kernel's are vectorized (src/clip/line_batch.cpp).
bool all_in_domain(std::span<const Segment2<double>> in) {
  return detail::float_segments_in_domain(in);
}
bool all_in_domain(std::span<const Segment2<std::int32_t>> in) {
  bool ok = true;
  for (const auto& s : in)
    ok &= (int(FixedKernel::valid(s.a.x)) & int(FixedKernel::valid(s.a.y)) &
           int(FixedKernel::valid(s.b.x)) & int(FixedKernel::valid(s.b.y))) != 0;
  return ok;
}
std::size_t clip_all(std::span<const Segment2<double>> in, const Box2<double>& w,
                     Segment2<double>* out, std::uint32_t* kept) {
  return detail::clip_float_batch(in, w, out, kept);
}
std::size_t clip_all(std::span<const Segment2<std::int32_t>> in, const Box2<std::int32_t>& w,
                     Segment2<std::int32_t>* out, std::uint32_t* kept) {
  return detail::clip_one_by_one<FixedKernel>(in, w, out, kept);
}

template <Kernel K>
std::size_t clip_batch(std::span<const Segment2<typename K::FT>> in, const Box2<typename K::FT>& w,
                       std::span<Segment2<typename K::FT>> out, std::span<std::uint32_t> kept) {
  validate_window<K>(w);
  if (out.size() < in.size())
    throw InvalidInput("batch clip: output span holds " + std::to_string(out.size()) +
                       " segments, input has " + std::to_string(in.size()));
  if (!kept.empty() && kept.size() < in.size())
    throw InvalidInput("batch clip: index span holds " + std::to_string(kept.size()) +
                       " entries, input has " + std::to_string(in.size()));
  // One branch-free pass decides validity; only a failing batch pays for the
  // per-segment check that names the first bad segment.
  if (!all_in_domain(in))
    for (std::size_t i = 0; i < in.size(); ++i)
      validate_segment<K>(in[i], "segment " + std::to_string(i + 1));
  return clip_all(in, w, out.data(), kept.empty() ? nullptr : kept.data());
}

}  // namespace

std::size_t clip(std::span<const Segment2<double>> in, const Box2<double>& w,
                 std::span<Segment2<double>> out, std::span<std::uint32_t> kept) {
  return clip_batch<FloatKernel>(in, w, out, kept);
}
std::size_t clip(std::span<const Segment2<std::int32_t>> in, const Box2<std::int32_t>& w,
                 std::span<Segment2<std::int32_t>> out, std::span<std::uint32_t> kept) {
  return clip_batch<FixedKernel>(in, w, out, kept);
}

}  // namespace clipkit
