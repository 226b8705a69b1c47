// The C API (include/clipkit/clipkit.h) over the C++ templates: flat arrays
// in, kernel geometry through the kernels' own conversions, the C++ calls,
// flat malloc'd arrays out. Every entry point catches everything: nothing
// but a ck_status leaves this file.
#include "clipkit/clipkit.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "clipkit/clip/boolean.hpp"
#include "clipkit/clip/line_clip.hpp"
#include "clipkit/clip/polygon_clip.hpp"
#include "clipkit/core/error.hpp"
#include "clipkit/core/kernel.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/core/rational.hpp"
#include "clipkit/raster/fill.hpp"
#include "clipkit/tess/triangulate.hpp"

namespace {

using namespace clipkit;

void set_message(ck_error* err, const std::string& m) {
  if (err == nullptr) return;
  const std::size_t n = std::min(m.size(), sizeof err->message - 1);
  std::memcpy(err->message, m.data(), n);
  err->message[n] = '\0';
}

// Runs f, mapping every exception to a status and a message.
template <class F>
ck_status guarded(ck_error* err, F&& f) noexcept {
  try {
    f();
    set_message(err, "");
    return CK_OK;
  } catch (const LimitExceeded& e) {
    set_message(err, e.what());
    return CK_LIMIT_EXCEEDED;
  } catch (const InvalidInput& e) {
    set_message(err, e.what());
    return CK_INVALID_INPUT;
  } catch (const std::bad_alloc&) {
    set_message(err, "memory: out of memory");
    return CK_OUT_OF_MEMORY;
  } catch (const std::exception& e) {
    set_message(err, std::string("internal error: ") + e.what());
    return CK_INTERNAL_ERROR;
  } catch (...) {
    set_message(err, "internal error: unknown exception");
    return CK_INTERNAL_ERROR;
  }
}

struct Config {
  int kernel = CK_KERNEL_FLOAT;
  int frac_bits = 8;
  int text = CK_TEXT_NONE;
};

Config read_config(const ck_config* c) {
  Config r;
  if (c == nullptr) return r;
  if (c->kernel != CK_KERNEL_FLOAT && c->kernel != CK_KERNEL_FIXED && c->kernel != CK_KERNEL_EXACT)
    throw InvalidInput("config: kernel " + std::to_string(c->kernel) +
                       " is not CK_KERNEL_FLOAT, CK_KERNEL_FIXED or CK_KERNEL_EXACT");
  if (c->text != CK_TEXT_NONE && c->text != CK_TEXT_RATIONAL && c->text != CK_TEXT_DECIMAL)
    throw InvalidInput("config: text " + std::to_string(c->text) +
                       " is not CK_TEXT_NONE, CK_TEXT_RATIONAL or CK_TEXT_DECIMAL");
  r.kernel = c->kernel;
  r.text = c->text;
  r.frac_bits = c->frac_bits;
  if (r.kernel == CK_KERNEL_FIXED && (r.frac_bits < 0 || r.frac_bits > FixedKernel::kMaxFracBits))
    throw InvalidInput("config: frac_bits " + std::to_string(r.frac_bits) + " outside [0, " +
                       std::to_string(FixedKernel::kMaxFracBits) + "]");
  if (r.kernel != CK_KERNEL_FIXED) r.frac_bits = 0;
  return r;
}

// The C enumerations are the C++ ones in order: a table lookup after a range check.
FillRule read_fill(int f, const char* what) {
  constexpr FillRule kRules[] = {FillRule::even_odd, FillRule::nonzero, FillRule::positive,
                                 FillRule::negative, FillRule::abs_geq_two};
  if (f < CK_FILL_EVEN_ODD || f > CK_FILL_ABS_GEQ_TWO)
    throw InvalidInput(std::string(what) + ": fill rule " + std::to_string(f) +
                       " is not one of CK_FILL_EVEN_ODD .. CK_FILL_ABS_GEQ_TWO");
  return kRules[f];
}

template <Kernel K>
typename K::FT coord(double v, const Config& c, std::string_view where) {
  return K::from_double(v, c.frac_bits, where);
}

// The polygons of `in` in kernel K: per polygon its rings (outer first).
template <Kernel K>
std::vector<std::vector<Ring<typename K::FT>>> read_polygons(const ck_polygons* in, const Config& c,
                                                             const char* name) {
  const std::string who(name);
  if (in == nullptr) throw InvalidInput(who + " is NULL");
  if (in->num_points > 0 && in->xy == nullptr)
    throw InvalidInput(who + ": xy is NULL with " + std::to_string(in->num_points) + " points");
  if (in->ring_offsets == nullptr)
    throw InvalidInput(who + ": ring_offsets is NULL (it needs num_rings + 1 entries)");
  const std::size_t nr = in->num_rings;
  if (in->ring_offsets[0] != 0)
    throw InvalidInput(who + ": ring_offsets[0] = " + std::to_string(in->ring_offsets[0]) +
                       " (must be 0)");
  for (std::size_t r = 0; r < nr; ++r)
    if (in->ring_offsets[r + 1] < in->ring_offsets[r])
      throw InvalidInput(who + ": ring_offsets[" + std::to_string(r + 1) + "] = " +
                         std::to_string(in->ring_offsets[r + 1]) + " is below ring_offsets[" +
                         std::to_string(r) + "] = " + std::to_string(in->ring_offsets[r]));
  if (in->ring_offsets[nr] != in->num_points)
    throw InvalidInput(who + ": ring_offsets[num_rings] = " + std::to_string(in->ring_offsets[nr]) +
                       " is not num_points = " + std::to_string(in->num_points));
  std::vector<std::size_t> poly;  // ring ranges of the polygons
  if (in->polygon_offsets == nullptr) {
    for (std::size_t r = 0; r <= nr; ++r) poly.push_back(r);
  } else {
    const std::size_t np = in->num_polygons;
    if (in->polygon_offsets[0] != 0)
      throw InvalidInput(who + ": polygon_offsets[0] = " + std::to_string(in->polygon_offsets[0]) +
                         " (must be 0)");
    for (std::size_t p = 0; p < np; ++p)
      if (in->polygon_offsets[p + 1] <= in->polygon_offsets[p])
        throw InvalidInput(who + ": polygon " + std::to_string(p) +
                           " has no rings (polygon_offsets must increase)");
    if (in->polygon_offsets[np] != nr)
      throw InvalidInput(
          who + ": polygon_offsets[num_polygons] = " + std::to_string(in->polygon_offsets[np]) +
          " is not num_rings = " + std::to_string(nr));
    poly.assign(in->polygon_offsets, in->polygon_offsets + np + 1);
  }
  std::vector<std::vector<Ring<typename K::FT>>> out(poly.size() - 1);
  for (std::size_t p = 0; p + 1 < poly.size(); ++p) {
    for (std::size_t r = poly[p]; r < poly[p + 1]; ++r) {
      Ring<typename K::FT> ring;
      const std::size_t b = in->ring_offsets[r], e = in->ring_offsets[r + 1];
      ring.reserve(e - b);
      for (std::size_t i = b; i < e; ++i) {
        // The message names the point only when there is an error (no
        // string per point on the way).
        typename K::FT v[2];
        for (int k = 0; k < 2; ++k) {
          try {
            v[k] = coord<K>(in->xy[2 * i + static_cast<std::size_t>(k)], c, {});
          } catch (const InvalidInput& ex) {
            throw InvalidInput(who + " point " + std::to_string(i) + (k ? " y: " : " x: ") +
                               ex.what());
          }
        }
        ring.push_back({v[0], v[1]});
      }
      if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();  // closed as in WKT
      out[p].push_back(std::move(ring));
    }
  }
  return out;
}

template <Kernel K>
std::vector<Ring<typename K::FT>> all_rings(std::vector<std::vector<Ring<typename K::FT>>> polys) {
  std::vector<Ring<typename K::FT>> rings;
  for (auto& p : polys)
    for (auto& r : p) rings.push_back(std::move(r));
  return rings;
}

template <Kernel K>
Box2<typename K::FT> read_window(const double w[4], const Config& c) {
  if (w == nullptr) throw InvalidInput("window is NULL");
  return {coord<K>(w[0], c, "window xmin"), coord<K>(w[1], c, "window ymin"),
          coord<K>(w[2], c, "window xmax"), coord<K>(w[3], c, "window ymax")};
}

// Output, built in C++ containers first and moved into malloc'd arrays at
// the end, so that a failure leaves the caller's geometry empty.
template <class T>
T* c_array(const std::vector<T>& v) {
  if (v.empty()) return nullptr;
  T* p = static_cast<T*>(std::malloc(v.size() * sizeof(T)));
  if (p == nullptr) throw std::bad_alloc();
  std::memcpy(p, v.data(), v.size() * sizeof(T));
  return p;
}

template <Kernel K>
struct Builder {
  using FT = typename K::FT;
  explicit Builder(const Config& config) : c(config) {}
  Config c;
  std::vector<double> xy;
  std::vector<std::int64_t> grid;
  std::vector<std::string> text;
  std::vector<std::size_t> rings{0}, polys{0};
  std::vector<std::uint32_t> tris;

