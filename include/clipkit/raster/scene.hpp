// The scene side of the 3D pipeline: triangle / polygon meshes, a Wavefront
// OBJ subset, mesh generators, a built-in demo scene, and flat or Gouraud
// shading from one directional light, producing the inputs of
// raster::draw_polygons (pipeline.hpp).
//
// OBJ SUBSET (parse_obj). One statement per line, tokens separated by
// blanks, '#' starts a comment (anywhere on a line). Statements:
//   v x y z [w]     a position; with w (finite, non-zero) it is (x, y, z) / w
//   vn x y z        a normal (any non-zero length; normalized when shading)
//   vt u [v [w]]    a texture coordinate: checked and counted, otherwise ignored
//   f c1 c2 c3 ...  a face of >= 3 corners, each `v`, `v/t`, `v//n` or `v/t/n`;
//                   indices 1-based, or negative: relative to the elements
//                   defined so far (-1 = the last one); every corner of a
//                   face gives a normal or none does
//   mtllib F1 [F2 ...]  material libraries (.mtl, see parse_mtl), read through
//                   the MtlReader given to parse_obj (load_obj and the CLI:
//                   the files next to the .obj); a library that cannot be
//                   read defines no material
//   usemtl NAME     the following faces get material NAME's diffuse colour
//                   (Kd) as their base colour; a name that no library read
//                   so far defines with a Kd, and faces before any usemtl,
//                   get ShadeOptions::base (Mesh::kBaseMaterial)
//   o g s           ignored (with their arguments)
// Anything else (l, p, curves, a v with 6 numbers, ...) and every malformed
// statement is an InvalidInput "NAME:LINE: column C: why". Numbers are
// decimal (C locale, optional sign and exponent) and must be finite.
//
// FACES are kept as given (no triangulation). draw_polygons clips each one
// and draws the clipped polygon as a triangle fan from its first vertex, so
// a face is drawn correctly iff it is convex and planar; a non-convex face
// is drawn as that fan (covering the wrong region), a non-planar face as
// the fan's triangles (one of the possible triangulations), with one
// normal (Newell's, a best-fit plane) for flat shading.
//
// NORMALS. A face's normal is Newell's vector
//   N = sum_i (p_i - c) x (p_{i+1} - c)   (c any point; clipkit uses p_0),
// twice the vector area of the polygon: exact direction for a planar
// polygon, a best-fit direction otherwise, zero for a degenerate face
// (shaded with the ambient term only). Gouraud vertex normals are the OBJ
// normals when the face has them, else the sum of the Newell vectors of
// the faces around the position (area-weighted), normalized.
//
// LAMBERT. c = base * (ambient + diffuse * max(0, n . l)), each component
// clamped to [0, 1], alpha 1; n and l unit vectors, l towards the light.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace clipkit::raster {

using Vec3 = std::array<double, 3>;

struct Mesh {
  struct Face {
    std::vector<std::uint32_t> v;  // indices into positions, >= 3
    std::vector<std::uint32_t> n;  // indices into normals: empty or v.size()
    std::uint32_t material = 0;    // index into materials (ignored when it is empty)
  };
  // Face::material of a face that takes ShadeOptions::base.
  static constexpr std::uint32_t kBaseMaterial = 0xFFFFFFFFu;
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<Face> faces;
  std::vector<Vec3> materials;  // base colours (RGB in [0, 1]); empty: ShadeOptions::base
};

// InvalidInput (naming the face, corner or element) unless every index is in
// range, every face has >= 3 corners and 0 or v.size() normal indices, every
// number is finite and every material component is in [0, 1].
void validate(const Mesh& mesh);

// The text of the material library named `name` (as written after mtllib),
// or nullopt when there is none.
using MtlReader = std::function<std::optional<std::string>(std::string_view name)>;

// The OBJ subset above. name_for_errors prefixes every message. Without a
// reader, mtllib defines no materials (every face takes the base colour).
Mesh parse_obj(std::string_view text, std::string_view name_for_errors,
               const MtlReader& read_mtl = {});
// Reads the file (InvalidInput "PATH: cannot open: ..." on failure) and
// parses it, its material libraries read from the directory of `path`.
Mesh load_obj(const std::string& path);
// The MtlReader of load_obj: libraries are files relative to the directory
// of `obj_path` (the current directory for a bare name or "-").
MtlReader mtl_files_next_to(const std::string& obj_path);

