// clipkit render: loads an OBJ mesh (or the built-in scene), shades it from
// a directional light, sends it through the 3D pipeline and writes an image.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "clipkit/core/error.hpp"
#include "clipkit/core/rational.hpp"
#include "clipkit/io/image.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "clipkit/raster/painter.hpp"
#include "clipkit/raster/pipeline.hpp"
#include "clipkit/raster/scene.hpp"
#include "commands.hpp"

namespace clipkit::cli {
namespace {

constexpr const char* kRenderHelp = R"(usage: clipkit render [SCENE.obj|-] -o OUT [options]

Renders a Wavefront OBJ mesh (SCENE.obj, or stdin for '-'; with no SCENE the
built-in scene: a checkered ground, a cube, an icosphere and a torus) with
the 3D pipeline: each face shaded by Lambert's law from one directional
light, transformed by gluPerspective * gluLookAt, clipped to the frustum,
culled, rasterized with a depth test, and written to OUT. OBJ subset: v, vn,
vt (ignored), f with v, v/t, v//n, v/t/n corners and negative indices;
mtllib (.mtl files next to the OBJ) and usemtl: a face's base colour is its
material's diffuse colour Kd (faces without a known material: --color);
o, g, s ignored; faces are drawn as triangle fans (correct for convex
planar faces).

options:
  -o, --output OUT    .png (RGBA), .ppm, .pgm or .pbm (required)
  --size WxH          image size, 1..65536 each, W*H <= 2^28 (default 640x480)
  --camera EX,EY,EZ,TX,TY,TZ,UX,UY,UZ
                      eye, target and up vector (default: the built-in
                      scene's camera; for an OBJ, the target is the centre of
                      its bounding box and the eye lies along (3, 2, 4) from
                      it, far enough for the bounding sphere to fit the view)
  --fov DEG           vertical field of view, 0 < DEG < 180 (default 45)
  --near N, --far F   clip planes, 0 < N < F (default: the bounding sphere's
                      depth range from the eye)
  --cull MODE         back (default) | front | none (counter-clockwise faces
                      are front faces)
  --hsr ALG           hidden surfaces: zbuffer (default: GL_LESS depth test) |
                      painter (exact depth sort, far to near, no depth test)
  --depth FORMAT      depth buffer: float (default) | fixed24 | fixed32 (the
                      painter does not test depth: no effect on its image)
  --shading MODE      gouraud (default: per-vertex colours, OBJ normals or
                      area-weighted face normals) | flat (per-face colours)
  --light X,Y,Z       direction towards the light (default 0.6,1,0.8)
  --ambient A         ambient term, >= 0 (default 0.2)
  --diffuse D         diffuse term, >= 0 (default 0.8)
  --color R,G,B       base colour of OBJ faces without a material (usemtl with a
                      Kd), in [0, 1] (default 0.8,0.8,0.8)
  --background R,G,B[,A]  the clear colour (default 1,1,1,1)
  --jobs N            draw the z-buffer image on N threads (default, and 0:
                      every hardware thread); the image is the same for any N
  --stats             print one line of pipeline counts:
                      polygons=P clipped_away=C culled=U degenerate=D triangles=T
                      and with --hsr painter also pieces=N swaps=S splits=K cycles=Y
                      comparisons=C
  --max-pieces N      with --hsr painter: fail (exit 2) when the depth order
                      needs more than N pieces (default 16 per triangle +
                      65536; interpenetrating triangles are split, and a soup
                      of large ones needs about n^2 pieces)
  --max-comparisons N with --hsr painter: fail when the sort needs more than N
                      polygon comparisons (default 2048 per triangle + 2^28)
  -h, --help          this text

Colour of a vertex or face: base * (ambient + diffuse * max(0, n . l)),
clamped to [0, 1]. Numbers are exact decimals or p/q rationals, rounded to
the nearest double.

example:
  clipkit render -o scene.png
  clipkit render model.obj --size 800x600 --shading flat --cull none -o model.png

exit status: 0 ok (stdout empty unless --stats), 2 bad input or usage (no
image is written, stdout stays empty).
)";

enum class HiddenSurface { zbuffer, painter };

struct RenderSettings {
  int width = 640, height = 480;
  std::string output;
  std::optional<raster::Camera> camera;
  double fov = 45;
  std::optional<double> near, far;
  raster::CullMode cull = raster::CullMode::back;
  HiddenSurface hsr = HiddenSurface::zbuffer;
  raster::DepthFormat depth = raster::DepthFormat::float32;
  raster::ShadeOptions shade;
  raster::Rgba8 background{255, 255, 255, 255};
  bool stats = false;
  raster::DepthSortOptions sort;
};

// Comma-separated numbers (exact decimals or p/q), each rounded to the
// nearest double and required to be finite.
std::vector<double> parse_numbers(std::string_view option, const std::string& text) {
  std::vector<double> v;
  std::string_view rest = text;
  for (;;) {
    const auto comma = rest.find(',');
    const std::string what = "number " + std::to_string(v.size() + 1);
    double d = 0;
    try {
      d = round_to_double(parse_rational(rest.substr(0, comma), what));
    } catch (const InvalidInput& e) {
      throw CliError{std::string(option), e.what()};
    }
    if (!std::isfinite(d))
      throw CliError{std::string(option), what + " is outside the double range"};
    v.push_back(d);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return v;
}

double parse_number(std::string_view option, const std::string& text) {
  const auto v = parse_numbers(option, text);
  if (v.size() != 1)
    throw CliError{std::string(option), "expected one number, got " + std::to_string(v.size())};
  return v[0];
}

raster::Vec3 parse_vec3(std::string_view option, const std::string& text, const char* form) {
  const auto v = parse_numbers(option, text);
  if (v.size() != 3)
    throw CliError{std::string(option), std::string("expected ") + form + ", got " +
                                            std::to_string(v.size()) + " numbers"};
  return {v[0], v[1], v[2]};
}

void parse_size(const std::string& text, RenderSettings& s) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos) throw CliError{"--size", "expected WxH, got '" + excerpt(text) + "'"};
  s.width = static_cast<int>(parse_count("--size", text.substr(0, x), 1, 65536));
  s.height = static_cast<int>(parse_count("--size", text.substr(x + 1), 1, 65536));
  if (static_cast<long long>(s.width) * s.height > (1LL << 28))
    throw CliError{"--size", text + " has more than 2^28 pixels"};
}

