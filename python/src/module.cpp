// The Python module's native part, clipkit._clipkit (pybind11). The public
// interface is the pure-Python package python/clipkit/ over this; see
// docs/PYTHON.md. Inputs arrive here in one of three forms, which the
// package makes from whatever the user passed:
//   a str                      WKT (POLYGON, MULTIPOLYGON, GEOMETRYCOLLECTION of
//                              them), read exactly (decimals and p/q)
//   (xy, ring_offsets, polygon_offsets)  float64 (n, 2), int64 (r + 1), int64
//                              (p + 1) or None (one polygon per ring)
//   a Polygons object          a previous result, read exactly
// Each operation converts its inputs with the GIL held, releases it for the
// computation and the building of the result, and raises ValueError with
// clipkit's message on bad input (MemoryError when memory runs out).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "clipkit/clip/boolean.hpp"
#include "clipkit/clip/line_clip.hpp"
#include "clipkit/clip/polygon_clip.hpp"
#include "clipkit/clipkit.h"
#include "clipkit/core/error.hpp"
#include "clipkit/core/fill_rule.hpp"
#include "clipkit/core/kernel.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/core/rational.hpp"
#include "clipkit/io/wkt.hpp"
#include "clipkit/oracle/boolean_oracle.hpp"
#include "clipkit/oracle/line_oracle.hpp"
#include "clipkit/raster/fill.hpp"
#include "clipkit/tess/triangulate.hpp"

namespace py = pybind11;
using namespace clipkit;

namespace {

enum class KernelName { float_kernel, fixed_kernel, exact_kernel };

struct Config {
  KernelName kernel = KernelName::float_kernel;
  int frac_bits = 0;  // fixed kernel only
};

Config read_config(const std::string& kernel, int frac_bits) {
  Config c;
  if (kernel == "float") {
    c.kernel = KernelName::float_kernel;
  } else if (kernel == "fixed") {
    c.kernel = KernelName::fixed_kernel;
    if (frac_bits < 0 || frac_bits > FixedKernel::kMaxFracBits)
      throw InvalidInput("frac_bits " + std::to_string(frac_bits) + " outside [0, " +
                         std::to_string(FixedKernel::kMaxFracBits) + "]");
    c.frac_bits = frac_bits;
  } else if (kernel == "exact") {
    c.kernel = KernelName::exact_kernel;
  } else {
    throw InvalidInput("kernel '" + kernel.substr(0, 32) +
                       "' is not one of 'float', 'fixed', 'exact'");
  }
  return c;
}

const char* kernel_name(KernelName k) {
  return k == KernelName::float_kernel   ? "float"
         : k == KernelName::fixed_kernel ? "fixed"
                                         : "exact";
}

template <class F>
decltype(auto) by_kernel(const Config& c, F&& f) {
  switch (c.kernel) {
    case KernelName::fixed_kernel:
      return f.template operator()<FixedKernel>();
    case KernelName::exact_kernel:
      return f.template operator()<ExactKernel>();
    case KernelName::float_kernel:
      break;
  }
  return f.template operator()<FloatKernel>();
}

FillRule read_fill(const std::string& s, const char* what) {
  const auto f = parse_fill_rule(s);
  if (!f)
    throw InvalidInput(std::string(what) + ": fill rule '" + s.substr(0, 32) +
                       "' is not one of 'even-odd', 'nonzero', 'positive', 'negative', "
                       "'abs-geq-two'");
  return *f;
}

BooleanOp read_op(const std::string& s) {
  const auto o = parse_boolean_op(s);
  if (!o)
    throw InvalidInput("op '" + s.substr(0, 32) +
                       "' is not one of 'intersection', 'union', 'difference', 'xor'");
  return *o;
}

// ---- results: kernel-neutral, exact ----

// A polygon set (or a triangulation's points) as flat arrays, with each
// coordinate's exact value: the double itself (float kernel), grid units and
// frac_bits (fixed kernel) or a rational (exact kernel).
struct Polygons {
  KernelName kernel = KernelName::float_kernel;
  int frac_bits = 0;
  std::vector<double> xy;          // 2 per point, nearest doubles
  std::vector<std::int64_t> grid;  // fixed kernel: 2 per point
  std::vector<Rational> exact;     // exact kernel: 2 per point
  std::vector<std::int64_t> rings{0}, polys{0};
  std::vector<std::uint32_t> triangles;  // triangulations: 3 per triangle

  std::size_t num_points() const { return xy.size() / 2; }
  Rational value(std::size_t i) const {
    if (kernel == KernelName::exact_kernel) return exact[i];
    if (kernel == KernelName::fixed_kernel)
      return FixedKernel::to_rational(static_cast<std::int32_t>(grid[i]), frac_bits);
    return rational_from_double(xy[i]);
  }

