// Shared pieces of clipkit's libFuzzer harnesses. Every harness has the same
// three steps per kernel:
//
//   decode  bytes -> a valid structured case (clipkit/testing/fuzz_decoder.hpp),
//           or skip the input;
//   run     every algorithm that applies to the case;
//   check   each result against the exact oracle (clipkit/testing/contracts.hpp)
//           and against the other algorithms and itself (agreement, idempotence).
//
// A broken contract prints the case, exactly, and the violation to stderr and
// aborts, so libFuzzer saves the input as a crash file.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "clipkit/testing/contracts.hpp"
#include "clipkit/testing/fuzz_decoder.hpp"

namespace clipkit::fuzz {

// Calls f.template operator()<K>() for each of the three kernels.
template <class F>
void for_each_kernel(F&& f) {
  f.template operator()<FloatKernel>();
  f.template operator()<FixedKernel>();
  f.template operator()<ExactKernel>();
}

// ---- exact text of a case (round-trip exact, unlike operator<< on double) ----

inline std::string text(double v) {
  return format_double(v);
}
inline std::string text(std::int32_t v) {
  return std::to_string(v);
}
inline std::string text(const Rational& v) {
  return to_string(v);
}

template <class T>
std::string text(const Point2<T>& p) {
  return "(" + text(p.x) + ", " + text(p.y) + ")";
}
template <class T>
std::string text(const Segment2<T>& s) {
  return "segment " + text(s.a) + " -> " + text(s.b);
}
template <class T>
std::string text(const Box2<T>& b) {
  return "window x in [" + text(b.xmin) + ", " + text(b.xmax) + "], y in [" + text(b.ymin) + ", " +
         text(b.ymax) + "]";
}
template <Kernel K>
std::string text(const ConvexWindow<K>& w) {
  std::string out = "convex window (ccw)";
  for (const auto& p : w.vertices()) out += " " + text(p);
  return out;
}
template <class T>
std::string text(const HPoint<T>& p) {
  return "(" + text(p.x) + ", " + text(p.y) + ", " + text(p.z) + ", " + text(p.w) + ")";
}
template <class T>
std::string text(const HSegment<T>& s) {
  return "hsegment " + text(s.a) + " -> " + text(s.b);
}
template <class Result>  // LineClipResult<K> or HClipResult<K>
requires requires(const Result& r) {
  r.status;
  r.segment;
  r.t0;
  r.t1;
}
std::string text(const Result& r) {
  return std::string(to_string(r.status)) + " " + text(r.segment) + " t0=" + text(r.t0) +
         " t1=" + text(r.t1);
}

// ---- reporting ----

// Collects the checks for one decoded case; the first violation aborts.
// `describe` returns the case as exact text; it runs only on a violation.
template <class Describe>
class CaseChecker {
 public:
  CaseChecker(std::string_view harness, std::string_view kernel, Describe describe)
      : harness_(harness), kernel_(kernel), describe_(std::move(describe)) {}

  // `violation` is a contract checker's answer: nullopt means the contract holds.
  void expect(const std::optional<std::string>& violation, std::string_view what) const {
    if (violation) fail(what, *violation);
  }
  // `detail` is called only when `ok` is false.
  template <class Detail>
  void expect_true(bool ok, std::string_view what, Detail&& detail) const {
    if (!ok) fail(what, detail());
  }

  [[noreturn]] void fail(std::string_view what, const std::string& detail) const {
    const std::string c = describe_();
    std::fprintf(stderr,
                 "\n==== clipkit %.*s: contract violation ====\n"
                 "kernel: %.*s\ncase:   %s\ncheck:  %.*s\nwhat:   %s\n\n",
                 int(harness_.size()), harness_.data(), int(kernel_.size()), kernel_.data(),
                 c.c_str(), int(what.size()), what.data(), detail.c_str());
    std::fflush(stderr);
    std::abort();
  }

 private:
  std::string_view harness_, kernel_;
  Describe describe_;
};

// The decoders promise valid input (the algorithms run unchecked on it): hold
// them to it with the API's own validation.
template <class Checker, class Validate>
void expect_valid(const Checker& check, Validate&& validate) {
  try {
    validate();
  } catch (const InvalidInput& e) {
    check.fail("the decoder returns valid input", e.what());
  }
}

// ---- the oracle, once per case ----

// check_rect_clip asks the oracle anew for every result; a rectangle case is
// checked for three algorithms, so this holds the oracle's answer (and the
// input magnitude M of the float contract) and checks each result against it
// with the same contract checker.
template <Kernel K>
class RectOracle {
 public:
  RectOracle(const Segment2<typename K::FT>& s, const Box2<typename K::FT>& w)
      : s_(s),
        want_(oracle::clip_segment_rect(testing::exact_of<K>(s), testing::exact_of<K>(w))),
        m_(testing::max_magnitude<K>(
            {s.a.x, s.a.y, s.b.x, s.b.y, w.xmin, w.ymin, w.xmax, w.ymax})) {}
  std::optional<std::string> violation(const LineClipResult<K>& got) const {
    return testing::line_clip_violation<K>(s_, m_, got, want_);
  }

 private:
  Segment2<typename K::FT> s_;
  oracle::SegmentClip want_;
  double m_;
};

// ---- comparisons between results ----

template <Kernel K>
bool same_result(const LineClipResult<K>& x, const LineClipResult<K>& y) {
  return x.status == y.status && x.segment == y.segment && x.t0 == y.t0 && x.t1 == y.t1;
}

// The documented shape of a rejected result: the input, with t0 = t1 = 0.
template <Kernel K, class Seg, class Result>
std::optional<std::string> rejected_shape_violation(const Seg& in, const Result& r) {
  if (r.status != ClipStatus::rejected) return std::nullopt;
  if (r.segment == in && r.t0 == typename K::Param(0) && r.t1 == typename K::Param(0))
    return std::nullopt;
  return "rejected result must keep the input and t0 = t1 = 0, got " + text(r);
}

}  // namespace clipkit::fuzz
