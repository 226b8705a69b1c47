// Cairo and OSMesa (llvmpipe) anchors of the rasterization workloads (see
// raster_anchors.hpp). The only translation unit with their headers.
//
// GL entry points come from OSMesaGetProcAddress: the GL functions libGL
// exports dispatch through GLVND's current context, which OSMesa does not set,
// so calling them directly would draw nothing.
#include "raster_anchors.hpp"

#include <GL/osmesa.h>
#include <cairo.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <GL/glext.h>

namespace clipkit_bench {

// ---- Cairo ----

struct CairoFill::Impl {
  int width = 0, height = 0;
  std::vector<clipkit::Point2<double>> path;  // y already flipped
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
};

CairoFill::CairoFill(int width, int height, std::span<const clipkit::Point2<double>> ring)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.width = width;
  s.height = height;
  s.path.reserve(ring.size());
  for (const auto& p : ring) s.path.push_back({p.x, static_cast<double>(height) - p.y});
  s.surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  if (cairo_surface_status(s.surface) != CAIRO_STATUS_SUCCESS) {
    const std::string msg = cairo_status_to_string(cairo_surface_status(s.surface));
    cairo_surface_destroy(s.surface);
    throw std::runtime_error("cairo_image_surface_create: " + msg);
  }
  s.cr = cairo_create(s.surface);
  if (cairo_status(s.cr) != CAIRO_STATUS_SUCCESS) {
    const std::string msg = cairo_status_to_string(cairo_status(s.cr));
    cairo_destroy(s.cr);
    cairo_surface_destroy(s.surface);
    throw std::runtime_error("cairo_create: " + msg);
  }
  cairo_set_antialias(s.cr, CAIRO_ANTIALIAS_NONE);
  cairo_set_fill_rule(s.cr, CAIRO_FILL_RULE_WINDING);
  cairo_set_source_rgba(s.cr, 1.0, 0.4, 0.2, 1.0);  // opaque
}

CairoFill::~CairoFill() {
  cairo_destroy(impl_->cr);
  cairo_surface_destroy(impl_->surface);
}

void CairoFill::fill() {
  Impl& s = *impl_;
  cairo_new_path(s.cr);
  if (s.path.empty()) return;
  cairo_move_to(s.cr, s.path[0].x, s.path[0].y);
  for (std::size_t i = 1; i < s.path.size(); ++i) cairo_line_to(s.cr, s.path[i].x, s.path[i].y);
  cairo_close_path(s.cr);
  cairo_fill(s.cr);
}

std::vector<std::uint8_t> CairoFill::coverage() {
  Impl& s = *impl_;
  cairo_surface_flush(s.surface);
  unsigned char* data = cairo_image_surface_get_data(s.surface);
  const int stride = cairo_image_surface_get_stride(s.surface);
  std::memset(data, 0, static_cast<std::size_t>(stride) * static_cast<std::size_t>(s.height));
  cairo_surface_mark_dirty(s.surface);
  fill();
  if (cairo_status(s.cr) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cairo_fill: ") +
                             cairo_status_to_string(cairo_status(s.cr)));
  cairo_surface_flush(s.surface);
  std::vector<std::uint8_t> out(static_cast<std::size_t>(s.width) *
                                static_cast<std::size_t>(s.height));
  for (int r = 0; r < s.height; ++r) {  // r: Cairo's row, top first
    const auto* row = reinterpret_cast<const std::uint32_t*>(
        data + static_cast<std::size_t>(r) * static_cast<std::size_t>(stride));
    std::uint8_t* dst =
        out.data() + static_cast<std::size_t>(s.height - 1 - r) * static_cast<std::size_t>(s.width);
    for (int i = 0; i < s.width; ++i) dst[i] = row[i] != 0 ? 1 : 0;
  }
  return out;
}

std::string CairoFill::version() {
  return cairo_version_string();
}

// ---- OSMesa / llvmpipe ----