  template <Kernel K>
  void point(const Point2<typename K::FT>& p) {
    for (const auto* v : {&p.x, &p.y}) {
      xy.push_back(K::to_double(*v, frac_bits));
      if constexpr (std::is_same_v<K, FixedKernel>) grid.push_back(*v);
      if constexpr (std::is_same_v<K, ExactKernel>) exact.push_back(*v);
    }
  }
  template <Kernel K>
  void ring(const Ring<typename K::FT>& r) {
    for (const auto& p : r) point<K>(p);
    rings.push_back(static_cast<std::int64_t>(num_points()));
  }
  template <Kernel K>
  void polygon(const Polygon<typename K::FT>& p) {
    for (std::size_t i = 0; i < p.num_rings(); ++i) ring<K>(p.ring(i));
    polys.push_back(static_cast<std::int64_t>(rings.size() - 1));
  }
};

template <Kernel K>
Polygons empty_result(const Config& c) {
  Polygons r;
  r.kernel = c.kernel;
  r.frac_bits = c.frac_bits;
  return r;
}

// ---- inputs ----

template <Kernel K>
using Rings = std::vector<Ring<typename K::FT>>;

// One polygon set as kernel geometry: per polygon its rings, outer first.
template <Kernel K>
using PolygonRings = std::vector<Rings<K>>;

// v converted for K; an error names the operand, point and axis.
template <Kernel K>
typename K::FT from_double(double v, int frac_bits, const char* name, std::size_t i, int axis) {
  try {
    return K::from_double(v, frac_bits);
  } catch (const InvalidInput& e) {
    throw InvalidInput(std::string(name) + ": point " + std::to_string(i) +
                       (axis ? " y: " : " x: ") + e.what());
  }
}
template <Kernel K>
typename K::FT from_rational(const Rational& v, int frac_bits, const std::string& where) {
  return K::from_rational(v, frac_bits, where);
}

template <Kernel K>
void close_ring(Ring<typename K::FT>& ring) {
  if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();  // closed as in WKT
}

std::vector<std::int64_t> int_array(const py::handle& h, const char* what) {
  auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a) throw InvalidInput(std::string(what) + ": expected a 1-d integer array");
  if (a.ndim() != 1) throw InvalidInput(std::string(what) + ": expected a 1-d integer array");
  return std::vector<std::int64_t>(a.data(), a.data() + a.shape(0));
}

// Offsets that start at 0, never decrease (strictly increase when `strict`)
// and end at `total`.
void check_offsets(const std::vector<std::int64_t>& off, std::int64_t total, const char* name,
                   const char* what, const char* of, bool strict) {
  const std::string w = std::string(name) + ": " + what;
  if (off.empty() || off.front() != 0) throw InvalidInput(w + " must start at 0");
  for (std::size_t i = 1; i < off.size(); ++i)
    if (off[i] < off[i - 1] || (strict && off[i] == off[i - 1]))
      throw InvalidInput(w + "[" + std::to_string(i) + "] = " + std::to_string(off[i]) +
                         (strict ? " does not increase" : " decreases"));
  if (off.back() != total)
    throw InvalidInput(w + " must end at the number of " + of + " (" + std::to_string(total) +
                       "), not " + std::to_string(off.back()));
}

