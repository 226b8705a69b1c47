// The Clipper1 and GEOS anchors of polygon_clip_rect (see polygon_anchors.hpp).
#include "polygon_anchors.hpp"

#include <geos_c.h>

#include <clipper.hpp>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace clipkit_bench {
namespace {

// ---- Clipper1 ----

class Clipper1Anchor final : public PolygonAnchor {
 public:
  Clipper1Anchor(std::span<const StarPolygon> polygons,
                 std::span<const clipkit::Point2<double>> window, int scale_bits)
      : scale_(std::ldexp(1.0, scale_bits)) {
    auto to_int = [this](double v) {
      return static_cast<ClipperLib::cInt>(std::nearbyint(v * scale_));
    };
    paths_.reserve(polygons.size());
    for (const auto& poly : polygons) {
      ClipperLib::Path path;
      path.reserve(poly.size());
      for (const auto& p : poly) path.emplace_back(to_int(p.x), to_int(p.y));
      paths_.push_back(std::move(path));
    }
    for (const auto& p : window) window_.emplace_back(to_int(p.x), to_int(p.y));
  }

  Totals run(std::size_t n) const override {
    Totals t;
    for (std::size_t i = 0; i < n; ++i) {
      ClipperLib::Paths solution;
      clip(i, solution);
      t.nonempty += solution.size();
      for (const auto& path : solution) t.checksum += static_cast<double>(path.size());
    }
    return t;
  }

  double area(std::size_t n) const override {
    double a = 0;
    for (std::size_t i = 0; i < n; ++i) {
      ClipperLib::Paths solution;
      clip(i, solution);
      for (const auto& path : solution) a += ClipperLib::Area(path);  // holes are negative
    }
    return a / (scale_ * scale_);
  }

  std::size_t size() const override { return paths_.size(); }

 private:
  void clip(std::size_t i, ClipperLib::Paths& solution) const {
    clipper_.Clear();
    clipper_.AddPath(paths_[i], ClipperLib::ptSubject, true);
    clipper_.AddPath(window_, ClipperLib::ptClip, true);
    if (!clipper_.Execute(ClipperLib::ctIntersection, solution, ClipperLib::pftEvenOdd,
                          ClipperLib::pftEvenOdd))
      throw std::runtime_error("Clipper1: Execute failed on polygon " + std::to_string(i));
  }

  double scale_;
  std::vector<ClipperLib::Path> paths_;
  ClipperLib::Path window_;
  mutable ClipperLib::Clipper clipper_;  // reused: Clear() between polygons
};

// ---- GEOS ----

void geos_message(const char* message, void* userdata) {
  *static_cast<std::string*>(userdata) = message;
}

class GeosAnchor final : public PolygonAnchor {
 public:
  // op clip_by_rect takes the box; intersection the window ring.
  GeosAnchor(std::span<const StarPolygon> polygons, const clipkit::Box2<double>& w,
             std::span<const clipkit::Point2<double>> window, GeosOp op)
      : op_(op), window_(w), ctx_(GEOS_init_r()) {
    if (ctx_ == nullptr) throw std::runtime_error("GEOS_init_r failed");
    GEOSContext_setErrorMessageHandler_r(ctx_, geos_message, &error_);
    GEOSContext_setNoticeMessageHandler_r(ctx_, geos_message, &notice_);
    geoms_.reserve(polygons.size());
    std::vector<double> xy;
    for (const auto& poly : polygons) {
      xy.clear();
      for (const auto& p : poly) {
        xy.push_back(p.x);
        xy.push_back(p.y);
      }
      xy.push_back(poly.front().x);  // GEOS rings are closed
      xy.push_back(poly.front().y);
      geoms_.push_back(polygon_from(xy));
    }
    xy.clear();
    for (const auto& p : window) {
      xy.push_back(p.x);
      xy.push_back(p.y);
    }
    xy.push_back(window.front().x);
    xy.push_back(window.front().y);
    window_geom_ = polygon_from(xy);
  }

  ~GeosAnchor() override {
    for (GEOSGeometry* g : geoms_) GEOSGeom_destroy_r(ctx_, g);
    if (window_geom_ != nullptr) GEOSGeom_destroy_r(ctx_, window_geom_);
    GEOS_finish_r(ctx_);
  }
  GeosAnchor(const GeosAnchor&) = delete;
  GeosAnchor& operator=(const GeosAnchor&) = delete;

