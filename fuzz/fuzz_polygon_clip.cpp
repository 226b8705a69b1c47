// libFuzzer harness for polygon clipping against a convex window. The first
// byte picks the window: even a rectangle, odd a convex window. The
// remaining bytes are decoded once per kernel (float, fixed, exact), each
// kernel reading the same bytes: the window (decode_box / decode_convex_window)
// and a multipolygon around it (polygon_fuzz_decoder.hpp: valid star-shaped
// rings with holes, rings in arbitrary order, repeated and collinear
// vertices, vertices on window vertices and edges).
//
// Checks per kernel, both modes (split and raw):
//   - the contract against the oracles (check_polygon_clip: BSO pieces for
//     valid members, the even-odd and winding-number arrangement oracle for
//     any rings);
//   - the box fast paths change nothing (box_fast_paths on == off);
//   - rectangle windows: the rectangle path == the convex path on
//     as_convex_window(box) (split);
//   - exact kernel: idempotence, clip(clip(P, W), W) == clip(P, W) for valid
//     input, the same even-odd region for invalid input; and its default
//     route through the lazy exact kernel == eager rationals
//     (PolygonClipOptions::lazy false), vertex for vertex.
#include <cstddef>
#include <cstdint>
#include <string>

#include "clipkit/testing/polygon_contracts.hpp"
#include "clipkit/testing/polygon_fuzz_decoder.hpp"
#include "fuzz_common.hpp"

namespace ck = clipkit;
namespace ckt = clipkit::testing;
using ck::PolygonClipMode;
using ck::fuzz::CaseChecker;

namespace {

constexpr std::string_view kHarness = "fuzz_polygon_clip";

template <ck::Kernel K, class Window>
ck::MultiPolygon<typename K::FT> run(const ck::MultiPolygon<typename K::FT>& p, const Window& w,
                                     PolygonClipMode mode, bool fast) {
  ck::PolygonClipOptions o;
  o.mode = mode;
  o.box_fast_paths = fast;
  return ck::clip<typename K::FT, K>(p, w, o);
}

template <ck::Kernel K, class Window>
void fuzz_window(ckt::ByteReader& bytes, const Window& w) {
  const auto p = ckt::decode_polygons<K>(bytes, ckt::window_points<K>(w));
  const CaseChecker check(kHarness, K::name,
                          [&] { return ck::fuzz::text(w) + "; input " + ckt::text_of(p); });
  ck::fuzz::expect_valid(check, [&] {
    for (const auto& q : p) ck::validate_polygon<K>(q);
  });

  const auto oracle = ckt::make_polygon_oracle<K>(p, w);
  for (auto mode : {PolygonClipMode::split, PolygonClipMode::raw}) {
    const std::string m(ck::to_string(mode));
    const auto fast = run<K>(p, w, mode, true);
    const auto full = run<K>(p, w, mode, false);
    check.expect(oracle.check(fast, mode), m + " vs oracle");
    check.expect_true(fast == full, m + ": box fast paths == full pipeline", [&] {
      return "fast " + ckt::text_of(fast) + "\n        full " + ckt::text_of(full);
    });
    if constexpr (std::is_same_v<Window, ck::Box2<typename K::FT>>) {
      if (mode == PolygonClipMode::split) {
        const auto convex = run<K>(p, ck::as_convex_window<K>(w), mode, true);
        check.expect_true(fast == convex, "split: rectangle path == convex path", [&] {
          return "rect " + ckt::text_of(fast) + "\n        convex " + ckt::text_of(convex);
        });
      }
    }
    if constexpr (ck::kEvaluatesLazily<K>) {
      // The exact kernel clips through the lazy one by default: eager
      // rationals give the very same pieces.
      ck::PolygonClipOptions o;
      o.mode = mode;
      o.lazy = false;
      const auto eager = ck::clip<typename K::FT, K>(p, w, o);
      check.expect_true(fast == eager, m + ": through the lazy kernel == eager rationals", [&] {
        return "lazy " + ckt::text_of(fast) + "\n        eager " + ckt::text_of(eager);
      });
    }
    if constexpr (std::is_same_v<K, ck::ExactKernel>) {
      if (mode == PolygonClipMode::split) {
        // Valid input: the same pieces. Invalid input (or members merged
        // by the union) keeps its region but not necessarily its
        // representation where it touches itself (a vertex on another edge
        // is a pinch only the second clip sees).
        const auto again = run<K>(fast, w, mode, true);
        const bool strict = oracle.valid() && !oracle.merged();
        const bool same = strict ? again == fast : ckt::same_even_odd_region(again, fast);
        check.expect_true(same, strict ? "split idempotence" : "split idempotence (region)", [&] {
          return "once " + ckt::text_of(fast) + "\n        twice " + ckt::text_of(again);
        });
      }
    }
  }
}

template <ck::Kernel K>
void fuzz_case(ckt::ByteReader& bytes, bool convex) {
  if (convex) {
    if (const auto w = ckt::decode_convex_window<K>(bytes)) fuzz_window<K>(bytes, *w);
  } else {
    if (const auto w = ckt::decode_box<K>(bytes)) fuzz_window<K>(bytes, *w);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 512) return 0;
  const bool convex = (data[0] & 1) != 0;
  ck::fuzz::for_each_kernel([&]<ck::Kernel K>() {
    ckt::ByteReader bytes(data + 1, size - 1);
    fuzz_case<K>(bytes, convex);
  });
  return 0;
}