// Geometry read in the Python thread (GIL held).
template <Kernel K>
PolygonRings<K> read_polygons(const py::handle& obj, const Config& c, const char* name) {
  using FT = typename K::FT;
  PolygonRings<K> out;
  if (py::isinstance<Polygons>(obj)) {
    const Polygons& g = obj.cast<const Polygons&>();
    const bool same = g.kernel == c.kernel && g.frac_bits == c.frac_bits;
    for (std::size_t p = 0; p + 1 < g.polys.size(); ++p) {
      out.emplace_back();
      for (auto r = g.polys[p]; r < g.polys[p + 1]; ++r) {
        Ring<FT> ring;
        for (auto i = g.rings[static_cast<std::size_t>(r)];
             i < g.rings[static_cast<std::size_t>(r) + 1]; ++i) {
          FT v[2];
          for (int k = 0; k < 2; ++k) {
            const auto j = 2 * static_cast<std::size_t>(i) + static_cast<std::size_t>(k);
            if constexpr (std::is_same_v<K, FloatKernel>) {
              if (g.kernel == KernelName::float_kernel) {
                v[k] = g.xy[j];
                continue;
              }
            } else if constexpr (std::is_same_v<K, FixedKernel>) {
              if (same) {
                v[k] = static_cast<std::int32_t>(g.grid[j]);
                continue;
              }
            } else {
              if (same) {
                v[k] = g.exact[j];
                continue;
              }
            }
            v[k] = from_rational<K>(g.value(j), c.frac_bits,
                                    std::string(name) + ": point " + std::to_string(i));
          }
          ring.push_back({v[0], v[1]});
        }
        out.back().push_back(std::move(ring));
      }
    }
    return out;
  }
  if (py::isinstance<py::str>(obj)) {
    const std::string text = obj.cast<std::string>();
    // Members read exactly, or by the float kernel's fast reading (doubles
    // already in its domain, io::parse_wkt_float); the location of a
    // conversion error is built only when there is one.
    auto add = [&](const auto& members) {
      for (const auto& m : members) {
        for (const auto& poly : m.geometry.polygons) {
          out.emplace_back();
          for (const auto& r : poly.rings) {
            Ring<FT> ring;
            ring.reserve(r.size());
            for (std::size_t i = 0; i < r.size(); ++i) {
              auto value = [&](const auto& v, const char* axis) -> FT {
                try {
                  if constexpr (std::is_same_v<std::decay_t<decltype(v)>, double>)
                    return K::from_double(v, c.frac_bits);
                  else
                    return K::from_rational(v, c.frac_bits);
                } catch (const InvalidInput& e) {
                  throw InvalidInput(std::string(name) + ": " + m.label + "point " +
                                     std::to_string(i) + axis + ": " + e.what());
                }
              };
              ring.push_back({value(r[i].x, " x"), value(r[i].y, " y")});
            }
            close_ring<K>(ring);
            out.back().push_back(std::move(ring));
          }
        }
      }
    };
    if (c.kernel == KernelName::float_kernel)
      if (const auto members = io::parse_wkt_members_float(text, io::MemberKinds::polygons)) {
        add(*members);
        return out;
      }
    add(io::parse_wkt_members(text, io::MemberKinds::polygons, name));
    return out;
  }
  if (!py::isinstance<py::tuple>(obj) || py::len(obj) != 3)
    throw InvalidInput(std::string(name) +
                       ": expected WKT text, a Polygons result or (xy, ring_offsets, "
                       "polygon_offsets)");
  const py::tuple t = obj.cast<py::tuple>();
  auto xy = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(t[0]);
  if (!xy || (!(xy.ndim() == 2 && xy.shape(1) == 2) && !(xy.ndim() == 1 && xy.shape(0) == 0)))
    throw InvalidInput(std::string(name) + ": xy must be an (n, 2) array of numbers");
  const auto n = static_cast<std::int64_t>(xy.ndim() == 2 ? xy.shape(0) : 0);
  const double* d = xy.data();
  const auto ro = int_array(t[1], (std::string(name) + ": ring_offsets").c_str());
  check_offsets(ro, n, name, "ring_offsets", "points", false);
  std::vector<std::int64_t> po;
  const auto nr = static_cast<std::int64_t>(ro.size() - 1);
  if (t[2].is_none()) {
    for (std::int64_t r = 0; r <= nr; ++r) po.push_back(r);
  } else {
    po = int_array(t[2], (std::string(name) + ": polygon_offsets").c_str());
    check_offsets(po, nr, name, "polygon_offsets", "rings", true);
  }
  for (std::size_t p = 0; p + 1 < po.size(); ++p) {
    out.emplace_back();
    for (auto r = po[p]; r < po[p + 1]; ++r) {
      Ring<FT> ring;
      const auto b = ro[static_cast<std::size_t>(r)], e = ro[static_cast<std::size_t>(r) + 1];
      ring.reserve(static_cast<std::size_t>(e - b));
      for (auto i = b; i < e; ++i) {
        const auto u = static_cast<std::size_t>(i);
        ring.push_back({from_double<K>(d[2 * u], c.frac_bits, name, u, 0),
                        from_double<K>(d[2 * u + 1], c.frac_bits, name, u, 1)});
      }
      close_ring<K>(ring);
      out.back().push_back(std::move(ring));
    }
  }
  return out;
}

template <Kernel K>
Rings<K> all_rings(PolygonRings<K> polys) {
  Rings<K> rings;
  for (auto& p : polys)
    for (auto& r : p) rings.push_back(std::move(r));
  return rings;
}

// ---- Python values of exact numbers ----

