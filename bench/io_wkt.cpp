// Workload io/wkt (issue 18): reading and writing WKT, the CLI's and the
// Python module's text path, against GEOS's WKTReader / WKTWriter. The text:
// the first 100 polygons of polygon_clip_rect's stars (1,000 vertices each,
// raw doubles; workloads.hpp), each one POLYGON line written with shortest
// round-trip numbers (clipkit's writer; 2.2 MB in all).
//
//   io/wkt_read/clipkit        io::parse_wkt: exact rationals (what the CLI reads
//                              for the fixed and exact kernels)
//   io/wkt_read/clipkit_float  io::parse_wkt_float: doubles, equal to the exact
//                              reading converted (what the CLI and the Python
//                              module read for the float kernel)
//   io/wkt_read/geos           GEOSWKTReader_read_r: doubles
//   io/wkt_write/clipkit       io::format_wkt(GeometryD): shortest round-trip doubles
//   io/wkt_write/geos          GEOSWKTWriter_write_r, trimmed, precision 17
//
// bytes_per_second is the text's size; items = polygons. Checked once before
// timing: each reader returns 100 polygons of 1,001 points.
#include <benchmark/benchmark.h>
#include <geos_c.h>

#include <cstdarg>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "clipkit/io/wkt.hpp"
#include "workloads.hpp"

namespace clipkit_bench {
namespace {

constexpr std::size_t kPolygons = 100;

struct Text {
  std::vector<std::string> lines;
  std::vector<clipkit::io::GeometryD> geoms;
  std::size_t bytes = 0;
};

const Text& text() {
  static const Text t = [] {
    Text r;
    const auto& stars = star_polygons();
    for (std::size_t i = 0; i < kPolygons; ++i) {
      std::vector<clipkit::Point2<double>> ring(stars[i].begin(), stars[i].end());
      ring.push_back(ring.front());
      r.geoms.push_back(clipkit::io::make_polygon<double>({ring}));
      r.lines.push_back(clipkit::io::format_wkt(r.geoms.back()));
      r.bytes += r.lines.back().size();
    }
    return r;
  }();
  return t;
}

void geos_message(const char*, void*) {}

void read_clipkit(benchmark::State& st) {
  const Text& t = text();
  for (const auto& l : t.lines)
    if (clipkit::io::parse_wkt(l).polygons.at(0).rings.at(0).size() != 1001) {
      st.SkipWithError("clipkit read a different polygon");
      return;
    }
  for (auto _ : st)
    for (const auto& l : t.lines) {
      auto g = clipkit::io::parse_wkt(l);
      benchmark::DoNotOptimize(g.polygons.data());
    }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * kPolygons));
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * t.bytes));
}

void read_clipkit_float(benchmark::State& st) {
  const Text& t = text();
  for (const auto& l : t.lines) {
    const auto g = clipkit::io::parse_wkt_float(l);
    if (!g || g->polygons.at(0).rings.at(0).size() != 1001) {
      st.SkipWithError("clipkit's float reader gave up or read a different polygon");
      return;
    }
  }
  for (auto _ : st)
    for (const auto& l : t.lines) {
      auto g = clipkit::io::parse_wkt_float(l);
      benchmark::DoNotOptimize(g->polygons.data());
    }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * kPolygons));
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * t.bytes));
}

void write_clipkit(benchmark::State& st) {
  const Text& t = text();
  for (auto _ : st)
    for (const auto& g : t.geoms) {
      auto s = clipkit::io::format_wkt(g);
      benchmark::DoNotOptimize(s.data());
    }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * kPolygons));
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * t.bytes));
}

struct Geos {
  GEOSContextHandle_t ctx = GEOS_init_r();
  GEOSWKTReader* reader = nullptr;
  GEOSWKTWriter* writer = nullptr;
  Geos() {
    GEOSContext_setErrorMessageHandler_r(ctx, geos_message, nullptr);
    reader = GEOSWKTReader_create_r(ctx);
    writer = GEOSWKTWriter_create_r(ctx);
    GEOSWKTWriter_setTrim_r(ctx, writer, 1);
    GEOSWKTWriter_setRoundingPrecision_r(ctx, writer, 17);
  }
  ~Geos() {
    GEOSWKTReader_destroy_r(ctx, reader);
    GEOSWKTWriter_destroy_r(ctx, writer);
    GEOS_finish_r(ctx);
  }
};

void read_geos(benchmark::State& st) {
  const Text& t = text();
  Geos g;
  for (const auto& l : t.lines) {
    GEOSGeometry* r = GEOSWKTReader_read_r(g.ctx, g.reader, l.c_str());
    const int n = r ? GEOSGetNumCoordinates_r(g.ctx, r) : -1;
    if (r) GEOSGeom_destroy_r(g.ctx, r);
    if (n != 1001) {
      st.SkipWithError("GEOS read a different polygon");
      return;
    }
  }
  for (auto _ : st)
    for (const auto& l : t.lines) {
      GEOSGeometry* r = GEOSWKTReader_read_r(g.ctx, g.reader, l.c_str());
      benchmark::DoNotOptimize(r);
      GEOSGeom_destroy_r(g.ctx, r);
    }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * kPolygons));
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * t.bytes));
}

void write_geos(benchmark::State& st) {
  const Text& t = text();
  Geos g;
  std::vector<GEOSGeometry*> geoms;
  for (const auto& l : t.lines) geoms.push_back(GEOSWKTReader_read_r(g.ctx, g.reader, l.c_str()));
  for (auto _ : st)
    for (GEOSGeometry* geom : geoms) {
      char* s = GEOSWKTWriter_write_r(g.ctx, g.writer, geom);
      benchmark::DoNotOptimize(s);
      GEOSFree_r(g.ctx, s);
    }
  for (GEOSGeometry* geom : geoms) GEOSGeom_destroy_r(g.ctx, geom);
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * kPolygons));
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * t.bytes));
}

[[maybe_unused]] const bool registered = [] {
  benchmark::RegisterBenchmark("io/wkt_read/clipkit", read_clipkit)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("io/wkt_read/clipkit_float", read_clipkit_float)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("io/wkt_read/geos", read_geos)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("io/wkt_write/clipkit", write_clipkit)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("io/wkt_write/geos", write_geos)->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace clipkit_bench
