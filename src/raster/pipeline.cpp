// The 3D pipeline (include/clipkit/raster/pipeline.hpp).
#include "clipkit/raster/pipeline.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numbers>
#include <string>

#include "clipkit/clip/polygon_homogeneous.hpp"
#include "clipkit/core/error.hpp"
#include "clipkit/core/parallel.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit::raster {

Mat4 Mat4::identity() {
  Mat4 r;
  for (int i = 0; i < 4; ++i) r.at(i, i) = 1.0;
  return r;
}

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) s += a.at(i, k) * b.at(k, j);
      r.at(i, j) = s;
    }
  return r;
}

std::array<double, 4> Mat4::apply(const std::array<double, 4>& v) const {
  std::array<double, 4> r{};
  for (int i = 0; i < 4; ++i)
    r[static_cast<std::size_t>(i)] =
        at(i, 0) * v[0] + at(i, 1) * v[1] + at(i, 2) * v[2] + at(i, 3) * v[3];
  return r;
}

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw InvalidInput(what);
}

std::string num(double v) {
  return format_double(v);
}

void check_planes(const char* fn, double l, double r, double b, double t, double n, double f) {
  for (double v : {l, r, b, t, n, f})
    require(std::isfinite(v), std::string(fn) + ": argument " + num(v) + " is not finite");
  require(l != r, std::string(fn) + ": left == right (" + num(l) + ")");
  require(b != t, std::string(fn) + ": bottom == top (" + num(b) + ")");
  require(n != f, std::string(fn) + ": near == far (" + num(n) + ")");
}

std::array<double, 3> normalized(const std::array<double, 3>& v, const char* what) {
  const double len = std::hypot(v[0], v[1], v[2]);  // no overflow for large components
  require(len > 0 && std::isfinite(len), std::string(what) + " has zero or non-finite length");
  return {v[0] / len, v[1] / len, v[2] / len};
}

std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

Mat4 frustum(double l, double r, double b, double t, double n, double f) {
  check_planes("frustum", l, r, b, t, n, f);
  require(n > 0 && f > n,
          "frustum: needs 0 < near < far (near " + num(n) + ", far " + num(f) + ")");
  Mat4 m;
  m.at(0, 0) = 2 * n / (r - l);
  m.at(0, 2) = (r + l) / (r - l);
  m.at(1, 1) = 2 * n / (t - b);
  m.at(1, 2) = (t + b) / (t - b);
  m.at(2, 2) = -(f + n) / (f - n);
  m.at(2, 3) = -2 * f * n / (f - n);
  m.at(3, 2) = -1;
  return m;
}

Mat4 ortho(double l, double r, double b, double t, double n, double f) {
  check_planes("ortho", l, r, b, t, n, f);
  Mat4 m;
  m.at(0, 0) = 2 / (r - l);
  m.at(0, 3) = -(r + l) / (r - l);
  m.at(1, 1) = 2 / (t - b);
  m.at(1, 3) = -(t + b) / (t - b);
  m.at(2, 2) = -2 / (f - n);
  m.at(2, 3) = -(f + n) / (f - n);
  m.at(3, 3) = 1;
  return m;
}

Mat4 perspective(double fovy, double aspect, double n, double f) {
  require(std::isfinite(fovy) && fovy > 0 && fovy < 180,
          "perspective: fovy " + num(fovy) + " is not in (0, 180) degrees");
  require(std::isfinite(aspect) && aspect > 0,
          "perspective: aspect " + num(aspect) + " is not > 0");
  require(std::isfinite(n) && std::isfinite(f) && n > 0 && f > n,
          "perspective: needs 0 < near < far (near " + num(n) + ", far " + num(f) + ")");
  const double c = 1.0 / std::tan(fovy * std::numbers::pi / 360.0);
  Mat4 m;
  m.at(0, 0) = c / aspect;
  m.at(1, 1) = c;
  m.at(2, 2) = (f + n) / (n - f);
  m.at(2, 3) = 2 * f * n / (n - f);
  m.at(3, 2) = -1;
  return m;
}