py::object py_int(const mpz_class& z) {
  const std::string s = z.get_str(16);
  PyObject* o = PyLong_FromString(s.c_str(), nullptr, 16);
  if (o == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::object>(o);
}

py::object fraction(const Rational& v) {
  static py::object cls = py::module_::import("fractions").attr("Fraction");
  return cls(py_int(v.get_num()), py_int(v.get_den()));
}

// Exact values of Python numbers: int, float, Fraction (anything with
// numerator/denominator), or text ("1/3", "0.1").
Rational rational_of(const py::handle& h, const char* what) {
  if (py::isinstance<py::float_>(h)) {
    const double d = h.cast<double>();
    if (!std::isfinite(d))
      throw InvalidInput(std::string(what) + ": " + std::to_string(d) + " is not finite");
    return rational_from_double(d);
  }
  if (py::isinstance<py::str>(h)) {
    const auto g = io::parse_wkt("POINT(" + h.cast<std::string>() + " 0)", what);
    return g.points.at(0).x;
  }
  if (py::hasattr(h, "numerator") && py::hasattr(h, "denominator")) {
    const std::string num = py::str(h.attr("numerator")).cast<std::string>();
    const std::string den = py::str(h.attr("denominator")).cast<std::string>();
    Rational r{mpz_class(num), mpz_class(den)};
    r.canonicalize();
    return r;
  }
  throw InvalidInput(std::string(what) + ": expected an int, float, Fraction or numeric text");
}

// The window (xmin, ymin, xmax, ymax), each value read exactly (a float,
// int, Fraction or numeric text), then converted for K.
template <Kernel K>
Box2<typename K::FT> read_window(const py::handle& h, const Config& c) {
  std::vector<Rational> w;
  for (const auto& x : h) w.push_back(rational_of(x, "window"));
  if (w.size() != 4)
    throw InvalidInput("window: expected 4 numbers (xmin, ymin, xmax, ymax), got " +
                       std::to_string(w.size()));
  const char* names[4] = {"window xmin", "window ymin", "window xmax", "window ymax"};
  typename K::FT v[4];
  for (std::size_t k = 0; k < 4; ++k) v[k] = K::from_rational(w[k], c.frac_bits, names[k]);
  return {v[0], v[1], v[2], v[3]};
}

// ---- operations ----

template <Kernel K>
Polygons polygons_of(const Config& c, const MultiPolygon<typename K::FT>& mp) {
  Polygons r = empty_result<K>(c);
  for (const auto& p : mp) r.polygon<K>(p);
  return r;
}

Polygons boolean(const std::string& op, const py::handle& a, const py::handle& b,
                 const std::string& fill_a, const std::string& fill_b, const std::string& kernel,
                 int frac_bits) {
  const Config c = read_config(kernel, frac_bits);
  const BooleanOp o = read_op(op);
  BooleanOptions opts;
  opts.fill = read_fill(fill_a, "fill_a");
  opts.clip_fill = read_fill(fill_b, "fill_b");
  return by_kernel(c, [&]<Kernel K>() {
    const auto ra = all_rings<K>(read_polygons<K>(a, c, "a"));
    const auto rb = all_rings<K>(read_polygons<K>(b, c, "b"));
    py::gil_scoped_release nogil;
    const auto res = boolean_op<K>(o, std::span<const Ring<typename K::FT>>(ra),
                                   std::span<const Ring<typename K::FT>>(rb), opts);
    return polygons_of<K>(c, res.polygons);
  });
}

Polygons clip_polygons(const py::handle& a, const py::handle& window, const std::string& kernel,
                       int frac_bits, bool assume_simple) {
  const Config c = read_config(kernel, frac_bits);
  return by_kernel(c, [&]<Kernel K>() {
    auto polys = read_polygons<K>(a, c, "polygons");
    const auto w = read_window<K>(window, c);
    py::gil_scoped_release nogil;
    PolygonClipOptions o;
    o.assume_simple = assume_simple;
    MultiPolygon<typename K::FT> mp;
    for (auto& rings : polys) {
      if (rings.empty()) continue;
      Ring<typename K::FT> outer = std::move(rings.front());
      rings.erase(rings.begin());
      mp.emplace_back(std::move(outer), std::move(rings));
    }
    return polygons_of<K>(c, clip<typename K::FT, K>(mp, w, o));
  });
}

// Segments as an (n, 4) float64 array, or (exact values) a sequence of
// 4-sequences of ints, floats, Fractions or numeric text.
py::tuple clip_segments(const py::handle& segs, const py::handle& window, const std::string& kernel,
                        int frac_bits) {
  const Config c = read_config(kernel, frac_bits);
  std::vector<double> dv;
  std::vector<Rational> rv;  // exact values, when segs is not an array
  if (py::isinstance<py::array>(segs)) {
    auto s = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(segs);
    if (!s || !((s.ndim() == 2 && s.shape(1) == 4) || (s.ndim() == 1 && s.shape(0) == 0)))
      throw InvalidInput("segments must be an (n, 4) array of numbers (x0, y0, x1, y1)");
    dv.assign(s.data(), s.data() + s.size());
  } else {
    std::size_t i = 0;
    for (const auto& seg : segs) {
      const std::string what = "segment " + std::to_string(i++);
      std::size_t k = 0;
      for (const auto& v : seg) {
        rv.push_back(rational_of(v, what.c_str()));
        ++k;
      }
      if (k != 4) throw InvalidInput(what + ": expected 4 numbers (x0, y0, x1, y1)");
    }
  }
  const bool exact_in = dv.empty() && !rv.empty();
  const std::size_t n = (exact_in ? rv.size() : dv.size()) / 4;
  const double* d = dv.data();
  py::array_t<double> out({static_cast<py::ssize_t>(n), py::ssize_t(4)});
  py::array_t<std::uint8_t> status(static_cast<py::ssize_t>(n));
  py::list exact;
  by_kernel(c, [&]<Kernel K>() {
    using FT = typename K::FT;
    const auto w = read_window<K>(window, c);
    validate_window<K>(w);
    std::vector<Segment2<FT>> in(n);
    for (std::size_t i = 0; i < n; ++i) {
      FT v[4];
      for (std::size_t k = 0; k < 4; ++k)
        v[k] = exact_in ? from_rational<K>(rv[4 * i + k], c.frac_bits,
                                           "segment " + std::to_string(i) + (k % 2 ? " y" : " x"))
                        : from_double<K>(d[4 * i + k], c.frac_bits, "segments", i, int(k % 2));
      in[i] = {{v[0], v[1]}, {v[2], v[3]}};
    }
    std::vector<LineClipResult<K>> res(n);
    {
      py::gil_scoped_release nogil;
      for (std::size_t i = 0; i < n; ++i) res[i] = clip<FT, K>(in[i], w);
    }
    auto o = out.template mutable_unchecked<2>();
    auto st = status.template mutable_unchecked<1>();
    for (std::size_t i = 0; i < n; ++i) {
      const auto& r = res[i];
      const auto ii = static_cast<py::ssize_t>(i);
      st(ii) = r.status == ClipStatus::rejected ? 0 : r.status == ClipStatus::accepted ? 1 : 2;
      const FT* v[4] = {&r.segment.a.x, &r.segment.a.y, &r.segment.b.x, &r.segment.b.y};
      for (py::ssize_t k = 0; k < 4; ++k)
        o(ii, k) = r.status == ClipStatus::rejected ? 0.0 : K::to_double(*v[k], c.frac_bits);
      if constexpr (std::is_same_v<K, ExactKernel>) {
        if (r.status == ClipStatus::rejected) {
          exact.append(py::none());
        } else {
          exact.append(
              py::make_tuple(fraction(*v[0]), fraction(*v[1]), fraction(*v[2]), fraction(*v[3])));
        }
      }
    }
  });
  return py::make_tuple(out, status,
                        c.kernel == KernelName::exact_kernel ? py::object(exact) : py::none());
}

Polygons triangulate(const py::handle& a, const std::string& fill, bool delaunay,
                     const std::string& kernel, int frac_bits) {
  const Config c = read_config(kernel, frac_bits);
  tess::TessOptions opts;
  opts.fill = read_fill(fill, "fill");
  opts.delaunay = delaunay;
  return by_kernel(c, [&]<Kernel K>() {
    const auto rings = all_rings<K>(read_polygons<K>(a, c, "polygons"));
    py::gil_scoped_release nogil;
    const auto t = tess::triangulate<K>(std::span<const Ring<typename K::FT>>(rings), opts);
    Polygons r = empty_result<K>(c);
    for (const auto& p : t.vertices) r.point<K>(p);
    for (const auto& tr : t.triangles)
      for (const auto v : tr) r.triangles.push_back(static_cast<std::uint32_t>(v));
    r.rings.clear();
    r.polys.clear();
    return r;
  });
}

py::array_t<std::uint8_t> scan_convert(const py::handle& a, const std::string& fill, int width,
                                       int height, int subpixel_bits, const std::string& kernel,
                                       int frac_bits) {
  const Config c = read_config(kernel, frac_bits);
  raster::FillOptions fo;
  fo.fill = read_fill(fill, "fill");
  fo.subpixel_bits = c.kernel == KernelName::fixed_kernel ? c.frac_bits : subpixel_bits;
  std::vector<raster::Span> spans;
  by_kernel(c, [&]<Kernel K>() {
    const auto rings = all_rings<K>(read_polygons<K>(a, c, "polygons"));
    py::gil_scoped_release nogil;
    spans =
        raster::scan_convert<K>(std::span<const Ring<typename K::FT>>(rings), width, height, fo);
  });
  // scan_convert checked the size (1 .. 65536 each).
  py::array_t<std::uint8_t> mask(
      {static_cast<py::ssize_t>(height), static_cast<py::ssize_t>(width)});
  std::uint8_t* m = mask.mutable_data();
  std::memset(m, 0, static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (const auto& s : spans)
    std::memset(m + static_cast<std::size_t>(s.y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(s.x0),
                1, static_cast<std::size_t>(s.x1 - s.x0));
  return mask;
}

Polygons read_exact(const py::handle& a, const char* name) {
  const Config c{KernelName::exact_kernel, 0};
  Polygons r = empty_result<ExactKernel>(c);
  for (const auto& p : read_polygons<ExactKernel>(a, c, name)) {
    for (const auto& ring : p) r.ring<ExactKernel>(ring);
    r.polys.push_back(static_cast<std::int64_t>(r.rings.size() - 1));
  }
  return r;
}

// ---- Polygons in Python ----

py::array_t<double> xy_array(const Polygons& g) {
  py::array_t<double> a({static_cast<py::ssize_t>(g.num_points()), py::ssize_t(2)});
  if (!g.xy.empty()) std::memcpy(a.mutable_data(), g.xy.data(), g.xy.size() * sizeof(double));
  return a;
}
template <class T>
py::array_t<T> array_of(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(T));
  return a;
}

// Calls f(polygon, first ring of its polygon, point indices) for every ring;
// a triangulation's rings are its triangles, each a polygon.
template <class F>
void each_ring(const Polygons& g, F&& f) {
  std::vector<std::size_t> idx;
  if (g.rings.empty()) {
    for (std::size_t t = 0; t < g.triangles.size() / 3; ++t) {
      idx.assign(g.triangles.begin() + static_cast<std::ptrdiff_t>(3 * t),
                 g.triangles.begin() + static_cast<std::ptrdiff_t>(3 * t + 3));
      f(t, true, idx);
    }
    return;
  }
  for (std::size_t p = 0; p + 1 < g.polys.size(); ++p) {
    for (auto r = g.polys[p]; r < g.polys[p + 1]; ++r) {
      idx.clear();
      for (auto i = g.rings[static_cast<std::size_t>(r)];
           i < g.rings[static_cast<std::size_t>(r) + 1]; ++i)
        idx.push_back(static_cast<std::size_t>(i));
      f(p, r == g.polys[p], idx);
    }
  }
}

// Coordinates nested as GeoJSON's MultiPolygon (rings closed): floats, or Fractions.
py::list nested(const Polygons& g, bool exact) {
  py::list polys;
  py::list rings;
  auto coord = [&](std::size_t i) -> py::object {
    if (exact) return py::make_tuple(fraction(g.value(2 * i)), fraction(g.value(2 * i + 1)));
    return py::make_tuple(g.xy[2 * i], g.xy[2 * i + 1]);
  };
  each_ring(g, [&](std::size_t, bool first, const std::vector<std::size_t>& idx) {
    if (first) {
      rings = py::list();
      polys.append(rings);
    }
    py::list ring;
    for (const auto i : idx) ring.append(coord(i));
    if (!idx.empty()) ring.append(coord(idx.front()));
    rings.append(ring);
  });
  return polys;
}

py::dict geo_interface(const Polygons& g) {
  py::dict d;
  d["type"] = "MultiPolygon";
  d["coordinates"] = nested(g, false);
  return d;
}

// WKT: MULTIPOLYGON (POLYGON for exactly one polygon), exact values (p/q or
// decimal) for the fixed and exact kernels, shortest round-trip doubles for
// the float kernel.
std::string wkt_of(const Polygons& g, bool decimal) {
  const auto style = decimal ? io::NumberStyle::decimal : io::NumberStyle::exact;
  auto num = [&](std::size_t i) {
    if (g.kernel == KernelName::float_kernel) return io::format_number(g.xy[i]);
    return io::format_number(g.value(i), style);
  };
  std::size_t np = 0;
  each_ring(g, [&](std::size_t, bool first, const std::vector<std::size_t>&) { np += first; });
  if (np == 0) return "MULTIPOLYGON EMPTY";
  std::string s = np == 1 ? "POLYGON(" : "MULTIPOLYGON(";
  bool first_poly = true;
  each_ring(g, [&](std::size_t, bool first, const std::vector<std::size_t>& idx) {
    if (first) {
      if (!first_poly) s += np > 1 ? ")," : ",";
      if (np > 1) s += "(";
      first_poly = false;
    } else {
      s += ",";
    }
    s += "(";
    for (std::size_t k = 0; k <= idx.size() && !idx.empty(); ++k) {
      const std::size_t i = idx[k == idx.size() ? 0 : k];
      if (k) s += ",";
      s += num(2 * i) + " " + num(2 * i + 1);
    }
    s += ")";
  });
  return s + (np > 1 ? "))" : ")");
}

// Signed areas of the rings added up (outer rings counter-clockwise, holes
// clockwise, triangles counter-clockwise): the area. area_of over the nearest
// doubles, exact_area_of over the exact values.
double area_of(const Polygons& g) {
  double twice = 0;
  each_ring(g, [&](std::size_t, bool, const std::vector<std::size_t>& idx) {
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const std::size_t i = idx[k], j = idx[k + 1 < idx.size() ? k + 1 : 0];
      twice += g.xy[2 * i] * g.xy[2 * j + 1] - g.xy[2 * j] * g.xy[2 * i + 1];
    }
  });
  return twice / 2;
}

Rational exact_area_of(const Polygons& g) {
  Rational twice = 0;
  each_ring(g, [&](std::size_t, bool, const std::vector<std::size_t>& idx) {
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const std::size_t i = idx[k], j = idx[k + 1 < idx.size() ? k + 1 : 0];
      twice += g.value(2 * i) * g.value(2 * j + 1) - g.value(2 * j) * g.value(2 * i + 1);
    }
  });
  return twice / 2;
}

