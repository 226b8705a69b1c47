// The contract "your" plain-double clipper is held to, shared by the property
// test and the fuzzer: on a small integer grid it must make exactly the
// oracle's decisions and put the endpoints where the oracle does, up to the
// rounding of its two constructions.
//
// Why plain double is fine there: with integer coordinates of magnitude at
// most 2^20, every difference p_i, q_i is an exact double (below 2^21). The
// only rounded step in a decision is r = q_i / p_i, and correctly rounded
// division is monotone; two different ratios of such integers differ by at
// least 2^-42, far more than the ulp (2^-52) of the values in [0, 2] it is
// compared with, so no comparison can flip or tie falsely. Decisions (reject,
// accept, clip) are therefore exact. Only the endpoints x0 + t dx are rounded,
// by a few ulps of the input magnitude M: within 1e-12 M.
#pragma once

#include <clipkit/oracle/line_oracle.hpp>
#include <clipkit/testing/contracts.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>

#include "my_clipper.hpp"

namespace my {

using GridBox = clipkit::Box2<std::int32_t>;
using GridSegment = clipkit::Segment2<std::int32_t>;

inline constexpr std::int32_t kGridLimit = 1 << 20;

inline bool on_small_grid(const GridBox& w, const GridSegment& s) {
  for (std::int32_t v : {w.xmin, w.ymin, w.xmax, w.ymax, s.a.x, s.a.y, s.b.x, s.b.y})
    if (std::abs(v) > kGridLimit) return false;
  return true;
}

// nullopt when my::liang_barsky agrees with clipkit's exact oracle.
inline std::optional<std::string> disagreement(const GridBox& w, const GridSegment& s) {
  namespace ckt = clipkit::testing;
  using K = clipkit::FixedKernel;  // int32 coordinates, exactly what the oracle sees
  const auto want = clipkit::oracle::clip_segment_rect(ckt::exact_of<K>(s), ckt::exact_of<K>(w));
  const auto got = liang_barsky({double(s.a.x), double(s.a.y), double(s.b.x), double(s.b.y)},
                                {double(w.xmin), double(w.ymin), double(w.xmax), double(w.ymax)});
  const auto status = ckt::oracle_status(want.empty, want.t0, want.t1);
  const clipkit::ClipStatus mine = got.status == Status::rejected   ? clipkit::ClipStatus::rejected
                                   : got.status == Status::accepted ? clipkit::ClipStatus::accepted
                                                                    : clipkit::ClipStatus::clipped;
  if (mine != status)
    return "status " + std::string(to_string(mine)) + ", oracle " + std::string(to_string(status));
  if (status != clipkit::ClipStatus::clipped) return std::nullopt;
  const double m =
      ckt::max_magnitude<K>({w.xmin, w.ymin, w.xmax, w.ymax, s.a.x, s.a.y, s.b.x, s.b.y});
  const double got_c[4] = {got.segment.x0, got.segment.y0, got.segment.x1, got.segment.y1};
  const clipkit::Rational want_c[4] = {want.a.x, want.a.y, want.b.x, want.b.y};
  for (int i = 0; i < 4; ++i)
    if (std::fabs(got_c[i] - clipkit::round_to_double(want_c[i])) > 1e-12 * m)
      return "endpoint coordinate " + std::to_string(i) + ": " + clipkit::format_double(got_c[i]) +
             ", oracle " + clipkit::to_string(want_c[i]);
  return std::nullopt;
}

}  // namespace my