Mat4 translate(double x, double y, double z) {
  Mat4 m = Mat4::identity();
  m.at(0, 3) = x;
  m.at(1, 3) = y;
  m.at(2, 3) = z;
  return m;
}

Mat4 scale(double x, double y, double z) {
  Mat4 m = Mat4::identity();
  m.at(0, 0) = x;
  m.at(1, 1) = y;
  m.at(2, 2) = z;
  return m;
}

Mat4 rotate(double angle, double x, double y, double z) {
  const auto a = normalized({x, y, z}, "rotate: the axis");
  const double th = angle * std::numbers::pi / 180.0, c = std::cos(th), s = std::sin(th), k = 1 - c;
  Mat4 m = Mat4::identity();
  m.at(0, 0) = a[0] * a[0] * k + c;
  m.at(0, 1) = a[0] * a[1] * k - a[2] * s;
  m.at(0, 2) = a[0] * a[2] * k + a[1] * s;
  m.at(1, 0) = a[1] * a[0] * k + a[2] * s;
  m.at(1, 1) = a[1] * a[1] * k + c;
  m.at(1, 2) = a[1] * a[2] * k - a[0] * s;
  m.at(2, 0) = a[0] * a[2] * k - a[1] * s;
  m.at(2, 1) = a[1] * a[2] * k + a[0] * s;
  m.at(2, 2) = a[2] * a[2] * k + c;
  return m;
}

Mat4 look_at(const std::array<double, 3>& eye, const std::array<double, 3>& centre,
             const std::array<double, 3>& up) {
  const auto f = normalized({centre[0] - eye[0], centre[1] - eye[1], centre[2] - eye[2]},
                            "look_at: centre - eye");
  const auto s = normalized(cross(f, up), "look_at: (centre - eye) x up");
  const auto u = cross(s, f);
  Mat4 m = Mat4::identity();
  for (int j = 0; j < 3; ++j) {
    m.at(0, j) = s[static_cast<std::size_t>(j)];
    m.at(1, j) = u[static_cast<std::size_t>(j)];
    m.at(2, j) = -f[static_cast<std::size_t>(j)];
  }
  return m * translate(-eye[0], -eye[1], -eye[2]);
}

int window_orientation(std::span<const Point2<std::int32_t>> pts) {
  if (pts.size() == 3) {  // (b - a) x (c - a), in int64 when the differences fit 31 bits
    const std::int64_t ux = std::int64_t(pts[1].x) - pts[0].x,
                       uy = std::int64_t(pts[1].y) - pts[0].y;
    const std::int64_t vx = std::int64_t(pts[2].x) - pts[0].x,
                       vy = std::int64_t(pts[2].y) - pts[0].y;
    constexpr std::int64_t kLim = std::int64_t(1) << 31;  // |products| < 2^62: the difference fits
    if (ux > -kLim && ux < kLim && uy > -kLim && uy < kLim && vx > -kLim && vx < kLim &&
        vy > -kLim && vy < kLim) {
      const std::int64_t a = ux * vy - uy * vx;
      return (a > 0) - (a < 0);
    }
  }
  int128 sum = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    const auto& q = pts[i + 1 == pts.size() ? 0 : i + 1];
    sum += int128(std::int64_t(p.x) * q.y) - int128(std::int64_t(q.x) * p.y);
  }
  return (sum > 0) - (sum < 0);
}

int eye_space_orientation(const std::array<double, 3>& e0, const std::array<double, 3>& e1,
                          const std::array<double, 3>& e2) {
  std::array<Rational, 3> a, b, p;
  for (std::size_t k = 0; k < 3; ++k) {
    p[k] = rational_from_double(e0[k]);
    a[k] = rational_from_double(e1[k]) - p[k];
    b[k] = rational_from_double(e2[k]) - p[k];
  }
  const Rational nx = a[1] * b[2] - a[2] * b[1], ny = a[2] * b[0] - a[0] * b[2],
                 nz = a[0] * b[1] - a[1] * b[0];
  return -sgn(nx * p[0] + ny * p[1] + nz * p[2]);  // n . (0 - e0)
}