// The best of `repeats` timings of the C++ call itself (float kernel
// intersection, even-odd), on operands already converted: the baseline of
// the Python overhead measurement (scripts/python-timing).
double time_cpp_intersection(const py::handle& a, const py::handle& b, int repeats) {
  const Config c{KernelName::float_kernel, 0};
  const auto ra = all_rings<FloatKernel>(read_polygons<FloatKernel>(a, c, "a"));
  const auto rb = all_rings<FloatKernel>(read_polygons<FloatKernel>(b, c, "b"));
  py::gil_scoped_release nogil;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < repeats; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto res =
        boolean_op<FloatKernel>(BooleanOp::intersection, std::span<const Ring<double>>(ra),
                                std::span<const Ring<double>>(rb), BooleanOptions{});
    Polygons r = polygons_of<FloatKernel>(c, res.polygons);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.xy.size() == std::size_t(-1)) break;  // keeps the result alive
    best = std::min(best, s);
  }
  return best;
}

// The operands of the Boolean oracles, read exactly (GIL held).
struct OracleCase {
  BooleanOp op;
  FillRule fill_a, fill_b;
  Rings<ExactKernel> a, b;
};
OracleCase read_oracle_case(const std::string& op, const py::handle& a, const py::handle& b,
                            const std::string& fa, const std::string& fb) {
  const Config c{KernelName::exact_kernel, 0};
  return {read_op(op), read_fill(fa, "fill_a"), read_fill(fb, "fill_b"),
          all_rings<ExactKernel>(read_polygons<ExactKernel>(a, c, "a")),
          all_rings<ExactKernel>(read_polygons<ExactKernel>(b, c, "b"))};
}

}  // namespace