raster::Camera parse_camera(const std::string& text) {
  const auto v = parse_numbers("--camera", text);
  if (v.size() != 9)
    throw CliError{"--camera",
                   "expected 9 comma-separated numbers (eye x,y,z, target x,y,z, up x,y,z), got " +
                       std::to_string(v.size())};
  return {{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]}};
}

raster::Rgba8 parse_background(const std::string& text) {
  const auto c = parse_numbers("--background", text);
  if (c.size() != 3 && c.size() != 4)
    throw CliError{"--background",
                   "expected R,G,B or R,G,B,A, got " + std::to_string(c.size()) + " numbers"};
  try {
    return raster::rgba_from_unit(c[0], c[1], c[2], c.size() == 4 ? c[3] : 1.0);
  } catch (const InvalidInput& e) {
    throw CliError{"--background", e.what()};
  }
}

template <class T>
T parse_choice(std::string_view option, const std::string& text,
               std::initializer_list<std::pair<std::string_view, T>> choices) {
  std::string names;
  for (const auto& [name, value] : choices) {
    if (text == name) return value;
    names += (names.empty() ? "" : ", ") + std::string(name);
  }
  throw CliError{std::string(option), "unknown value '" + excerpt(text) + "' (" + names + ")"};
}

RenderSettings parse_settings(const ParsedArgs& a) {
  RenderSettings s;
  if (!a.has("output")) throw CliError{"render", "-o OUT (.png, .ppm, .pgm or .pbm) is required"};
  s.output = a.get("output", "");
  try {
    io::image_format_for_path(s.output);
  } catch (const InvalidInput& e) {
    throw CliError{"-o", e.what()};
  }
  if (a.has("size")) parse_size(a.get("size", ""), s);
  if (a.has("camera")) s.camera = parse_camera(a.get("camera", ""));
  if (a.has("fov")) {
    s.fov = parse_number("--fov", a.get("fov", ""));
    if (!(s.fov > 0 && s.fov < 180))
      throw CliError{"--fov", "expected degrees in (0, 180), got " + a.get("fov", "")};
  }
  if (a.has("near")) s.near = parse_number("--near", a.get("near", ""));
  if (a.has("far")) s.far = parse_number("--far", a.get("far", ""));
  if (s.near && !(*s.near > 0)) throw CliError{"--near", "must be > 0"};
  if (s.far && !(*s.far > 0)) throw CliError{"--far", "must be > 0"};
  if (s.near && s.far && !(*s.near < *s.far))
    throw CliError{"--far", "must be greater than --near"};
  if (a.has("cull"))
    s.cull = parse_choice<raster::CullMode>("--cull", a.get("cull", ""),
                                            {{"back", raster::CullMode::back},
                                             {"front", raster::CullMode::front},
                                             {"none", raster::CullMode::none}});
  if (a.has("hsr"))
    s.hsr = parse_choice<HiddenSurface>(
        "--hsr", a.get("hsr", ""),
        {{"zbuffer", HiddenSurface::zbuffer}, {"painter", HiddenSurface::painter}});
  if (a.has("depth"))
    s.depth = parse_choice<raster::DepthFormat>("--depth", a.get("depth", ""),
                                                {{"float", raster::DepthFormat::float32},
                                                 {"fixed24", raster::DepthFormat::fixed24},
                                                 {"fixed32", raster::DepthFormat::fixed32}});
  if (a.has("shading"))
    s.shade.shading = parse_choice<raster::Shading>(
        "--shading", a.get("shading", ""),
        {{"gouraud", raster::Shading::gouraud}, {"flat", raster::Shading::flat}});
  if (a.has("light")) {
    s.shade.light.direction = parse_vec3("--light", a.get("light", ""), "X,Y,Z");
    if (raster::unit_or_zero(s.shade.light.direction) == raster::Vec3{0, 0, 0})
      throw CliError{"--light", "the direction must not be zero"};
  }
  if (a.has("ambient")) {
    s.shade.light.ambient = parse_number("--ambient", a.get("ambient", ""));
    if (!(s.shade.light.ambient >= 0)) throw CliError{"--ambient", "must be >= 0"};
  }
  if (a.has("diffuse")) {
    s.shade.light.diffuse = parse_number("--diffuse", a.get("diffuse", ""));
    if (!(s.shade.light.diffuse >= 0)) throw CliError{"--diffuse", "must be >= 0"};
  }
  if (a.has("color")) {
    s.shade.base = parse_vec3("--color", a.get("color", ""), "R,G,B");
    for (double c : s.shade.base)
      if (!(c >= 0 && c <= 1))
        throw CliError{"--color", "component " + format_double(c) + " is not in [0, 1]"};
  }
  if (a.has("background")) s.background = parse_background(a.get("background", ""));
  if (a.has("max-pieces"))
    s.sort.max_pieces =
        static_cast<std::size_t>(parse_count("--max-pieces", a.get("max-pieces", ""), 1, 1L << 40));
  if (a.has("max-comparisons"))
    s.sort.max_comparisons = static_cast<std::uint64_t>(
        parse_count("--max-comparisons", a.get("max-comparisons", ""), 1, 1L << 62));
  s.stats = a.flag("stats");
  return s;
}