  Totals run(std::size_t n) const override {
    Totals t;
    for (std::size_t i = 0; i < n; ++i) {
      GEOSGeometry* r = clip(i);
      // An empty result is an empty collection (GEOSClipByRect) or an empty
      // polygon (GEOSIntersection), which counts as 1 geometry: not a piece.
      const char empty = GEOSisEmpty_r(ctx_, r);
      const int parts = empty == 1 ? 0 : GEOSGetNumGeometries_r(ctx_, r);
      const int coords = GEOSGetNumCoordinates_r(ctx_, r);
      GEOSGeom_destroy_r(ctx_, r);
      if (empty == 2 || parts < 0 || coords < 0) fail("GEOSisEmpty_r/GEOSGetNum*", i);
      t.nonempty += static_cast<std::size_t>(parts);
      t.checksum += coords;
    }
    return t;
  }

  double area(std::size_t n) const override {
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      GEOSGeometry* r = clip(i);
      double a = 0;
      const int ok = GEOSArea_r(ctx_, r, &a);
      GEOSGeom_destroy_r(ctx_, r);
      if (ok == 0) fail("GEOSArea_r", i);
      total += a;
    }
    return total;
  }

  std::size_t size() const override { return geoms_.size(); }

 private:
  GEOSGeometry* polygon_from(const std::vector<double>& xy) {
    GEOSCoordSequence* seq =
        GEOSCoordSeq_copyFromBuffer_r(ctx_, xy.data(), xy.size() / 2, /*hasZ=*/0, /*hasM=*/0);
    if (seq == nullptr) fail("GEOSCoordSeq_copyFromBuffer_r", 0);
    GEOSGeometry* shell = GEOSGeom_createLinearRing_r(ctx_, seq);  // takes seq
    if (shell == nullptr) fail("GEOSGeom_createLinearRing_r", 0);
    GEOSGeometry* g = GEOSGeom_createPolygon_r(ctx_, shell, nullptr, 0);  // takes shell
    if (g == nullptr) fail("GEOSGeom_createPolygon_r", 0);
    return g;
  }

  GEOSGeometry* clip(std::size_t i) const {
    GEOSGeometry* r = op_ == GeosOp::clip_by_rect
                          ? GEOSClipByRect_r(ctx_, geoms_[i], window_.xmin, window_.ymin,
                                             window_.xmax, window_.ymax)
                          : GEOSIntersection_r(ctx_, geoms_[i], window_geom_);
    if (r == nullptr)
      fail(op_ == GeosOp::clip_by_rect ? "GEOSClipByRect_r" : "GEOSIntersection_r", i);
    return r;
  }

  [[noreturn]] void fail(const char* what, std::size_t i) const {
    throw std::runtime_error(std::string("GEOS: ") + what + " failed on polygon " +
                             std::to_string(i) + ": " + error_);
  }

  GeosOp op_;
  clipkit::Box2<double> window_;
  GEOSContextHandle_t ctx_;
  std::vector<GEOSGeometry*> geoms_;
  GEOSGeometry* window_geom_ = nullptr;
  std::string error_, notice_;
};

}  // namespace

std::unique_ptr<PolygonAnchor> make_clipper1_anchor(std::span<const StarPolygon> polygons,
                                                    const clipkit::Box2<double>& window,
                                                    int scale_bits) {
  return std::make_unique<Clipper1Anchor>(polygons, box_ring(window), scale_bits);
}

std::unique_ptr<PolygonAnchor> make_clipper1_anchor(std::span<const StarPolygon> polygons,
                                                    std::span<const clipkit::Point2<double>> window,
                                                    int scale_bits) {
  return std::make_unique<Clipper1Anchor>(polygons, window, scale_bits);
}

std::unique_ptr<PolygonAnchor> make_geos_anchor(std::span<const StarPolygon> polygons,
                                                const clipkit::Box2<double>& window, GeosOp op) {
  return std::make_unique<GeosAnchor>(polygons, window, box_ring(window), op);
}

std::unique_ptr<PolygonAnchor> make_geos_anchor(std::span<const StarPolygon> polygons,
                                                std::span<const clipkit::Point2<double>> window) {
  clipkit::Box2<double> extent{window.front().x, window.front().y, window.front().x,
                               window.front().y};
  return std::make_unique<GeosAnchor>(polygons, extent, window, GeosOp::intersection);
}

}  // namespace clipkit_bench