PYBIND11_MODULE(_clipkit, m) {
  m.doc() = "clipkit's native part; use the clipkit package (docs/PYTHON.md).";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidInput& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::bad_alloc&) {
      PyErr_SetString(PyExc_MemoryError, "memory: out of memory");
    }
  });

  m.attr("version") = CLIPKIT_VERSION_STRING;

  py::class_<Polygons>(m, "Polygons")
      .def_property_readonly("kernel", [](const Polygons& g) { return kernel_name(g.kernel); })
      .def_property_readonly("frac_bits", [](const Polygons& g) { return g.frac_bits; })
      .def_property_readonly("xy", &xy_array)
      .def_property_readonly("ring_offsets", [](const Polygons& g) { return array_of(g.rings); })
      .def_property_readonly("polygon_offsets", [](const Polygons& g) { return array_of(g.polys); })
      .def_property_readonly(
          "triangles",
          [](const Polygons& g) {
            auto a = array_of(g.triangles);
            return a.reshape({static_cast<py::ssize_t>(g.triangles.size() / 3), py::ssize_t(3)});
          })
      .def_property_readonly(
          "grid",
          [](const Polygons& g) -> py::object {
            if (g.kernel != KernelName::fixed_kernel) return py::none();
            auto a = array_of(g.grid);
            return a.reshape({static_cast<py::ssize_t>(g.num_points()), py::ssize_t(2)});
          })
      .def("coordinates", &nested, py::arg("exact") = false)
      .def("exact_xy",
           [](const Polygons& g) {
             py::list l;
             for (std::size_t i = 0; i < g.num_points(); ++i)
               l.append(py::make_tuple(fraction(g.value(2 * i)), fraction(g.value(2 * i + 1))));
             return l;
           })
      .def_property_readonly("wkt", [](const Polygons& g) { return wkt_of(g, false); })
      .def("to_wkt", &wkt_of, py::arg("decimal") = false)
      .def_property_readonly("__geo_interface__", &geo_interface)
      .def("__len__",
           [](const Polygons& g) {
             std::size_t np = 0;
             each_ring(
                 g, [&](std::size_t, bool first, const std::vector<std::size_t>&) { np += first; });
             return np;
           })
      .def("__repr__",
           [](const Polygons& g) {
             std::size_t np = 0;
             each_ring(
                 g, [&](std::size_t, bool first, const std::vector<std::size_t>&) { np += first; });
             return std::string("<clipkit.Polygons ") + kernel_name(g.kernel) + " kernel, " +
                    (g.rings.empty() ? "triangles=" : "polygons=") + std::to_string(np) +
                    ", points=" + std::to_string(g.num_points()) + ">";
           })
      .def("area", &area_of)
      .def("exact_area", [](const Polygons& g) { return fraction(exact_area_of(g)); });

  m.def("boolean", &boolean, py::arg("op"), py::arg("a"), py::arg("b"), py::arg("fill_a"),
        py::arg("fill_b"), py::arg("kernel"), py::arg("frac_bits"));
  m.def("clip_polygons", &clip_polygons, py::arg("polygons"), py::arg("window"), py::arg("kernel"),
        py::arg("frac_bits"), py::arg("assume_simple") = false);
  m.def("clip_segments", &clip_segments, py::arg("segments"), py::arg("window"), py::arg("kernel"),
        py::arg("frac_bits"));
  m.def("triangulate", &triangulate, py::arg("polygons"), py::arg("fill"), py::arg("delaunay"),
        py::arg("kernel"), py::arg("frac_bits"));
  m.def("scan_convert", &scan_convert, py::arg("polygons"), py::arg("fill"), py::arg("width"),
        py::arg("height"), py::arg("subpixel_bits"), py::arg("kernel"), py::arg("frac_bits"));
  m.def("read_exact", [](const py::handle& a) { return read_exact(a, "polygons"); });
  m.def("fraction_of", [](const py::handle& h) { return fraction(rational_of(h, "value")); });
  m.def("_time_cpp_intersection", &time_cpp_intersection);

  auto o = m.def_submodule("oracle", "CGAL exact-arithmetic reference answers");
  o.def(
      "reference_boolean",
      [](const std::string& op, const py::handle& a, const py::handle& b, const std::string& fa,
         const std::string& fb) {
        const OracleCase oc = read_oracle_case(op, a, b, fa, fb);
        py::gil_scoped_release nogil;
        return polygons_of<ExactKernel>(
            Config{KernelName::exact_kernel, 0},
            oracle::reference_boolean(oc.op, oc.a, oc.b, oc.fill_a, oc.fill_b));
      },
      py::arg("op"), py::arg("a"), py::arg("b"), py::arg("fill_a"), py::arg("fill_b"));
  o.def(
      "reference_boolean_area",
      [](const std::string& op, const py::handle& a, const py::handle& b, const std::string& fa,
         const std::string& fb) {
        const OracleCase oc = read_oracle_case(op, a, b, fa, fb);
        Rational area;
        {
          py::gil_scoped_release nogil;
          area = oracle::reference_boolean_area(oc.op, oc.a, oc.b, oc.fill_a, oc.fill_b);
        }
        return fraction(area);
      },
      py::arg("op"), py::arg("a"), py::arg("b"), py::arg("fill_a"), py::arg("fill_b"));
  o.def(
      "clip_segment",
      [](const py::handle& seg, const py::handle& window) -> py::object {
        std::vector<Rational> s, w;
        for (const auto& v : seg) s.push_back(rational_of(v, "segment"));
        for (const auto& v : window) w.push_back(rational_of(v, "window"));
        if (s.size() != 4) throw InvalidInput("segment: expected 4 numbers (x0, y0, x1, y1)");
        if (w.size() != 4)
          throw InvalidInput("window: expected 4 numbers (xmin, ymin, xmax, ymax)");
        if (!(w[0] < w[2] && w[1] < w[3]))
          throw InvalidInput("window: xmin < xmax and ymin < ymax are required");
        const auto r = oracle::clip_segment_rect({{s[0], s[1]}, {s[2], s[3]}},
                                                 Box2<Rational>{w[0], w[1], w[2], w[3]});
        if (r.empty) return py::none();
        return py::make_tuple(
            py::make_tuple(fraction(r.a.x), fraction(r.a.y), fraction(r.b.x), fraction(r.b.y)),
            fraction(r.t0), fraction(r.t1));
      },
      py::arg("segment"), py::arg("window"));
  o.def(
      "invalidity",
      [](const py::handle& a) {
        const Config c{KernelName::exact_kernel, 0};
        MultiPolygon<Rational> mp;
        for (auto& rings : read_polygons<ExactKernel>(a, c, "polygons")) {
          if (rings.empty()) continue;
          Ring<Rational> outer = std::move(rings.front());
          rings.erase(rings.begin());
          mp.emplace_back(std::move(outer), std::move(rings));
        }
        py::gil_scoped_release nogil;
        return oracle::ogc_invalidity(mp);
      },
      py::arg("polygons"));
}