  void point(const Point2<FT>& p) {
    for (const FT* v : {&p.x, &p.y}) {
      xy.push_back(K::to_double(*v, c.frac_bits));
      if constexpr (std::is_integral_v<FT>) grid.push_back(*v);  // grid units
      if (c.text == CK_TEXT_RATIONAL)
        text.push_back(clipkit::to_string(K::to_rational(*v, c.frac_bits)));
      if (c.text == CK_TEXT_DECIMAL)
        text.push_back(to_decimal_string(K::to_rational(*v, c.frac_bits)));
    }
  }
  void ring(const Ring<FT>& r) {
    for (const auto& p : r) point(p);
    rings.push_back(xy.size() / 2);
  }
  void polygon(const Polygon<FT>& p) {
    for (std::size_t i = 0; i < p.num_rings(); ++i) ring(p.ring(i));
    polys.push_back(rings.size() - 1);
  }

  void emit(ck_geometry* out) {
    ck_geometry g{};
    try {
      g.num_points = xy.size() / 2;
      g.xy = c_array(xy);
      g.grid = c_array(grid);
      if (!text.empty()) {
        g.text = static_cast<char**>(std::calloc(text.size(), sizeof(char*)));
        if (g.text == nullptr) throw std::bad_alloc();
        for (std::size_t i = 0; i < text.size(); ++i) {
          g.text[i] = static_cast<char*>(std::malloc(text[i].size() + 1));
          if (g.text[i] == nullptr) throw std::bad_alloc();
          std::memcpy(g.text[i], text[i].c_str(), text[i].size() + 1);
        }
      }
      g.num_rings = rings.size() - 1;
      g.ring_offsets = c_array(rings);
      g.num_polygons = polys.size() - 1;
      g.polygon_offsets = c_array(polys);
      g.num_triangles = tris.size() / 3;
      g.triangles = c_array(tris);
      g.frac_bits = c.frac_bits;
    } catch (...) {
      ck_geometry_free(&g);
      throw;
    }
    *out = g;
  }
};

void require_out(const ck_geometry* out) {
  if (out == nullptr) throw InvalidInput("out is NULL");
}

// ---- the operations, per kernel ----

template <Kernel K>
void clip_segments(const Config& c, const double* seg, std::size_t n, const double window[4],
                   double* out, std::uint8_t* status) {
  if (n > 0 && (seg == nullptr || out == nullptr || status == nullptr))
    throw InvalidInput("ck_clip_segments: seg, out and status must not be NULL");
  const Box2<typename K::FT> w = read_window<K>(window, c);
  validate_window<K>(w);
  std::vector<LineClipResult<K>> res(n);
  for (std::size_t i = 0; i < n; ++i) {
    // The location is spelled out only for a bad value (no string per segment).
    typename K::FT v[4];
    for (std::size_t k = 0; k < 4; ++k) {
      try {
        v[k] = coord<K>(seg[4 * i + k], c, {});
      } catch (const InvalidInput& ex) {
        static constexpr const char* kNames[4] = {" x0: ", " y0: ", " x1: ", " y1: "};
        throw InvalidInput("segment " + std::to_string(i) + kNames[k] + ex.what());
      }
    }
    const Segment2<typename K::FT> s{{v[0], v[1]}, {v[2], v[3]}};
    res[i] = clip<typename K::FT, K>(s, w);
  }
  // Only now the caller's buffers (out may alias seg).
  for (std::size_t i = 0; i < n; ++i) {
    status[i] = static_cast<std::uint8_t>(res[i].status == ClipStatus::rejected   ? 0
                                          : res[i].status == ClipStatus::accepted ? 1
                                                                                  : 2);
    const auto& s = res[i].segment;
    const double v[4] = {K::to_double(s.a.x, c.frac_bits), K::to_double(s.a.y, c.frac_bits),
                         K::to_double(s.b.x, c.frac_bits), K::to_double(s.b.y, c.frac_bits)};
    for (int k = 0; k < 4; ++k) out[4 * i + k] = res[i].status == ClipStatus::rejected ? 0 : v[k];
  }
}

template <Kernel K>
void clip_polygons(const Config& c, const ck_polygons* in, const double window[4],
                   ck_geometry* out) {
  require_out(out);
  auto polys = read_polygons<K>(in, c, "in");
  const Box2<typename K::FT> w = read_window<K>(window, c);
  MultiPolygon<typename K::FT> mp;
  for (auto& rings : polys) {
    Ring<typename K::FT> outer = std::move(rings.front());
    rings.erase(rings.begin());
    mp.emplace_back(std::move(outer), std::move(rings));
  }
  Builder<K> b(c);
  for (const auto& piece : clip<typename K::FT, K>(mp, w)) b.polygon(piece);
  b.emit(out);
}

template <Kernel K>
void boolean(const Config& c, int op, const ck_polygons* a, int fa, const ck_polygons* bb, int fb,
             ck_geometry* out) {
  require_out(out);
  constexpr BooleanOp kOps[] = {BooleanOp::intersection, BooleanOp::union_, BooleanOp::difference,
                                BooleanOp::xor_};
  if (op < CK_OP_INTERSECTION || op > CK_OP_XOR)
    throw InvalidInput("op " + std::to_string(op) +
                       " is not one of CK_OP_INTERSECTION .. CK_OP_XOR");
  const BooleanOp o = kOps[op];
  BooleanOptions opts;
  opts.fill = read_fill(fa, "fill_a");
  opts.clip_fill = read_fill(fb, "fill_b");
  const auto ra = all_rings<K>(read_polygons<K>(a, c, "a"));
  const auto rb = all_rings<K>(read_polygons<K>(bb, c, "b"));
  const auto res = boolean_op<K>(o, std::span<const Ring<typename K::FT>>(ra),
                                 std::span<const Ring<typename K::FT>>(rb), opts);
  Builder<K> b(c);
  for (const auto& p : res.polygons) b.polygon(p);
  b.emit(out);
}

template <Kernel K>
void triangulate_rings(const Config& c, const ck_polygons* in, int fill, ck_geometry* out) {
  require_out(out);
  tess::TessOptions opts;
  opts.fill = read_fill(fill, "fill");
  const auto rings = all_rings<K>(read_polygons<K>(in, c, "in"));
  const auto t = tess::triangulate<K>(std::span<const Ring<typename K::FT>>(rings), opts);
  Builder<K> b(c);
  for (const auto& p : t.vertices) b.point(p);
  for (const auto& tr : t.triangles)
    for (const auto v : tr) b.tris.push_back(static_cast<std::uint32_t>(v));
  b.emit(out);
}

template <Kernel K>
void scan_convert_rings(const Config& c, const ck_polygons* in, int fill, int width, int height,
                        std::uint8_t* mask) {
  raster::FillOptions fo;
  fo.fill = read_fill(fill, "fill");
  fo.subpixel_bits = c.kernel == CK_KERNEL_FIXED ? c.frac_bits : 8;
  if (mask == nullptr) throw InvalidInput("mask is NULL");
  const auto rings = all_rings<K>(read_polygons<K>(in, c, "in"));
  // scan_convert checks the size (1 .. 65536 each) before the mask is touched.
  const auto spans =
      raster::scan_convert<K>(std::span<const Ring<typename K::FT>>(rings), width, height, fo);
  std::memset(mask, 0, static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (const auto& s : spans)
    std::memset(mask + static_cast<std::size_t>(s.y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(s.x0),
                1, static_cast<std::size_t>(s.x1 - s.x0));
}

// Calls f.template operator()<K>() for the configured kernel.
template <class F>
void by_kernel(const Config& c, F&& f) {
  switch (c.kernel) {
    case CK_KERNEL_FLOAT:
      f.template operator()<FloatKernel>();
      return;
    case CK_KERNEL_FIXED:
      f.template operator()<FixedKernel>();
      return;
    case CK_KERNEL_EXACT:
      f.template operator()<ExactKernel>();
      return;
  }
}

}  // namespace

extern "C" {

const char* ck_version(void) {
  return CLIPKIT_VERSION_STRING;
}

int ck_abi_version(void) {
  return CLIPKIT_C_ABI_VERSION;
}

ck_config ck_config_default(void) {
  return ck_config{CK_KERNEL_FLOAT, 8, CK_TEXT_NONE};
}

void ck_geometry_free(ck_geometry* g) {
  if (g == nullptr) return;
  if (g->text != nullptr) {
    for (std::size_t i = 0; i < 2 * g->num_points; ++i) std::free(g->text[i]);
    std::free(g->text);
  }
  std::free(g->xy);
  std::free(g->grid);
  std::free(g->ring_offsets);
  std::free(g->polygon_offsets);
  std::free(g->triangles);
  *g = ck_geometry{};
}

ck_status ck_clip_segments(const ck_config* config, const double* seg, size_t n,
                           const double window[4], double* out, uint8_t* status, ck_error* err) {
  return guarded(err, [&] {
    const Config c = read_config(config);
    by_kernel(c, [&]<Kernel K>() { clip_segments<K>(c, seg, n, window, out, status); });
  });
}

ck_status ck_clip_polygons(const ck_config* config, const ck_polygons* in, const double window[4],
                           ck_geometry* out, ck_error* err) {
  return guarded(err, [&] {
    const Config c = read_config(config);
    by_kernel(c, [&]<Kernel K>() { clip_polygons<K>(c, in, window, out); });
  });
}

ck_status ck_boolean(const ck_config* config, int op, const ck_polygons* a, int fill_a,
                     const ck_polygons* b, int fill_b, ck_geometry* out, ck_error* err) {
  return guarded(err, [&] {
    const Config c = read_config(config);
    by_kernel(c, [&]<Kernel K>() { boolean<K>(c, op, a, fill_a, b, fill_b, out); });
  });
}

ck_status ck_triangulate(const ck_config* config, const ck_polygons* in, int fill, ck_geometry* out,
                         ck_error* err) {
  return guarded(err, [&] {
    const Config c = read_config(config);
    by_kernel(c, [&]<Kernel K>() { triangulate_rings<K>(c, in, fill, out); });
  });
}

ck_status ck_scan_convert(const ck_config* config, const ck_polygons* in, int fill, int width,
                          int height, uint8_t* mask, ck_error* err) {
  return guarded(err, [&] {
    const Config c = read_config(config);
    by_kernel(c, [&]<Kernel K>() { scan_convert_rings<K>(c, in, fill, width, height, mask); });
  });
}

}  // extern "C"