namespace {

// The float kernel's domain is 0 or 2^-200 <= |v| <= 2^200: smaller
// magnitudes (a matrix product that should be 0 but left a rounding
// residue) are taken as 0; larger ones are an error (the message is built
// only then).
double into_domain(double v, std::size_t polygon, std::size_t vertex) {
  if (std::fabs(v) < FloatKernel::kMinMagnitude) return 0.0;
  if (FloatKernel::in_domain(v)) return v;
  return FloatKernel::check(v, "assemble_triangles: polygon " + std::to_string(polygon) +
                                   " vertex " + std::to_string(vertex) + " in clip space");
}

}  // namespace

namespace {

// Per input vertex, reused across calls by draw_polygons.
struct VertexScratch {
  std::vector<std::array<double, 4>> clip;
  std::vector<std::uint8_t> outcode;
  std::vector<std::uint32_t> slot;
  std::vector<std::uint32_t> corner;
};

// The checks of the whole input (viewport, colours, positions, subpixel bits).
void check_assembly(std::span<const std::array<double, 3>> positions,
                    std::span<const std::array<float, 4>> colors, const PipelineOptions& o) {
  const Viewport& vp = o.viewport;
  require(vp.width >= 1 && vp.height >= 1 && vp.width <= 65536 && vp.height <= 65536,
          "assemble_triangles: viewport size " + std::to_string(vp.width) + "x" +
              std::to_string(vp.height) + " outside 1x1 .. 65536x65536");
  require(std::abs(vp.x) <= (1 << 24) && std::abs(vp.y) <= (1 << 24),
          "assemble_triangles: viewport origin outside [-2^24, 2^24]");
  require(
      vp.near >= 0 && vp.near <= 1 && vp.far >= 0 && vp.far <= 1,
      "assemble_triangles: depth range " + num(vp.near) + ", " + num(vp.far) + " not in [0, 1]");
  require(colors.size() == positions.size(),
          "assemble_triangles: " + std::to_string(colors.size()) + " colours for " +
              std::to_string(positions.size()) + " positions");
  // (Messages are built only on failure: these loops run per vertex.)
  for (std::size_t k = 0; k < positions.size(); ++k)
    for (std::size_t c = 0; c < 3; ++c)
      if (!std::isfinite(positions[k][c]))
        throw InvalidInput("assemble_triangles: position " + std::to_string(k) + " is not finite");
  for (std::size_t k = 0; k < colors.size(); ++k)
    for (std::size_t c = 0; c < 4; ++c)
      if (!(colors[k][c] >= 0.0f && colors[k][c] <= 1.0f))
        throw InvalidInput("assemble_triangles: colour " + std::to_string(k) + " component " +
                           std::to_string(c) + " is not in [0, 1]");
  FixedKernel::check_frac_bits(o.draw.subpixel_bits);
}

// Polygons first .. first + polygons.size() - 1 of a checked input (their
// numbers in the messages and in res.source), into res.
void assemble_range(std::span<const std::array<double, 3>> positions,
                    std::span<const std::array<float, 4>> colors,
                    std::span<const std::vector<std::uint32_t>> polygons, std::size_t first,
                    const PipelineOptions& o, AssembledTriangles& res, VertexScratch& scratch) {
  const Viewport& vp = o.viewport;
  const int bits = o.draw.subpixel_bits;
  const double unit = std::ldexp(1.0, bits);

  res.vertices.clear();
  res.indices.clear();
  res.source.clear();
  res.stats = {};
  PipelineStats& st = res.stats;
  std::vector<Vertex>& verts = res.vertices;
  std::vector<std::uint32_t>& idx = res.indices;

  // Divide, map to the viewport, snap to the subpixel grid: one clip-space
  // vertex (x, y, z, w > 0) with its RGBA.
  const auto to_window = [&](double x, double y, double z, double w, const auto& rgba,
                             std::size_t k) {
    Vertex out;
    const double xw = vp.x + (x / w + 1.0) * 0.5 * vp.width;
    const double yw = vp.y + (y / w + 1.0) * 0.5 * vp.height;
    // Standard: ndc z in [-1, 1] -> near .. far. Reverse-Z: the near plane
    // (ndc -1) -> far, the far plane -> near, computed as (w - z) / 2w
    // from the clip coordinates (not as 1 - (z/w + 1)/2, which would round
    // near 1 first and lose what reverse-Z is for).
    const double t = o.reverse_z ? (w - z) / (2.0 * w) : (z / w + 1.0) * 0.5;
    const double zw = vp.near + t * (vp.far - vp.near);
    const double gx = std::nearbyint(xw * unit), gy = std::nearbyint(yw * unit);
    if (!(std::fabs(gx) <= 2147483647.0 && std::fabs(gy) <= 2147483647.0))
      throw InvalidInput("assemble_triangles: polygon " + std::to_string(k) +
                         ": window position outside the int32 subpixel range");
    out.x = static_cast<std::int32_t>(gx);
    out.y = static_cast<std::int32_t>(gy);
    // Rounded clip values may leave [near, far] by an ulp; w stays a
    // positive normal float (perspective division of the varyings).
    out.z = std::clamp(zw, std::min(vp.near, vp.far), std::max(vp.near, vp.far));
    out.w = std::max(static_cast<float>(w), FLT_MIN);
    if (!(out.w <= FLT_MAX))
      throw InvalidInput("assemble_triangles: polygon " + std::to_string(k) + ": clip w " + num(w) +
                         " exceeds the float range of the rasterizer's w");
    for (std::size_t c = 0; c < 4; ++c)
      out.attr[c] = std::clamp(static_cast<float>(rgba[c]), 0.0f, 1.0f);
    return out;
  };
  const auto cull_or_emit = [&](std::span<const std::uint32_t> corner, std::size_t k) {
    Point2<std::int32_t> win[3];
    int orient;
    if (corner.size() == 3) {
      for (int i = 0; i < 3; ++i) win[i] = {verts[corner[i]].x, verts[corner[i]].y};
      orient = window_orientation(win);
    } else if (corner.size() <= 16) {  // quads and small clipped polygons: no allocation
      Point2<std::int32_t> w[16];
      for (std::size_t i = 0; i < corner.size(); ++i)
        w[i] = {verts[corner[i]].x, verts[corner[i]].y};
      orient = window_orientation(std::span<const Point2<std::int32_t>>(w, corner.size()));
    } else {
      std::vector<Point2<std::int32_t>> w;
      for (auto c : corner) w.push_back({verts[c].x, verts[c].y});
      orient = window_orientation(w);
    }
    if (orient == 0) {
      ++st.degenerate;
      return;
    }
    const bool front = (orient > 0) == (o.front == FrontFace::ccw);
    if (o.cull == CullMode::both || (o.cull == CullMode::back && !front) ||
        (o.cull == CullMode::front && front)) {
      ++st.culled;
      return;
    }
    for (std::size_t i = 1; i + 1 < corner.size(); ++i) {
      idx.push_back(corner[0]);
      idx.push_back(corner[i]);
      idx.push_back(corner[i + 1]);
      res.source.push_back(static_cast<std::uint32_t>(k));
      ++st.triangles;
    }
  };

  // Per input vertex, computed on first use: clip coordinates, outcode
  // (bit p set: strictly outside plane p of -w <= x, y, z <= w; bit 6:
  // w <= 0) and, for vertices inside all planes, the window vertex (its
  // index in verts). Comparisons of doubles are exact, so "inside" is exact.
  constexpr std::uint8_t kUnknown = 0xFF;
  auto& clip = scratch.clip;
  auto& outcode = scratch.outcode;
  auto& slot = scratch.slot;
  auto& corner = scratch.corner;
  clip.resize(positions.size());
  outcode.assign(positions.size(), kUnknown);
  slot.assign(positions.size(), UINT32_MAX);
  for (std::size_t n = 0; n < polygons.size(); ++n) {
    const std::size_t k = first + n;  // the polygon's number in the input
    const auto& poly = polygons[n];
    auto where = [&] { return "assemble_triangles: polygon " + std::to_string(k); };
    if (poly.size() < 3)
      throw InvalidInput(where() + " has " + std::to_string(poly.size()) + " indices (< 3)");
    ++st.polygons;
    std::uint8_t any = 0, all = 0x3F;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const std::uint32_t v = poly[i];
      if (v >= positions.size())
        throw InvalidInput(where() + " index " + std::to_string(i) + " = " + std::to_string(v) +
                           " is out of range");
      if (outcode[v] == kUnknown) {
        const auto& p = positions[v];
        const auto c = o.mvp.apply({p[0], p[1], p[2], 1.0});
        auto& q = clip[v];
        for (std::size_t a = 0; a < 4; ++a) q[a] = into_domain(c[a], k, i);
        const double w = q[3];
        outcode[v] = static_cast<std::uint8_t>(
            (q[0] < -w ? 1 : 0) | (q[0] > w ? 2 : 0) | (q[1] < -w ? 4 : 0) | (q[1] > w ? 8 : 0) |
            (q[2] < -w ? 16 : 0) | (q[2] > w ? 32 : 0) | (w > 0 ? 0 : 64));
      }
      any |= outcode[v];
      all &= outcode[v];
    }
    if (all != 0) {  // every vertex strictly outside one plane: nothing is left
      ++st.clipped_away;
      continue;
    }
    corner.clear();
    if (any == 0) {
      // Inside the frustum: the clipper would return the polygon as it is
      // (so the result is identical), and its window vertices are shared.
      for (const std::uint32_t v : poly) {
        if (slot[v] == UINT32_MAX) {
          const auto& q = clip[v];
          slot[v] = static_cast<std::uint32_t>(verts.size());
          verts.push_back(to_window(q[0], q[1], q[2], q[3], colors[v], k));
        }
        corner.push_back(slot[v]);
      }
      cull_or_emit(corner, k);
      continue;
    }
    HPolygon<double> hp;
    hp.attribute_count = 4;
    for (const std::uint32_t v : poly) {
      const auto& q = clip[v];
      hp.vertices.push_back({q[0], q[1], q[2], q[3]});
      for (std::size_t a = 0; a < 4; ++a) hp.attributes.push_back(colors[v][a]);
    }
    const HPolygonClip<double> r = clip_polygon_homogeneous<FloatKernel>(hp);
    if (r.empty()) {
      ++st.clipped_away;
      continue;
    }
    const auto& cv = r.polygon.vertices;
    for (std::size_t i = 0; i < cv.size(); ++i) {
      corner.push_back(static_cast<std::uint32_t>(verts.size()));
      verts.push_back(to_window(cv[i].x, cv[i].y, cv[i].z, cv[i].w,
                                std::span<const double>(r.polygon.attributes_of(i), 4), k));
    }
    cull_or_emit(corner, k);
  }
}

