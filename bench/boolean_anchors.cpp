// The Clipper1 and GEOS anchors of the boolean workloads (see
// boolean_anchors.hpp).
#include "boolean_anchors.hpp"

#include <geos_c.h>

#include <clipper.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace clipkit_bench {
namespace {

// ---- Clipper1 ----

ClipperLib::PolyFillType clipper_fill(clipkit::FillRule rule) {
  switch (rule) {
    case clipkit::FillRule::even_odd:
      return ClipperLib::pftEvenOdd;
    case clipkit::FillRule::nonzero:
      return ClipperLib::pftNonZero;
    case clipkit::FillRule::positive:
      return ClipperLib::pftPositive;
    case clipkit::FillRule::negative:
      return ClipperLib::pftNegative;
    case clipkit::FillRule::abs_geq_two:
      break;
  }
  throw std::invalid_argument("Clipper1: no such fill type (abs-geq-two)");
}

class Clipper1Anchor final : public BooleanAnchor {
 public:
  Clipper1Anchor(std::span<const BoolRing> subject, std::span<const BoolRing> clip,
                 clipkit::FillRule fill, int scale_bits)
      : fill_(clipper_fill(fill)), scale_bits_(scale_bits) {
    const double scale = std::ldexp(1.0, scale_bits);
    const auto convert = [scale](std::span<const BoolRing> rings) {
      ClipperLib::Paths paths;
      for (const auto& r : rings) {
        ClipperLib::Path path;
        path.reserve(r.size());
        for (const auto& p : r)
          path.emplace_back(static_cast<ClipperLib::cInt>(std::nearbyint(p.x * scale)),
                            static_cast<ClipperLib::cInt>(std::nearbyint(p.y * scale)));
        paths.push_back(std::move(path));
      }
      return paths;
    };
    subject_ = convert(subject);
    clip_ = convert(clip);
  }

  BoolCounts run() override {
    ClipperLib::Paths solution;
    execute(solution);
    return counts(solution);
  }

  Area area() override {
    ClipperLib::Paths solution;
    execute(solution);
    // Exact: twice the signed area of each path in int128 (|coordinates| <
    // 2^40, so each term is below 2^82 and a sum of up to 2^40 terms fits),
    // outer paths counter-clockwise, holes clockwise (ReverseSolution off).
    constexpr ClipperLib::cInt kMax = ClipperLib::cInt{1} << 40;
    clipkit::int128 twice = 0;
    for (const auto& path : solution) {
      for (std::size_t i = 0; i < path.size(); ++i) {
        const auto& a = path[i];
        const auto& b = path[(i + 1) % path.size()];
        if (std::llabs(a.X) >= kMax || std::llabs(a.Y) >= kMax)
          throw std::runtime_error("Clipper1 anchor: coordinates too large for the exact area");
        twice += clipkit::int128{a.X} * b.Y - clipkit::int128{a.Y} * b.X;
      }
    }
    Area a(clipkit::mpz_from_int128(twice), kAreaBits);  // exact: |twice| < 2^128
    mpf_div_2exp(a.get_mpf_t(), a.get_mpf_t(), static_cast<mp_bitcnt_t>(2 * scale_bits_ + 1));
    return a;
  }

  bool exact_area() const override { return true; }

 private:
  void execute(ClipperLib::Paths& solution) {
    clipper_.Clear();
    clipper_.AddPaths(subject_, ClipperLib::ptSubject, true);
    clipper_.AddPaths(clip_, ClipperLib::ptClip, true);
    if (!clipper_.Execute(ClipperLib::ctIntersection, solution, fill_, fill_))
      throw std::runtime_error("Clipper1: Execute failed");
  }

  // Clipper1's Paths output: outer boundaries have positive area, holes
  // negative.
  static BoolCounts counts(const ClipperLib::Paths& solution) {
    BoolCounts c;
    c.rings = solution.size();
    for (const auto& path : solution) {
      c.vertices += path.size();
      c.polygons += ClipperLib::Orientation(path) ? 1 : 0;
    }
    return c;
  }