namespace {

// The GL entry points used, resolved once through OSMesaGetProcAddress (a
// current context is not needed for that). GL 1.1 functions have no PFN
// typedefs: their types come from gl.h's declarations (never called).
struct Gl {
  decltype(&::glClearColor) ClearColor;
  decltype(&::glClearDepth) ClearDepth;
  decltype(&::glClear) Clear;
  decltype(&::glViewport) Viewport;
  decltype(&::glMatrixMode) MatrixMode;
  decltype(&::glLoadIdentity) LoadIdentity;
  decltype(&::glOrtho) Ortho;
  decltype(&::glEnable) Enable;
  decltype(&::glDisable) Disable;
  decltype(&::glDepthFunc) DepthFunc;
  decltype(&::glShadeModel) ShadeModel;
  decltype(&::glEnableClientState) EnableClientState;
  decltype(&::glVertexPointer) VertexPointer;
  decltype(&::glColorPointer) ColorPointer;
  decltype(&::glDrawArrays) DrawArrays;
  decltype(&::glFinish) Finish;
  decltype(&::glGetError) GetError;
  decltype(&::glGetString) GetString;
  decltype(&::glLoadTransposeMatrixd) LoadTransposeMatrixd;
  decltype(&::glCullFace) CullFace;
  decltype(&::glFrontFace) FrontFace;
  decltype(&::glDrawElements) DrawElements;
  PFNGLGENBUFFERSPROC GenBuffers;
  PFNGLBINDBUFFERPROC BindBuffer;
  PFNGLBUFFERDATAPROC BufferData;
  PFNGLDELETEBUFFERSPROC DeleteBuffers;
};

template <class F>
void resolve(F& f, const char* name) {
  OSMESAproc p = OSMesaGetProcAddress(name);
  if (p == nullptr)
    throw std::runtime_error(std::string("OSMesaGetProcAddress(") + name + ") failed");
  f = reinterpret_cast<F>(p);
}

const Gl& gl() {
  static const Gl g = [] {
    Gl t{};
    resolve(t.ClearColor, "glClearColor");
    resolve(t.ClearDepth, "glClearDepth");
    resolve(t.Clear, "glClear");
    resolve(t.Viewport, "glViewport");
    resolve(t.MatrixMode, "glMatrixMode");
    resolve(t.LoadIdentity, "glLoadIdentity");
    resolve(t.Ortho, "glOrtho");
    resolve(t.Enable, "glEnable");
    resolve(t.Disable, "glDisable");
    resolve(t.DepthFunc, "glDepthFunc");
    resolve(t.ShadeModel, "glShadeModel");
    resolve(t.EnableClientState, "glEnableClientState");
    resolve(t.VertexPointer, "glVertexPointer");
    resolve(t.ColorPointer, "glColorPointer");
    resolve(t.DrawArrays, "glDrawArrays");
    resolve(t.Finish, "glFinish");
    resolve(t.GetError, "glGetError");
    resolve(t.GetString, "glGetString");
    resolve(t.LoadTransposeMatrixd, "glLoadTransposeMatrixd");
    resolve(t.CullFace, "glCullFace");
    resolve(t.FrontFace, "glFrontFace");
    resolve(t.DrawElements, "glDrawElements");
    resolve(t.GenBuffers, "glGenBuffers");
    resolve(t.BindBuffer, "glBindBuffer");
    resolve(t.BufferData, "glBufferData");
    resolve(t.DeleteBuffers, "glDeleteBuffers");
    return t;
  }();
  return g;
}

void check_gl(const char* what) {
  const GLenum e = gl().GetError();
  if (e != GL_NO_ERROR)
    throw std::runtime_error(std::string("llvmpipe: ") + what + ": GL error 0x" + [e] {
      char buf[16];
      std::snprintf(buf, sizeof buf, "%04x", static_cast<unsigned>(e));
      return std::string(buf);
    }());
}

}  // namespace

// One OSMesa context on an RGBA8 buffer (bottom row first, OSMESA_Y_UP)
// with the state both GL anchors share, and their interleaved GlVertex
// array in a vertex buffer.
struct GlContext {
  int width = 0, height = 0;
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> buffer;

  void make_current() {
    if (OSMesaGetCurrentContext() == ctx) return;
    if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, width, height))
      throw std::runtime_error("OSMesaMakeCurrent failed");
  }

  // Creates the context (the first one in the process sets LP_NUM_THREADS=0
  // and GALLIUM_DRIVER=llvmpipe unless set) and makes it current: viewport,
  // depth test GL_LESS, no dithering, no blending, smooth shading, clear to
  // (0, 0, 0, 0) and depth 1. The caller sets the matrices (and destroys the
  // context if its own set-up throws).
  void create(int w, int h) {
    // Read by Mesa when its first context is created; 0 = no rasterizer threads.
    setenv("LP_NUM_THREADS", "0", 0);
    setenv("GALLIUM_DRIVER", "llvmpipe", 0);
    width = w;
    height = h;
    buffer.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (ctx == nullptr) throw std::runtime_error("OSMesaCreateContextExt failed");
    try {
      make_current();
      const Gl& g = gl();
      g.Viewport(0, 0, w, h);
      g.Enable(GL_DEPTH_TEST);
      g.DepthFunc(GL_LESS);
      g.Disable(GL_DITHER);
      g.Disable(GL_BLEND);
      g.ShadeModel(GL_SMOOTH);
      g.ClearColor(0, 0, 0, 0);
      g.ClearDepth(1.0);
    } catch (...) {
      OSMesaDestroyContext(ctx);
      throw;
    }
  }

  // Uploads the vertices into buffer vbo (GL_STATIC_DRAW) and points the
  // vertex and colour arrays at it.
  void upload_vertices(GLuint vbo, std::span<const GlVertex> vertices) {
    static_assert(sizeof(GlVertex) == 16, "GlVertex: 3 floats and 4 bytes, interleaved");
    const Gl& g = gl();
    g.BindBuffer(GL_ARRAY_BUFFER, vbo);
    g.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size_bytes()), vertices.data(),
                 GL_STATIC_DRAW);
    g.EnableClientState(GL_VERTEX_ARRAY);
    g.EnableClientState(GL_COLOR_ARRAY);
    g.VertexPointer(3, GL_FLOAT, sizeof(GlVertex), nullptr);
    g.ColorPointer(4, GL_UNSIGNED_BYTE, sizeof(GlVertex),
                   reinterpret_cast<const void*>(offsetof(GlVertex, r)));
  }

  // Deletes the buffers (when the context can be made current) and the context.
  void destroy(GLsizei n, const GLuint* buffers) {
    if (OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, width, height))
      gl().DeleteBuffers(n, buffers);
    OSMesaDestroyContext(ctx);
  }

  // glClear of colour and depth (context made current first).
  void clear() {
    make_current();
    gl().Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
};

