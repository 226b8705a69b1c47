// The tessellate anchors (see tess_anchors.hpp).
#include "tess_anchors.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_2.h>
#include <GL/glu.h>

#include <deque>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace clipkit_bench {
namespace {

// ---- GLU ----

GLenum glu_winding_rule(clipkit::FillRule rule) {
  switch (rule) {
    case clipkit::FillRule::even_odd:
      return GLU_TESS_WINDING_ODD;
    case clipkit::FillRule::nonzero:
      return GLU_TESS_WINDING_NONZERO;
    case clipkit::FillRule::positive:
      return GLU_TESS_WINDING_POSITIVE;
    case clipkit::FillRule::negative:
      return GLU_TESS_WINDING_NEGATIVE;
    case clipkit::FillRule::abs_geq_two:
      return GLU_TESS_WINDING_ABS_GEQ_TWO;
  }
  throw std::invalid_argument("glu: unknown fill rule");
}

// GLU stores callbacks as void (*)(void) (_GLUfuncptr); the cast back to the
// real signature happens inside GLU. GCC's -Wcast-function-type exempts
// void (*)(void) as the generic function pointer type.
template <class F>
_GLUfuncptr glu_callback(F* f) {
  return reinterpret_cast<_GLUfuncptr>(f);
}

class GluAnchor final : public TessAnchor {
 public:
  GluAnchor(std::span<const DoubleRing> rings, clipkit::FillRule rule) {
    for (const auto& r : rings) {
      ring_sizes_.push_back(r.size());
      for (const auto& p : r)
        input_.push_back({{p.x, p.y, 0.0}, static_cast<std::uint32_t>(input_.size())});
    }
    tess_ = gluNewTess();
    if (tess_ == nullptr) throw std::runtime_error("glu: gluNewTess failed");
    gluTessProperty(tess_, GLU_TESS_WINDING_RULE, glu_winding_rule(rule));
    // A fixed normal: GLU projects onto the plane z = 0 as (x, y) itself and
    // takes counter-clockwise contours as winding +1, like clipkit.
    gluTessNormal(tess_, 0, 0, 1);
    gluTessCallback(tess_, GLU_TESS_BEGIN_DATA, glu_callback(&begin));
    gluTessCallback(tess_, GLU_TESS_VERTEX_DATA, glu_callback(&vertex));
    gluTessCallback(tess_, GLU_TESS_END_DATA, glu_callback(&end));
    gluTessCallback(tess_, GLU_TESS_COMBINE_DATA, glu_callback(&combine));
    gluTessCallback(tess_, GLU_TESS_ERROR_DATA, glu_callback(&error));
    // With an edge-flag callback GLU emits only GL_TRIANGLES (it needs to
    // report each edge's flag, which fans and strips cannot carry).
    gluTessCallback(tess_, GLU_TESS_EDGE_FLAG_DATA, glu_callback(&edge_flag));
  }
  ~GluAnchor() override { gluDeleteTess(tess_); }
  GluAnchor(const GluAnchor&) = delete;
  GluAnchor& operator=(const GluAnchor&) = delete;

  TessCounts run() override {
    tessellate();
    return {indices_.size() / 3, input_.size() + combined_.size()};
  }

  TessTriangles triangles() override {
    tessellate();
    TessTriangles t;
    for (const Vertex& v : input_) t.vertices.push_back({v.xyz[0], v.xyz[1]});
    for (const Vertex& v : combined_) t.vertices.push_back({v.xyz[0], v.xyz[1]});
    for (std::size_t i = 0; i + 2 < indices_.size(); i += 3)
      t.triangles.push_back({indices_[i], indices_[i + 1], indices_[i + 2]});
    return t;
  }

 private:
  struct Vertex {
    GLdouble xyz[3];
    std::uint32_t index;
  };

  void tessellate() {
    indices_.clear();
    combined_.clear();
    error_.clear();
    gluTessBeginPolygon(tess_, this);
    std::size_t k = 0;
    for (std::size_t n : ring_sizes_) {
      gluTessBeginContour(tess_);
      for (std::size_t i = 0; i < n; ++i, ++k) gluTessVertex(tess_, input_[k].xyz, &input_[k]);
      gluTessEndContour(tess_);
    }
    gluTessEndPolygon(tess_);
    if (!error_.empty()) throw std::runtime_error(error_);
    if (indices_.size() % 3 != 0) throw std::runtime_error("glu: incomplete triangle");
  }

  static void GLAPIENTRY begin(GLenum type, void* self) {
    if (type != GL_TRIANGLES) static_cast<GluAnchor*>(self)->error_ = "glu: not GL_TRIANGLES";
  }
  static void GLAPIENTRY vertex(void* v, void* self) {
    static_cast<GluAnchor*>(self)->indices_.push_back(static_cast<Vertex*>(v)->index);
  }
  static void GLAPIENTRY end(void*) {}
  static void GLAPIENTRY edge_flag(GLboolean, void*) {}
  // A crossing (or merged vertices): a new vertex at GLU's coordinates. A
  // deque, so that vertices made earlier in the same run keep their address.
  static void GLAPIENTRY combine(GLdouble coords[3], void* /*data*/[4], GLfloat /*weight*/[4],
                                 void** out, void* self) {
    auto* a = static_cast<GluAnchor*>(self);
    a->combined_.push_back({{coords[0], coords[1], coords[2]},
                            static_cast<std::uint32_t>(a->input_.size() + a->combined_.size())});
    *out = &a->combined_.back();
  }
  static void GLAPIENTRY error(GLenum err, void* self) {
    const GLubyte* s = gluErrorString(err);
    static_cast<GluAnchor*>(self)->error_ =
        std::string("glu: ") + (s ? reinterpret_cast<const char*>(s) : "error");
  }