// A material library (.mtl), the subset clipkit uses: `newmtl NAME` starts a
// material, `Kd r g b` (or `Kd r`, grey) sets its diffuse colour, each
// component a decimal in [0, 1]; '#' starts a comment; every other
// statement (Ka, Ks, Ns, d, Tr, illum, map_Kd, ...) is ignored. The
// materials that have a Kd, in order (a name defined again replaces the
// earlier one when looked up). InvalidInput "NAME:LINE: column C: why" for
// a malformed newmtl or Kd (a Kd before any newmtl, Kd spectral / xyz).
std::vector<std::pair<std::string, Vec3>> parse_mtl(std::string_view text,
                                                    std::string_view name_for_errors);

// Generators: closed, every face counter-clockwise seen from outside, with
// outward unit normals per vertex (Face::n == Face::v), material 0.
//
// A torus around the y axis through the origin: rings segments around the
// axis (main radius R), sides around the tube (tube radius r); 2 * rings *
// sides triangles, rings * sides positions. 3 <= rings, sides <= 4096,
// 0 < r < R, finite.
Mesh make_torus(int rings, int sides, double R, double r);
// The unit icosphere: the icosahedron with each triangle split into 4,
// subdivisions times (0 .. 8), new vertices pushed to the sphere;
// 20 * 4^s triangles, 10 * 4^s + 2 positions.
Mesh make_sphere(int subdivisions);
// The cube [-h, h]^3 (h > 0, finite): 6 quads, one normal per face (so
// Gouraud shading keeps it faceted).
Mesh make_cube(double half_size);

// Appends part to into, positions scaled by s then translated by t
// (normals kept: a uniform scale s > 0 does not change them), every face
// of part given a new material of base colour rgb.
void append_mesh(Mesh& into, const Mesh& part, double s, const Vec3& t, const Vec3& rgb);

// A small deterministic scene, y up, resting on y = 0: an 8 x 8 checkered
// ground (two materials, 64 quads, facing +y) from -4 to 4 in x and z, a
// cube, an icosphere and a torus. Seen well from builtin_camera().
Mesh builtin_scene();
struct Camera {
  Vec3 eye, target, up;
};
Camera builtin_camera();

enum class Shading : std::uint8_t { flat, gouraud };

struct Light {
  Vec3 direction{0.6, 1.0, 0.8};  // towards the light, any non-zero finite length
  double ambient = 0.2;           // >= 0, finite
  double diffuse = 0.8;           // >= 0, finite
};

struct ShadeOptions {
  Shading shading = Shading::gouraud;
  Light light;
  Vec3 base{0.8, 0.8, 0.8};  // the base colour of a mesh without materials
};

// The inputs of draw_polygons: one polygon per mesh face, in face order.
struct ShadedMesh {
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<float, 4>> colors;  // RGBA in [0, 1], alpha 1
  std::vector<std::vector<std::uint32_t>> polygons;
};

// Lambert's c = base * (ambient + diffuse * max(0, n . l)) per component,
// clamped to [0, 1]; n and l unit (or n zero: ambient only).
std::array<float, 4> lambert(const Vec3& base, const Vec3& n, const Vec3& l, double ambient,
                             double diffuse);

// Newell's vector of a polygon (see above): not normalized, zero when degenerate.
Vec3 newell_normal(std::span<const Vec3> positions, std::span<const std::uint32_t> face);

// v / |v|, or zero when v is zero (or too small to normalize).
Vec3 unit_or_zero(const Vec3& v);

// flat: every face gets its own copies of its vertices, all of the colour
// of its Newell normal. gouraud: one vertex per distinct (position, normal,
// material) with the colour of its vertex normal (see above). Validates
// the mesh and the options first (InvalidInput).
ShadedMesh shade(const Mesh& mesh, const ShadeOptions& options);

// The axis-aligned bounding box of the positions used by faces (all
// positions when there are no faces); {lo, hi}. InvalidInput when empty.
std::array<Vec3, 2> bounding_box(const Mesh& mesh);

}  // namespace clipkit::raster