void assemble_into(std::span<const std::array<double, 3>> positions,
                   std::span<const std::array<float, 4>> colors,
                   std::span<const std::vector<std::uint32_t>> polygons, const PipelineOptions& o,
                   AssembledTriangles& res, VertexScratch& scratch) {
  check_assembly(positions, colors, o);
  assemble_range(positions, colors, polygons, 0, o, res, scratch);
}

// draw_polygons assembles meshes of at least this many polygons in parts on
// DrawOptions::threads threads.
constexpr std::size_t kParallelAssembly = 4096;

// The assembly in `parts` consecutive runs of polygons on up to `jobs`
// threads, concatenated in order into res: the same triangles in the same
// submission order with the same vertex values as assemble_into (a vertex
// shared by two runs is transformed in both; the vertex numbering differs,
// which the rasterized picture does not depend on). An error is the one
// assemble_into reports: parallel_for rethrows the failure of the first
// failing run, and each run fails at its first bad polygon.
void assemble_parallel(std::span<const std::array<double, 3>> positions,
                       std::span<const std::array<float, 4>> colors,
                       std::span<const std::vector<std::uint32_t>> polygons,
                       const PipelineOptions& o, unsigned jobs, AssembledTriangles& res,
                       std::vector<AssembledTriangles>& part, std::vector<VertexScratch>& scratch) {
  check_assembly(positions, colors, o);
  const std::size_t parts = jobs;
  part.resize(parts);
  scratch.resize(parts);
  parallel_for(parts, jobs, [&](std::size_t c) {
    const std::size_t lo = polygons.size() * c / parts, hi = polygons.size() * (c + 1) / parts;
    assemble_range(positions, colors, polygons.subspan(lo, hi - lo), lo, o, part[c], scratch[c]);
  });
  res.vertices.clear();
  res.indices.clear();
  res.source.clear();
  res.stats = {};
  std::size_t nv = 0, ni = 0;
  for (const AssembledTriangles& p : part) {
    nv += p.vertices.size();
    ni += p.indices.size();
  }
  res.vertices.reserve(nv);
  res.indices.reserve(ni);
  res.source.reserve(ni / 3);
  for (const AssembledTriangles& p : part) {
    const auto base = static_cast<std::uint32_t>(res.vertices.size());
    res.vertices.insert(res.vertices.end(), p.vertices.begin(), p.vertices.end());
    for (const std::uint32_t i : p.indices) res.indices.push_back(base + i);
    res.source.insert(res.source.end(), p.source.begin(), p.source.end());
    res.stats.polygons += p.stats.polygons;
    res.stats.clipped_away += p.stats.clipped_away;
    res.stats.culled += p.stats.culled;
    res.stats.degenerate += p.stats.degenerate;
    res.stats.triangles += p.stats.triangles;
  }
}

}  // namespace

