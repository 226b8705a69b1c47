// libFuzzer harness for rasterization. The first byte picks the case kind:
//   0  rings on the 1/256 grid (clipkit/testing/raster_cases.hpp): every
//      kernel's fill == the oracle's exact coverage (check_coverage, spans
//      included); even-odd additive mod 2; the first three vertices of each
//      ring as a triangle: triangle_coverage<K> == the oracle's nonzero
//      coverage of that ring, for both traversals and both arithmetic paths
//      of the fixed kernel;
//   1  the same with off-grid values (each kernel on its own rounded or
//      snapped input);
//   2  a mesh (fan or jittered quad grid) tiling its outline: filled piece by
//      piece and drawn as triangles, every kernel covers each pixel exactly
//      as often as the outline (watertightness).
// The remaining bytes are decoded once into an exact case shared by the
// kernels.
#include <cstddef>
#include <cstdint>
#include <string>

#include "clipkit/raster/triangle.hpp"
#include "clipkit/testing/raster_cases.hpp"
#include "fuzz_common.hpp"

namespace ck = clipkit;
namespace ckt = clipkit::testing;
using ck::fuzz::CaseChecker;

namespace {

constexpr std::string_view kHarness = "fuzz_raster";

template <ck::Kernel K>
ck::raster::CoverageMask triangle_mask(const ckt::RRing& r, int w, int h,
                                       const ck::raster::TriangleOptions& o) {
  const auto in = ckt::to_kernel<K>({r}, o.subpixel_bits);
  const auto& t = in.rings.front();
  return ck::raster::triangle_coverage<K>(t[0], t[1], t[2], w, h, o);
}

template <ck::Kernel K>
void check_case(const ckt::RasterCase& c) {
  const CaseChecker check(kHarness, K::name, [&] { return ckt::text_of(c); });
  check.expect(ckt::check_coverage<K>(c), "fill == exact coverage");
  check.expect(ckt::check_even_odd_xor<K>(c), "even-odd additive mod 2");
  for (const auto& r : c.rings) {
    if (r.size() < 3) continue;
    const ckt::RRing tri(r.begin(), r.begin() + 3);
    const auto exact = ckt::to_kernel<K>({tri}, 8).exact;
    const auto want =
        ck::oracle::exact_coverage(exact, c.width, c.height, ck::raster::FillRule::nonzero, c.tie);
    ck::raster::TriangleOptions o;
    o.tie = c.tie;
    const auto got = triangle_mask<K>(tri, c.width, c.height, o);
    check.expect_true(got == want, "triangle == exact coverage", [&] {
      return "triangle " + ckt::text_of(tri) + "\n  got\n" + ckt::picture(got, c.width, c.height) +
             "  oracle\n" + ckt::picture(want, c.width, c.height);
    });
    if constexpr (std::is_same_v<K, ck::FixedKernel>) {
      for (auto trav : {ck::raster::Traversal::tiled, ck::raster::Traversal::scanline,
                        ck::raster::Traversal::rows})
        for (auto ar : {ck::raster::EdgeArithmetic::automatic, ck::raster::EdgeArithmetic::int64}) {
          o.traversal = trav;
          o.arithmetic = ar;
          check.expect_true(triangle_mask<K>(tri, c.width, c.height, o) == got,
                            "fixed triangle: traversals and arithmetic paths agree",
                            [&] { return "triangle " + ckt::text_of(tri); });
        }
    }
  }
}

template <ck::Kernel K>
void check_mesh(const ckt::RasterMesh& m) {
  const CaseChecker check(kHarness, K::name, [&] {
    std::string s = std::to_string(m.width) + "x" + std::to_string(m.height) + " " +
                    std::string(ck::raster::to_string(m.tie)) + " pieces";
    for (const auto& p : m.pieces) s += " " + ckt::text_of(p);
    return s;
  });
  ck::raster::FillOptions fo;
  fo.tie = m.tie;
  auto fill = [&](const ckt::RRing& r) {
    return ck::raster::coverage<K>(ckt::to_kernel<K>({r}, 8).rings, m.width, m.height, fo);
  };
  check.expect(ckt::check_watertight(m, fill, "fill"), "fill is watertight");
  ck::raster::TriangleOptions to;
  to.tie = m.tie;
  auto tri = [&](const ckt::RRing& r) {
    // The outline (any ring) by the fill; pieces (triangles) by the triangle rasterizer.
    if (r.size() != 3) return fill(r);
    return triangle_mask<K>(r, m.width, m.height, to);
  };
  check.expect(ckt::check_watertight(m, tri, "triangles"), "triangles are watertight");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 512) return 0;
  const int kind = data[0] % 3;
  ckt::ByteReader bytes(data + 1, size - 1);
  if (kind == 2) {
    const auto m = ckt::decode_raster_mesh(bytes);
    ck::fuzz::for_each_kernel([&]<ck::Kernel K>() { check_mesh<K>(m); });
  } else {
    const auto c = ckt::decode_raster_case(bytes, kind == 1);
    ck::fuzz::for_each_kernel([&]<ck::Kernel K>() { check_case<K>(c); });
  }
  return 0;
}