struct LlvmpipeTriangles::Impl {
  GlContext c;
  GLsizei count = 0;
  GLuint vbo = 0;
};

LlvmpipeTriangles::LlvmpipeTriangles(int width, int height, std::span<const GlVertex> vertices)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.count = static_cast<GLsizei>(vertices.size());
  s.c.create(width, height);
  try {
    const Gl& g = gl();
    g.MatrixMode(GL_PROJECTION);
    g.LoadIdentity();
    g.Ortho(0, width, 0, height, 0, -1);  // z_window = z
    g.MatrixMode(GL_MODELVIEW);
    g.LoadIdentity();
    g.GenBuffers(1, &s.vbo);
    s.c.upload_vertices(s.vbo, vertices);
    check_gl("set-up");
  } catch (...) {
    OSMesaDestroyContext(s.c.ctx);
    throw;
  }
}

LlvmpipeTriangles::~LlvmpipeTriangles() {
  impl_->c.destroy(1, &impl_->vbo);
}

void LlvmpipeTriangles::draw() {
  Impl& s = *impl_;
  s.c.clear();
  gl().DrawArrays(GL_TRIANGLES, 0, s.count);
  gl().Finish();
}

std::vector<std::uint8_t> LlvmpipeTriangles::picture() {
  draw();
  check_gl("draw");
  return impl_->c.buffer;
}

std::string LlvmpipeTriangles::renderer() const {
  impl_->c.make_current();
  const GLubyte* r = gl().GetString(GL_RENDERER);
  return r != nullptr ? reinterpret_cast<const char*>(r) : "?";
}

struct LlvmpipeMesh::Impl {
  GlContext c;
  GLsizei count = 0;
  GLuint buffers[2] = {0, 0};  // vertices, indices
};

LlvmpipeMesh::LlvmpipeMesh(int width, int height, const double (&mvp)[16], bool cull_back,
                           std::span<const GlVertex> vertices,
                           std::span<const std::uint32_t> indices)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.count = static_cast<GLsizei>(indices.size());
  s.c.create(width, height);
  try {
    const Gl& g = gl();
    g.MatrixMode(GL_PROJECTION);
    g.LoadTransposeMatrixd(mvp);
    g.MatrixMode(GL_MODELVIEW);
    g.LoadIdentity();
    if (cull_back) {
      g.Enable(GL_CULL_FACE);
      g.CullFace(GL_BACK);
      g.FrontFace(GL_CCW);
    }
    g.GenBuffers(2, s.buffers);
    s.c.upload_vertices(s.buffers[0], vertices);
    g.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.buffers[1]);
    g.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size_bytes()),
                 indices.data(), GL_STATIC_DRAW);
    check_gl("mesh set-up");
  } catch (...) {
    OSMesaDestroyContext(s.c.ctx);
    throw;
  }
}

LlvmpipeMesh::~LlvmpipeMesh() {
  impl_->c.destroy(2, impl_->buffers);
}

void LlvmpipeMesh::draw() {
  Impl& s = *impl_;
  s.c.clear();
  gl().DrawElements(GL_TRIANGLES, s.count, GL_UNSIGNED_INT, nullptr);
  gl().Finish();
}

std::vector<std::uint8_t> LlvmpipeMesh::picture() {
  draw();
  check_gl("mesh draw");
  return impl_->c.buffer;
}

}  // namespace clipkit_bench