AssembledTriangles assemble_triangles(std::span<const std::array<double, 3>> positions,
                                      std::span<const std::array<float, 4>> colors,
                                      std::span<const std::vector<std::uint32_t>> polygons,
                                      const PipelineOptions& o) {
  AssembledTriangles res;
  VertexScratch scratch;
  assemble_into(positions, colors, polygons, o, res, scratch);
  return res;
}

PipelineStats draw_polygons(Framebuffer& fb, std::span<const std::array<double, 3>> positions,
                            std::span<const std::array<float, 4>> colors,
                            std::span<const std::vector<std::uint32_t>> polygons,
                            const PipelineOptions& o) {
  // Buffers kept per thread between calls (their capacity: the largest mesh
  // drawn by the thread), so a frame allocates nothing once warm.
  thread_local AssembledTriangles a;
  thread_local VertexScratch scratch;
  const unsigned jobs = resolve_jobs(o.draw.threads);
  if (jobs > 1 && polygons.size() >= kParallelAssembly) {
    thread_local std::vector<AssembledTriangles> parts;
    thread_local std::vector<VertexScratch> part_scratch;
    assemble_parallel(positions, colors, polygons, o, jobs, a, parts, part_scratch);
  } else {
    assemble_into(positions, colors, polygons, o, a, scratch);
  }
  // The assembled vertices are valid by construction (positions snapped into
  // int32, z in the depth range, w > 0, colours clamped to [0, 1]).
  detail::check_raster_args(fb.width(), fb.height(), o.draw.subpixel_bits);
  detail::check_bin_size(o.draw.bin_size);
  detail::draw_triangles_unchecked(fb, a.vertices, a.indices, o.draw);
  return a.stats;
}

}  // namespace clipkit::raster