  GLUtesselator* tess_ = nullptr;
  std::vector<Vertex> input_;  // never resized after construction: GLU keeps pointers
  std::vector<std::size_t> ring_sizes_;
  std::deque<Vertex> combined_;
  std::vector<std::uint32_t> indices_;
  std::string error_;
};

// ---- CGAL ----

using K = CGAL::Epick;
struct FaceInfo {
  int nesting_level = -1;
};
using Vb = CGAL::Triangulation_vertex_base_2<K>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using CdtPlus = CGAL::Constrained_triangulation_plus_2<Cdt>;

// Nesting levels: the faces reachable from `start` without crossing a
// constrained edge get `level`; the constrained edges met on the way are
// queued for the next level.
template <class Tr>
void mark_domain(typename Tr::Face_handle start, int level,
                 std::vector<typename Tr::Edge>& border) {
  if (start->info().nesting_level != -1) return;
  std::vector<typename Tr::Face_handle> stack{start};
  start->info().nesting_level = level;
  while (!stack.empty()) {
    const typename Tr::Face_handle f = stack.back();
    stack.pop_back();
    for (int i = 0; i < 3; ++i) {
      const typename Tr::Face_handle n = f->neighbor(i);
      if (n->info().nesting_level != -1) continue;
      if (f->is_constrained(i)) {
        border.emplace_back(f, i);
      } else {
        n->info().nesting_level = level;
        stack.push_back(n);
      }
    }
  }
}

template <class Tr>
void mark_domains(Tr& cdt) {
  for (auto f : cdt.all_face_handles()) f->info().nesting_level = -1;
  std::vector<typename Tr::Edge> border, next;
  mark_domain<Tr>(cdt.infinite_face(), 0, border);
  for (int level = 1; !border.empty(); ++level) {
    next.clear();
    for (const auto& e : border) mark_domain<Tr>(e.first->neighbor(e.second), level, next);
    border.swap(next);
  }
}

template <class Tr>
class CgalAnchor final : public TessAnchor {
 public:
  explicit CgalAnchor(std::span<const DoubleRing> rings) {
    for (const auto& r : rings) {
      const std::size_t base = points_.size();
      for (const auto& p : r) points_.emplace_back(p.x, p.y);
      for (std::size_t i = 0; i < r.size(); ++i) {
        const std::size_t j = (i + 1) % r.size();
        if (r[i].x != r[j].x || r[i].y != r[j].y) edges_.emplace_back(base + i, base + j);
      }
    }
  }

  TessCounts run() override {
    Tr cdt;
    build(cdt);
    TessCounts c;
    for (auto f : cdt.finite_face_handles()) c.triangles += f->info().nesting_level % 2 == 1;
    c.vertices = cdt.number_of_vertices();
    return c;
  }

  TessTriangles triangles() override {
    Tr cdt;
    build(cdt);
    TessTriangles t;
    std::unordered_map<const void*, std::uint32_t> index;
    for (auto v : cdt.finite_vertex_handles()) {
      index[&*v] = static_cast<std::uint32_t>(t.vertices.size());
      t.vertices.push_back({v->point().x(), v->point().y()});
    }
    for (auto f : cdt.finite_face_handles())
      if (f->info().nesting_level % 2 == 1)
        t.triangles.push_back(
            {index.at(&*f->vertex(0)), index.at(&*f->vertex(1)), index.at(&*f->vertex(2))});
    return t;
  }

 private:
  void build(Tr& cdt) const {
    cdt.insert_constraints(points_.begin(), points_.end(), edges_.begin(), edges_.end());
    mark_domains(cdt);
  }

  std::vector<K::Point_2> points_;
  std::vector<std::pair<std::size_t, std::size_t>> edges_;
};

}  // namespace

std::unique_ptr<TessAnchor> make_glu_anchor(std::span<const DoubleRing> rings,
                                            clipkit::FillRule rule) {
  return std::make_unique<GluAnchor>(rings, rule);
}

std::unique_ptr<TessAnchor> make_cgal_epick_anchor(std::span<const DoubleRing> rings,
                                                   clipkit::FillRule rule, bool crossings) {
  if (rule != clipkit::FillRule::even_odd)
    throw std::invalid_argument("cgal_epick: nesting levels give even-odd only");
  if (crossings) return std::make_unique<CgalAnchor<CdtPlus>>(rings);
  return std::make_unique<CgalAnchor<Cdt>>(rings);
}

std::string glu_version() {
  const GLubyte* s = gluGetString(GLU_VERSION);
  return s ? reinterpret_cast<const char*>(s) : "?";
}

}  // namespace clipkit_bench