// An InvalidInput from parse_obj, "NAME:LINE: column C: why", as the CLI
// error "NAME:LINE" / "column C: why".
CliError obj_error(const std::string& name, const InvalidInput& e) {
  const std::string m = e.what();
  if (m.rfind(name + ":", 0) == 0) {
    const auto sep = m.find(": ", name.size() + 1);
    if (sep != std::string::npos) return CliError{m.substr(0, sep), m.substr(sep + 2)};
  }
  return error_at(name, e);
}

double dot(const raster::Vec3& a, const raster::Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The camera that frames a bounding sphere (centre c, radius rho): looking
// at c from along (3, 2, 4), at the distance where the sphere fits both
// the vertical and the horizontal field of view.
raster::Camera framing_camera(const raster::Vec3& c, double rho, double fovy, double aspect) {
  const double half_y = fovy * std::numbers::pi / 360.0;
  const double half_x = std::atan(aspect * std::tan(half_y));
  const double d = rho / std::sin(std::min(half_y, half_x));
  const raster::Vec3 dir = raster::unit_or_zero({3, 2, 4});
  return {{c[0] + d * dir[0], c[1] + d * dir[1], c[2] + d * dir[2]}, c, {0, 1, 0}};
}

}  // namespace

int run_render(const std::vector<std::string>& raw_args, std::string& out) {
  std::vector<std::string> args;
  for (const auto& x : raw_args) args.push_back(x == "-o" ? "--output" : x);
  const ParsedArgs a = parse_args("render", args,
                                  {{"output", true},
                                   {"size", true},
                                   {"camera", true},
                                   {"fov", true},
                                   {"near", true},
                                   {"far", true},
                                   {"cull", true},
                                   {"hsr", true},
                                   {"depth", true},
                                   {"shading", true},
                                   {"light", true},
                                   {"ambient", true},
                                   {"diffuse", true},
                                   {"color", true},
                                   {"background", true},
                                   {"max-pieces", true},
                                   {"max-comparisons", true},
                                   {"jobs", true},
                                   {"stats", false}});
  if (a.help) {
    out = kRenderHelp;
    return 0;
  }
  if (a.positional.size() > 1)
    throw CliError{"render",
                   "expected at most one scene file, got " + std::to_string(a.positional.size())};
  const RenderSettings s = parse_settings(a);

  // The scene.
  raster::Mesh mesh;
  std::optional<raster::Camera> default_camera;
  std::string scene_name = "built-in scene";
  if (a.positional.empty()) {
    mesh = raster::builtin_scene();
    default_camera = raster::builtin_camera();
  } else {
    const std::string& path = a.positional[0];
    const std::string name = path == "-" ? "stdin" : path;
    scene_name = name;
    const std::string text = read_input(path);
    try {
      mesh = raster::parse_obj(text, name, raster::mtl_files_next_to(path));
    } catch (const InvalidInput& e) {
      throw obj_error(name, e);
    }
    if (mesh.faces.empty()) throw CliError{name, "no faces to render"};
  }

  // The camera and the clip planes: defaults from the bounding sphere.
  const auto box = raster::bounding_box(mesh);
  const raster::Vec3 centre{(box[0][0] + box[1][0]) / 2, (box[0][1] + box[1][1]) / 2,
                            (box[0][2] + box[1][2]) / 2};
  double rho = std::hypot(box[1][0] - box[0][0], box[1][1] - box[0][1], box[1][2] - box[0][2]) / 2;
  if (!(rho > 0) || !std::isfinite(rho)) rho = 1;
  const double aspect = static_cast<double>(s.width) / s.height;
  const raster::Camera cam =
      s.camera ? *s.camera
               : (default_camera ? *default_camera : framing_camera(centre, rho, s.fov, aspect));
  raster::Mat4 view;
  try {
    view = raster::look_at(cam.eye, cam.target, cam.up);
  } catch (const InvalidInput& e) {
    if (s.camera) throw CliError{"--camera", e.what()};
    throw CliError{scene_name, std::string("cannot frame the scene: ") + e.what()};
  }
  // Depth of the sphere's centre along the view direction, +- rho; a little
  // slack so that rounding does not clip the nearest or farthest point.
  const raster::Vec3 fwd = raster::unit_or_zero(
      {cam.target[0] - cam.eye[0], cam.target[1] - cam.eye[1], cam.target[2] - cam.eye[2]});
  const double depth_c =
      dot({centre[0] - cam.eye[0], centre[1] - cam.eye[1], centre[2] - cam.eye[2]}, fwd);
  const double far = s.far ? *s.far : (depth_c + rho > 0 ? (depth_c + rho) * 1.001 : 1.0);
  const double near = s.near ? *s.near : std::max((depth_c - rho) * 0.999, far * 1e-3);
  if (!(near < far))
    throw CliError{s.near ? "--near" : "--far", "the near plane " + format_double(near) +
                                                    " must be closer than the far plane " +
                                                    format_double(far)};

  raster::PipelineOptions po;
  try {
    po.mvp = raster::perspective(s.fov, aspect, near, far) * view;
  } catch (const InvalidInput& e) {
    throw CliError{"render", e.what()};
  }
  po.viewport = {0, 0, s.width, s.height, 0.0, 1.0};
  po.cull = s.cull;
  po.draw.threads = parse_jobs(a);

  raster::ShadedMesh shaded;
  try {
    shaded = raster::shade(mesh, s.shade);
  } catch (const InvalidInput& e) {
    throw CliError{scene_name, e.what()};
  }

  raster::Framebuffer fb(s.width, s.height, s.depth);
  fb.clear(s.background);
  fb.clear_depth_far();
  raster::PipelineStats st;
  raster::DepthSortStats sort;
  try {
    if (s.hsr == HiddenSurface::painter) {
      // The same window-space triangles, painted far to near with no depth test.
      const raster::AssembledTriangles tri =
          raster::assemble_triangles(shaded.positions, shaded.colors, shaded.polygons, po);
      st = tri.stats;
      raster::draw_painter(fb, tri.vertices, tri.indices, po.draw, &sort, s.sort);
    } else {
      st = raster::draw_polygons(fb, shaded.positions, shaded.colors, shaded.polygons, po);
    }
  } catch (const InvalidInput& e) {
    throw CliError{scene_name, e.what()};  // e.g. coordinates beyond the pipeline's range
  }
  try {
    io::write_image(s.output, fb);
  } catch (const InvalidInput& e) {
    throw image_error(s.output, e);
  }
  if (s.stats)
    out = "polygons=" + std::to_string(st.polygons) +
          " clipped_away=" + std::to_string(st.clipped_away) +
          " culled=" + std::to_string(st.culled) + " degenerate=" + std::to_string(st.degenerate) +
          " triangles=" + std::to_string(st.triangles) +
          (s.hsr == HiddenSurface::painter
               ? " pieces=" + std::to_string(sort.output) + " swaps=" + std::to_string(sort.swaps) +
                     " splits=" + std::to_string(sort.splits) +
                     " cycles=" + std::to_string(sort.cycles) +
                     " comparisons=" + std::to_string(sort.comparisons)
               : std::string()) +
          "\n";
  return 0;
}

}  // namespace clipkit::cli
