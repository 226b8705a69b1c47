// Contract checkers: does a kernel's line-clipping result keep its promise
// with respect to the exact oracle? Public, so users can hold their own
// clippers to the same contracts. Each returns std::nullopt when the contract
// holds, or a message saying which part broke.
//
//   exact: status, endpoints and parameters equal the oracle's.
//   fixed: status equal; endpoints equal the oracle's rounded to the nearest
//          grid unit (ties to even); parameters the correctly rounded doubles.
//   float: status equal; each coordinate within 4 ulp(M) of the oracle's, M the
//          largest magnitude among the input coordinates (segment and window);
//          parameters within 2^-51 |t| + 2^-1074.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "clipkit/clip/line_clip.hpp"
#include "clipkit/oracle/line_oracle.hpp"

namespace clipkit {

template <class T>
std::ostream& operator<<(std::ostream& os, const Point2<T>& p) {
  return os << "(" << p.x << ", " << p.y << ")";
}
template <class T>
std::ostream& operator<<(std::ostream& os, const Segment2<T>& s) {
  return os << "[" << s.a << " -> " << s.b << "]";
}
template <class T>
std::ostream& operator<<(std::ostream& os, const Box2<T>& b) {
  return os << "box[" << b.xmin << ", " << b.ymin << ", " << b.xmax << ", " << b.ymax << "]";
}
template <class T>
std::ostream& operator<<(std::ostream& os, const HPoint<T>& p) {
  return os << "(" << p.x << ", " << p.y << ", " << p.z << ", " << p.w << ")";
}
template <class T>
std::ostream& operator<<(std::ostream& os, const HSegment<T>& s) {
  return os << "[" << s.a << " -> " << s.b << "]";
}
template <Kernel K>
std::ostream& operator<<(std::ostream& os, const ConvexWindow<K>& w) {
  os << "window{";
  for (const auto& p : w.vertices()) os << p;
  return os << "}";
}
inline std::ostream& operator<<(std::ostream& os, ClipStatus s) {
  return os << to_string(s);
}

namespace testing {

// Kernel coordinates as exact rationals. Fixed coordinates stay in grid units,
// so the oracle sees exactly what the fixed kernel sees.
template <Kernel K>
Rational exact_of(const typename K::FT& v) {
  return K::to_rational(v, 0);
}
template <Kernel K>
Point2<Rational> exact_of(const Point2<typename K::FT>& p) {
  return {exact_of<K>(p.x), exact_of<K>(p.y)};
}
template <Kernel K>
Segment2<Rational> exact_of(const Segment2<typename K::FT>& s) {
  return {exact_of<K>(s.a), exact_of<K>(s.b)};
}
template <Kernel K>
Box2<Rational> exact_of(const Box2<typename K::FT>& b) {
  return {exact_of<K>(b.xmin), exact_of<K>(b.ymin), exact_of<K>(b.xmax), exact_of<K>(b.ymax)};
}
template <Kernel K>
HPoint<Rational> exact_of(const HPoint<typename K::FT>& p) {
  return {exact_of<K>(p.x), exact_of<K>(p.y), exact_of<K>(p.z), exact_of<K>(p.w)};
}
template <Kernel K>
HSegment<Rational> exact_of(const HSegment<typename K::FT>& s) {
  return {exact_of<K>(s.a), exact_of<K>(s.b)};
}

// The status the oracle's answer implies.
inline ClipStatus oracle_status(bool empty, const Rational& t0, const Rational& t1) {
  if (empty) return ClipStatus::rejected;
  return (t0 == 0 && t1 == 1) ? ClipStatus::accepted : ClipStatus::clipped;
}

// ulp of the largest magnitude m (m > 0, normal).
inline double ulp_of(double m) {
  return std::ldexp(1.0, std::ilogb(m) - 52);
}

// Largest magnitude of a list of kernel coordinates, as a double.
template <Kernel K>
double max_magnitude(std::initializer_list<typename K::FT> values) {
  double m = 0;
  for (const auto& v : values) m = std::max(m, std::fabs(K::to_double(v, 0)));
  return m;
}

// Checks one coordinate; accumulates the float error in ulps into *ulps.
template <Kernel K>
std::optional<std::string> coordinate_violation(const typename K::FT& got, const Rational& want,
                                                double m, double* ulps, const char* what) {
  std::ostringstream os;
  if constexpr (K::kNearestConstructions) {
    // The exact value rounded to the nearest kernel value (exact: itself).
    const auto r = K::nearest(want);
    if (got == r) return std::nullopt;
    os << what << ": got " << K::exact_value(got) << ", oracle " << to_string(want);
    if constexpr (!K::kExactConstructions) os << " rounds to " << K::exact_value(r);
  } else {
    // Within the kernel's construction bound for magnitude m.
    const Rational err = abs(Rational(K::exact_value(got) - want));
    const std::string shown = format_double(round_to_double(K::exact_value(got)));
    if (m == 0) {
      if (err == 0) return std::nullopt;
      os << what << ": got " << shown << ", oracle " << to_string(want) << " (all input zero)";
    } else {
      const double e = round_to_double(err) / ulp_of(m);
      if (ulps) *ulps = std::max(*ulps, e);
      if (err <= K::construction_bound(m)) return std::nullopt;
      os << what << ": got " << shown << ", oracle " << to_string(want) << " (" << e
         << " ulp of M = " << format_double(m) << ", bound 4)";
    }
  }
  return os.str();
}

template <Kernel K>
std::optional<std::string> param_violation(const typename K::Param& got, const Rational& want,
                                           const char* what) {
  std::ostringstream os;
  if constexpr (K::kNearestParams) {
    // The exact parameter rounded to the nearest Param value (exact: itself).
    if constexpr (K::kExactConstructions) {
      if (got == want) return std::nullopt;
      os << what << ": got " << got << ", oracle " << want;
    } else {
      if (got == round_to_double(want)) return std::nullopt;
      os << what << ": got " << format_double(got) << ", oracle " << to_string(want)
         << " rounds to " << format_double(round_to_double(want));
    }
  } else {
    const Rational err = abs(Rational(rational_from_double(got) - want));
    const Rational bound =
        abs(want) * Rational(1, mpz_class(1) << 51) + rational_from_double(std::ldexp(1.0, -1074));
    if (err <= bound) return std::nullopt;
    os << what << ": got " << format_double(got) << ", oracle " << to_string(want);
  }
  return os.str();
}

// Which part of a contract broke (for callers that count them separately).
enum class Violation : std::uint8_t { none, status, changed, coordinate, parameter };

namespace detail {

// The contract of a clip result, shared by segments (4 coordinates) and
// homogeneous segments (8): the status equals the oracle's; an accepted input
// comes back unchanged; a clipped one has every coordinate, then both
// parameters, within the kernel's promise.
template <Kernel K, std::size_t N>
std::optional<std::string> clip_violation(ClipStatus got_status, ClipStatus want_status,
                                          bool unchanged,
                                          const std::array<const typename K::FT*, N>& got,
                                          const std::array<const Rational*, N>& want,
                                          const std::array<const char*, N>& names,
                                          const typename K::Param& t0, const typename K::Param& t1,
                                          const Rational& w0, const Rational& w1, double m,
                                          double* ulps, Violation* kind) {
  auto fail = [kind](Violation v, std::optional<std::string> msg) {
    if (kind) *kind = v;
    return msg;
  };
  if (kind) *kind = Violation::none;
  if (got_status != want_status) {
    std::ostringstream os;
    os << "status: got " << got_status << ", oracle " << want_status;
    return fail(Violation::status, os.str());
  }
  if (want_status == ClipStatus::accepted && !unchanged)
    return fail(Violation::changed, "accepted segment was changed");
  if (want_status != ClipStatus::clipped) return std::nullopt;
  for (std::size_t i = 0; i < N; ++i)
    if (auto v = coordinate_violation<K>(*got[i], *want[i], m, ulps, names[i]))
      return fail(Violation::coordinate, v);
  if (auto v = param_violation<K>(t0, w0, "t0")) return fail(Violation::parameter, v);
  if (auto v = param_violation<K>(t1, w1, "t1")) return fail(Violation::parameter, v);
  return std::nullopt;
}

}  // namespace detail

template <Kernel K>
std::optional<std::string> line_clip_violation(const Segment2<typename K::FT>& in, double m,
                                               const LineClipResult<K>& got,
                                               const oracle::SegmentClip& want,
                                               double* ulps = nullptr, Violation* kind = nullptr) {
  const auto& g = got.segment;
  return detail::clip_violation<K, 4>(
      got.status, oracle_status(want.empty, want.t0, want.t1), g == in,
      {&g.a.x, &g.a.y, &g.b.x, &g.b.y}, {&want.a.x, &want.a.y, &want.b.x, &want.b.y},
      {"start x", "start y", "end x", "end y"}, got.t0, got.t1, want.t0, want.t1, m, ulps, kind);
}

template <Kernel K>
std::optional<std::string> hclip_violation(const HSegment<typename K::FT>& in, double m,
                                           const HClipResult<K>& got,
                                           const oracle::HSegmentClip& want, double* ulps = nullptr,
                                           Violation* kind = nullptr) {
  const auto& g = got.segment;
  return detail::clip_violation<K, 8>(
      got.status, oracle_status(want.empty, want.t0, want.t1), g == in,
      {&g.a.x, &g.a.y, &g.a.z, &g.a.w, &g.b.x, &g.b.y, &g.b.z, &g.b.w},
      {&want.a.x, &want.a.y, &want.a.z, &want.a.w, &want.b.x, &want.b.y, &want.b.z, &want.b.w},
      {"start x", "start y", "start z", "start w", "end x", "end y", "end z", "end w"}, got.t0,
      got.t1, want.t0, want.t1, m, ulps, kind);
}

// Convenience: run the oracle on the kernel's exact input and check.
template <Kernel K>
std::optional<std::string> check_rect_clip(const Segment2<typename K::FT>& s,
                                           const Box2<typename K::FT>& w,
                                           const LineClipResult<K>& got, double* ulps = nullptr,
                                           Violation* kind = nullptr) {
  const auto want = oracle::clip_segment_rect(exact_of<K>(s), exact_of<K>(w));
  const double m = max_magnitude<K>({s.a.x, s.a.y, s.b.x, s.b.y, w.xmin, w.ymin, w.xmax, w.ymax});
  return line_clip_violation<K>(s, m, got, want, ulps, kind);
}

template <Kernel K>
std::optional<std::string> check_convex_clip(const Segment2<typename K::FT>& s,
                                             const ConvexWindow<K>& w, const LineClipResult<K>& got,
                                             double* ulps = nullptr, Violation* kind = nullptr) {
  std::vector<Point2<Rational>> ring;
  double m = max_magnitude<K>({s.a.x, s.a.y, s.b.x, s.b.y});
  for (const auto& p : w.vertices()) {
    ring.push_back(exact_of<K>(p));
    m = std::max(m, max_magnitude<K>({p.x, p.y}));
  }
  const auto want = oracle::clip_segment_convex(exact_of<K>(s), ring);
  return line_clip_violation<K>(s, m, got, want, ulps, kind);
}

template <Kernel K>
std::optional<std::string> check_hclip(const HSegment<typename K::FT>& s, const HClipResult<K>& got,
                                       double* ulps = nullptr, Violation* kind = nullptr) {
  const auto want = oracle::clip_segment_homogeneous(exact_of<K>(s));
  double m = 0;
  for (int i = 0; i < 4; ++i) m = std::max(m, max_magnitude<K>({s.a[i], s.b[i]}));
  return hclip_violation<K>(s, m, got, want, ulps, kind);
}

}  // namespace testing
}  // namespace clipkit