  ClipperLib::PolyFillType fill_;
  int scale_bits_;
  ClipperLib::Paths subject_, clip_;
  ClipperLib::Clipper clipper_;  // reused: Clear() between calls
};

// ---- GEOS ----

void geos_message(const char* message, void* userdata) {
  *static_cast<std::string*>(userdata) = message;
}

class GeosAnchor final : public BooleanAnchor {
 public:
  GeosAnchor(const BoolRing& a, const BoolRing& b) : ctx_(GEOS_init_r()) {
    if (ctx_ == nullptr) throw std::runtime_error("GEOS_init_r failed");
    GEOSContext_setErrorMessageHandler_r(ctx_, geos_message, &error_);
    GEOSContext_setNoticeMessageHandler_r(ctx_, geos_message, &notice_);
    a_ = polygon_from(a);
    b_ = polygon_from(b);
  }
  ~GeosAnchor() override {
    if (a_ != nullptr) GEOSGeom_destroy_r(ctx_, a_);
    if (b_ != nullptr) GEOSGeom_destroy_r(ctx_, b_);
    GEOS_finish_r(ctx_);
  }
  GeosAnchor(const GeosAnchor&) = delete;
  GeosAnchor& operator=(const GeosAnchor&) = delete;

  BoolCounts run() override {
    GEOSGeometry* r = intersect();
    BoolCounts c;
    const char empty = GEOSisEmpty_r(ctx_, r);
    const int parts = empty == 1 ? 0 : GEOSGetNumGeometries_r(ctx_, r);
    const int coords = GEOSGetNumCoordinates_r(ctx_, r);
    bool ok = empty != 2 && parts >= 0 && coords >= 0;
    for (int i = 0; ok && i < parts; ++i) {
      const GEOSGeometry* p = GEOSGetGeometryN_r(ctx_, r, i);
      const int holes = p == nullptr ? -1 : GEOSGetNumInteriorRings_r(ctx_, p);
      ok = holes >= 0;
      c.rings += static_cast<std::size_t>(1 + holes);
    }
    GEOSGeom_destroy_r(ctx_, r);
    if (!ok) fail("counting the result");
    c.polygons = static_cast<std::size_t>(parts);
    c.vertices = static_cast<std::size_t>(coords) - c.rings;  // closed rings
    return c;
  }

  Area area() override {
    GEOSGeometry* r = intersect();
    double a = 0;
    const int ok = GEOSArea_r(ctx_, r, &a);
    GEOSGeom_destroy_r(ctx_, r);
    if (ok == 0) fail("GEOSArea_r");
    return Area(a, kAreaBits);
  }

  bool exact_area() const override { return false; }

 private:
  GEOSGeometry* polygon_from(const BoolRing& ring) {
    std::vector<double> xy;
    xy.reserve(2 * ring.size() + 2);
    for (const auto& p : ring) {
      xy.push_back(p.x);
      xy.push_back(p.y);
    }
    xy.push_back(ring.front().x);  // GEOS rings are closed
    xy.push_back(ring.front().y);
    GEOSCoordSequence* seq =
        GEOSCoordSeq_copyFromBuffer_r(ctx_, xy.data(), xy.size() / 2, /*hasZ=*/0, /*hasM=*/0);
    if (seq == nullptr) fail("GEOSCoordSeq_copyFromBuffer_r");
    GEOSGeometry* shell = GEOSGeom_createLinearRing_r(ctx_, seq);  // takes seq
    if (shell == nullptr) fail("GEOSGeom_createLinearRing_r");
    GEOSGeometry* g = GEOSGeom_createPolygon_r(ctx_, shell, nullptr, 0);  // takes shell
    if (g == nullptr) fail("GEOSGeom_createPolygon_r");
    return g;
  }

  GEOSGeometry* intersect() {
    GEOSGeometry* r = GEOSIntersection_r(ctx_, a_, b_);
    if (r == nullptr) fail("GEOSIntersection_r");
    return r;
  }

  [[noreturn]] void fail(const char* what) const {
    throw std::runtime_error(std::string("GEOS: ") + what + " failed: " + error_);
  }

  GEOSContextHandle_t ctx_;
  GEOSGeometry* a_ = nullptr;
  GEOSGeometry* b_ = nullptr;
  std::string error_, notice_;
};

}  // namespace

std::unique_ptr<BooleanAnchor> make_clipper1_boolean_anchor(std::span<const BoolRing> subject,
                                                            std::span<const BoolRing> clip,
                                                            clipkit::FillRule fill,
                                                            int scale_bits) {
  return std::make_unique<Clipper1Anchor>(subject, clip, fill, scale_bits);
}

std::unique_ptr<BooleanAnchor> make_geos_boolean_anchor(const BoolRing& a, const BoolRing& b) {
  return std::make_unique<GeosAnchor>(a, b);
}

std::string geos_version() {
  return GEOSversion();
}

}  // namespace clipkit_bench
