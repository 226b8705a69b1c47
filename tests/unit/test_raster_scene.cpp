// The scene side of the 3D pipeline: the OBJ subset, the generators, the
// built-in scene, flat and Gouraud shading, and a shaded cube through the
// pipeline.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "clipkit/core/error.hpp"
#include "clipkit/raster/pipeline.hpp"
#include "clipkit/raster/scene.hpp"

namespace ck = clipkit;
namespace raster = clipkit::raster;
using raster::Mesh;
using raster::Vec3;

namespace {

// The InvalidInput message of parse_obj(text, "scene.obj"), or "" if it parses.
std::string obj_error(const std::string& text) {
  try {
    raster::parse_obj(text, "scene.obj");
  } catch (const ck::InvalidInput& e) {
    return e.what();
  }
  return "";
}

double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double length(const Vec3& a) {
  return std::sqrt(dot(a, a));
}

// Closed and consistently oriented: every directed edge occurs once and
// its reverse once, so every edge is shared by exactly two faces that run
// along it in opposite directions.
::testing::AssertionResult closed_and_oriented(const Mesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& f : m.faces)
    for (std::size_t i = 0; i < f.v.size(); ++i) ++directed[{f.v[i], f.v[(i + 1) % f.v.size()]}];
  for (const auto& [e, count] : directed) {
    if (count != 1)
      return ::testing::AssertionFailure()
             << "edge " << e.first << "->" << e.second << " occurs " << count << " times";
    if (!directed.count({e.second, e.first}))
      return ::testing::AssertionFailure()
             << "edge " << e.first << "->" << e.second << " has no opposite edge";
  }
  return ::testing::AssertionSuccess();
}

std::size_t edge_count(const Mesh& m) {
  std::size_t corners = 0;
  for (const auto& f : m.faces) corners += f.v.size();
  return corners / 2;
}

// Every face's Newell vector agrees with every one of its corner normals
// (the generators' normals are outward), and the normals are unit.
::testing::AssertionResult faces_follow_normals(const Mesh& m) {
  for (std::size_t k = 0; k < m.faces.size(); ++k) {
    const auto& f = m.faces[k];
    if (f.n.size() != f.v.size()) return ::testing::AssertionFailure() << "face " << k << " n";
    const Vec3 nf = raster::newell_normal(m.positions, f.v);
    for (const auto n : f.n) {
      if (std::fabs(length(m.normals[n]) - 1) > 1e-12)
        return ::testing::AssertionFailure() << "normal " << n << " is not unit";
      if (!(dot(nf, m.normals[n]) > 0))
        return ::testing::AssertionFailure() << "face " << k << " runs against normal " << n;
    }
  }
  return ::testing::AssertionSuccess();
}

using Colour = std::tuple<int, int, int, int>;

std::set<Colour> colours(const raster::Framebuffer& fb) {
  std::set<Colour> s;
  for (const auto& c : fb.colors()) s.insert({c.r, c.g, c.b, c.a});
  return s;
}

raster::PipelineOptions corner_view(int size, raster::CullMode cull) {
  raster::PipelineOptions o;
  o.mvp = raster::perspective(40, 1, 0.5, 50) * raster::look_at({4, 5, 6}, {0, 0, 0}, {0, 1, 0});
  o.viewport = {0, 0, size, size, 0, 1};
  o.cull = cull;
  return o;
}

// Issue 17: usemtl takes the diffuse colour (Kd) of the material libraries
// (mtllib) as the face's base colour; unknown names and faces before any
// usemtl take ShadeOptions::base.
TEST(SceneObj, UsemtlTakesTheMaterialsDiffuseColour) {
  const raster::MtlReader libs = [](std::string_view name) -> std::optional<std::string> {
    if (name == "a.mtl")
      return std::string(
          "# colours\nnewmtl red\nKa 0 0 0\nKd 1 0 0\n"
          "newmtl grey\nKd 0.5\nnewmtl bare\nNs 10\n");
    return std::nullopt;
  };
  const Mesh m = raster::parse_obj(
      "mtllib missing.mtl a.mtl\n"
      "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
      "f 1 2 3\n"
      "usemtl red\nf 1 2 3\n"
      "usemtl grey\nf 1 2 3\n"
      "usemtl bare\nf 1 2 3\n"
      "usemtl red\nf 1 2 3\n",
      "scene.obj", libs);
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.materials[0], (Vec3{1, 0, 0}));
  EXPECT_EQ(m.materials[1], (Vec3{0.5, 0.5, 0.5}));
  ASSERT_EQ(m.faces.size(), 5u);
  EXPECT_EQ(m.faces[0].material, Mesh::kBaseMaterial);
  EXPECT_EQ(m.faces[1].material, 0u);
  EXPECT_EQ(m.faces[2].material, 1u);
  EXPECT_EQ(m.faces[3].material, Mesh::kBaseMaterial);
  EXPECT_EQ(m.faces[4].material, 0u);
  EXPECT_NO_THROW(raster::validate(m));
  raster::ShadeOptions o;
  o.shading = raster::Shading::flat;
  o.base = {0, 0, 1};
  o.light.ambient = 1;
  o.light.diffuse = 0;
  const auto shaded = raster::shade(m, o);
  ASSERT_EQ(shaded.colors.size(), 15u);
  EXPECT_EQ(shaded.colors[0][2], 1.0f);  // base
  EXPECT_EQ(shaded.colors[3][0], 1.0f);  // red
  EXPECT_EQ(shaded.colors[3][2], 0.0f);
  EXPECT_EQ(shaded.colors[9][2], 1.0f);  // bare: no Kd, base
}

TEST(SceneObj, MtlErrorsNameTheLibrary) {
  auto mtl_error = [](const std::string& text) {
    try {
      raster::parse_mtl(text, "a.mtl");
    } catch (const ck::InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(mtl_error("Kd 1 0 0\n"),
            "a.mtl:1: column 1: 'Kd' before any 'newmtl' (a colour needs a material to belong to)");
  EXPECT_EQ(mtl_error("newmtl x\nKd 1 2 0\n"),
            "a.mtl:2: column 6: colour component 2 is not in [0, 1]");
  EXPECT_EQ(mtl_error("newmtl x\nKd 1 0\n"),
            "a.mtl:2: column 1: 'Kd' expects 1 or 3 numbers (r [g b]), got 2");
  EXPECT_EQ(mtl_error("newmtl x\nKd spectral a.spd\n"),
            "a.mtl:2: column 4: 'Kd spectral' is not supported (expected Kd r g b)");
  EXPECT_EQ(mtl_error("newmtl\n"),
            "a.mtl:1: column 1: 'newmtl' expects one material name, got 0 words");
  // Without a reader mtllib defines nothing: every face takes the base colour.
  EXPECT_TRUE(raster::parse_obj("mtllib a.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
                                "scene.obj")
                  .materials.empty());
}

// Issue 17: a bad token is quoted by a short prefix, control bytes escaped.
TEST(SceneObj, ErrorsQuoteAShortPrefix) {
  std::string error;
  try {
    raster::parse_obj("v 0 0 0\nf 1 1 " + std::string(100000, '(') + "\n", "scene.obj");
  } catch (const ck::InvalidInput& e) {
    error = e.what();
  }
  EXPECT_EQ(error, "scene.obj:2: column 7: invalid vertex index '" + std::string(40, '(') +
                       "...' (expected a nonzero integer)");
  try {
    raster::parse_obj(std::string("v 1 2 a\0b\n", 10), "scene.obj");
  } catch (const ck::InvalidInput& e) {
    error = e.what();
  }
  EXPECT_EQ(error,
            "scene.obj:1: column 7: invalid number 'a\\x00b' (expected a decimal number such as "
            "-1.25e3)");
}

}  // namespace

// ---------------------------------------------------------------------------
// OBJ

TEST(SceneObj, ParsesEveryCornerFormAndIgnoresTheRest) {
  const Mesh m = raster::parse_obj(
      "# a comment\n"
      "mtllib scene.mtl\n"
      "o thing\n"
      "\n"
      "v 0 0 0\n"
      "v 1 0 0   # trailing comment\n"
      "v 1 1 0\r\n"
      "v\t0  1\t0\n"
      "v 2 4 6 2\n"  // w: (1, 2, 3)
      "v +1.5e0 -2.5E-1 .5\n"
      "vt 0 0\n"
      "vt 1\n"
      "vt 1 1 0\n"
      "vn 0 0 2\n"
      "vn 0 0 1\n"
      "g group\n"
      "s off\n"
      "usemtl red\n"
      "f 1 2 3\n"
      "f 1/1 2/2 3/3 4/1\n"
      "f 1//1 2//2 3//1\n"
      "f 1/3/2 2/2/2 3/1/1",
      "scene.obj");
  ASSERT_EQ(m.positions.size(), 6u);
  EXPECT_EQ(m.positions[4], (Vec3{1, 2, 3}));
  EXPECT_EQ(m.positions[5], (Vec3{1.5, -0.25, 0.5}));
  EXPECT_EQ(m.positions[3], (Vec3{0, 1, 0}));
  ASSERT_EQ(m.normals.size(), 2u);
  EXPECT_EQ(m.normals[0], (Vec3{0, 0, 2}));
  ASSERT_EQ(m.faces.size(), 4u);
  EXPECT_EQ(m.faces[0].v, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_TRUE(m.faces[0].n.empty());
  EXPECT_EQ(m.faces[1].v, (std::vector<std::uint32_t>{0, 1, 2, 3}));
  EXPECT_TRUE(m.faces[1].n.empty());
  EXPECT_EQ(m.faces[2].n, (std::vector<std::uint32_t>{0, 1, 0}));
  EXPECT_EQ(m.faces[3].v, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(m.faces[3].n, (std::vector<std::uint32_t>{1, 1, 0}));
  EXPECT_TRUE(m.materials.empty());
  EXPECT_NO_THROW(raster::validate(m));
}

TEST(SceneObj, NegativeIndicesCountBackFromTheLastElementSoFar) {
  const Mesh m = raster::parse_obj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf -3//-1 -2//-1 -1//-1\n"
      "v 5 5 5\nvn 1 0 0\nf -4 -1 -2\nvt 0 0\nf 1/-1/1 -1/-1/-2 2/-1/-1\nf 1/-1 2/1 3/1\n",
      "rel.obj");
  ASSERT_EQ(m.faces.size(), 4u);
  EXPECT_EQ(m.faces[0].v, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(m.faces[0].n, (std::vector<std::uint32_t>{0, 0, 0}));
  EXPECT_EQ(m.faces[1].v, (std::vector<std::uint32_t>{0, 3, 2}));
  EXPECT_EQ(m.faces[2].v, (std::vector<std::uint32_t>{0, 3, 1}));
  EXPECT_EQ(m.faces[2].n, (std::vector<std::uint32_t>{0, 0, 1}));
  EXPECT_EQ(m.faces[3].v, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(SceneObj, EmptyInputIsAnEmptyMesh) {
  const Mesh m = raster::parse_obj("", "empty.obj");
  EXPECT_TRUE(m.positions.empty());
  EXPECT_TRUE(m.faces.empty());
  EXPECT_TRUE(raster::parse_obj("# nothing\n\n   \n", "x.obj").faces.empty());
}

TEST(SceneObj, ErrorsNameTheFileLineAndColumn) {
  const std::string cube8 =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
  EXPECT_EQ(obj_error(cube8 + "# faces\nf 1 2 3\nf 5 6 7\nf 1 2 9\n"),
            "scene.obj:12: column 7: vertex index 9 is out of range (8 vertices)");
  EXPECT_EQ(obj_error(cube8 + "f 1 2 -9\n"),
            "scene.obj:9: column 7: vertex index -9 is out of range (8 vertices)");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n"),
            "scene.obj:4: column 7: vertex index 0 (OBJ indices start at 1)");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n"),
            "scene.obj:4: column 6: normal index 1 is out of range (0 normals)");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/2 2 3\n"),
            "scene.obj:4: column 5: texture coordinate index 2 is out of range (0 texture "
            "coordinates)");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2 3//1\n"),
            "scene.obj:5: column 8: corner '2' gives no normal but corner 1 does");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1 2 3//1\n"),
            "scene.obj:5: column 7: corner '3//1' gives a normal but corner 1 does not");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nf 1 2\n"),
            "scene.obj:3: column 1: a face needs at least 3 corners, got 2");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/1/1/1\n"),
            "scene.obj:4: column 7: corner '3/1/1/1' has more than 3 parts");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n"),
            "scene.obj:4: column 7: invalid vertex index 'x' (expected a nonzero integer)");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 /1\n"),
            "scene.obj:4: column 7: invalid vertex index '' (expected a nonzero integer)");
  EXPECT_EQ(obj_error("v 1 2\n"),
            "scene.obj:1: column 1: 'v' expects 3 or 4 numbers (x y z [w]), got 2 numbers");
  EXPECT_EQ(obj_error("v 1 2 3 1 0.5 0.5\n"),
            "scene.obj:1: column 1: 'v' expects 3 or 4 numbers (x y z [w]), got 6 numbers");
  EXPECT_EQ(obj_error("vn 1 2\n"),
            "scene.obj:1: column 1: 'vn' expects 3 numbers (x y z), got 2 numbers");
  EXPECT_EQ(obj_error("vt\n"),
            "scene.obj:1: column 1: 'vt' expects 1 to 3 numbers (u [v [w]]), got 0 numbers");
  EXPECT_EQ(obj_error("v 1 2,5 3\n"),
            "scene.obj:1: column 5: invalid number '2,5' (expected a decimal number such as "
            "-1.25e3)");
  EXPECT_EQ(obj_error("v 1 2 3 0\n"), "scene.obj:1: column 9: vertex weight w is 0");
  EXPECT_EQ(obj_error("\n\n  l 1 2\n"),
            "scene.obj:3: column 3: unsupported statement 'l' (supported: v, vn, vt, f, mtllib, "
            "usemtl; o, g, s are ignored)");
  EXPECT_EQ(obj_error("V 1 2 3\n").rfind("scene.obj:1: column 1: unsupported statement 'V'", 0),
            0u);
}

TEST(SceneObj, NonFiniteNumbersAreRejected) {
  EXPECT_EQ(obj_error("v nan 0 0\n"), "scene.obj:1: column 3: number 'nan' is not finite");
  EXPECT_EQ(obj_error("v 0 inf 0\n"), "scene.obj:1: column 5: number 'inf' is not finite");
  EXPECT_EQ(obj_error("vn 0 0 -infinity\n"),
            "scene.obj:1: column 8: number '-infinity' is not finite");
  EXPECT_EQ(obj_error("v 0 0 1e400\n"),
            "scene.obj:1: column 7: number '1e400' is out of the double range");
  EXPECT_EQ(obj_error("v 1e300 0 0 1e-300\n"),
            "scene.obj:1: column 13: x/w, y/w or z/w is not finite");
  EXPECT_EQ(obj_error("vt 0 nan\n"), "scene.obj:1: column 6: number 'nan' is not finite");
}

TEST(SceneObj, LoadObjReadsAFileAndNamesItInErrors) {
  const auto dir = std::filesystem::temp_directory_path() / "clipkit_scene_test";
  std::filesystem::create_directories(dir);
  const std::string good = (dir / "tri.obj").string(), bad = (dir / "bad.obj").string();
  std::ofstream(good) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(bad) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n";
  EXPECT_EQ(raster::load_obj(good).faces.size(), 1u);
  try {
    raster::load_obj(bad);
    ADD_FAILURE() << "no error";
  } catch (const ck::InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              bad + ":4: column 7: vertex index 4 is out of range (3 vertices)");
  }
  try {
    raster::load_obj((dir / "missing.obj").string());
    ADD_FAILURE() << "no error";
  } catch (const ck::InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "missing.obj").string() + ": cannot open:", 0),
              0u);
  }
  std::filesystem::remove_all(dir);
}

TEST(SceneMesh, ValidateRejectsBadIndicesAndNumbers) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.faces.push_back({{0, 1, 2}, {}, 0});
  EXPECT_NO_THROW(raster::validate(m));
  Mesh bad = m;
  bad.faces[0].v[2] = 3;
  EXPECT_THROW(raster::validate(bad), ck::InvalidInput);
  bad = m;
  bad.faces[0].n = {0};
  EXPECT_THROW(raster::validate(bad), ck::InvalidInput);
  bad = m;
  bad.faces[0].v.pop_back();
  EXPECT_THROW(raster::validate(bad), ck::InvalidInput);
  bad = m;
  bad.positions[1][2] = NAN;
  EXPECT_THROW(raster::validate(bad), ck::InvalidInput);
  bad = m;
  bad.materials = {{0.5, 1.5, 0}};
  EXPECT_THROW(raster::validate(bad), ck::InvalidInput);
  bad = m;
  bad.materials = {{0.5, 0.5, 0}};
  bad.faces[0].material = 1;
  EXPECT_THROW(raster::validate(bad), ck::InvalidInput);
  bad.faces[0].material = 0;
  EXPECT_NO_THROW(raster::validate(bad));
}

// ---------------------------------------------------------------------------
// Generators

TEST(SceneGenerators, TorusCountsClosednessAndOutwardNormals) {
  for (auto [rings, sides] : {std::pair{3, 3}, std::pair{7, 4}, std::pair{32, 16}}) {
    const Mesh t = raster::make_torus(rings, sides, 2.0, 0.5);
    EXPECT_EQ(t.faces.size(), static_cast<std::size_t>(2 * rings * sides));
    EXPECT_EQ(t.positions.size(), static_cast<std::size_t>(rings * sides));
    EXPECT_TRUE(closed_and_oriented(t)) << rings << "x" << sides;
    EXPECT_TRUE(faces_follow_normals(t)) << rings << "x" << sides;
    // Euler characteristic of the torus: V - E + F = 0.
    EXPECT_EQ(t.positions.size() + t.faces.size(), edge_count(t));
    // Outward: the normal at a vertex points away from the tube's centre line.
    for (std::size_t i = 0; i < t.positions.size(); ++i) {
      const Vec3& p = t.positions[i];
      const double rho = std::hypot(p[0], p[2]);
      const Vec3 centre{2.0 * p[0] / rho, 0, 2.0 * p[2] / rho};
      EXPECT_GT(dot(t.normals[i], {p[0] - centre[0], p[1], p[2] - centre[2]}), 0.49) << i;
    }
  }
  // The benchmark's mesh: 100,000 triangles.
  EXPECT_EQ(raster::make_torus(250, 200, 1.0, 0.3).faces.size(), 100000u);
  EXPECT_THROW(raster::make_torus(2, 8, 1, 0.5), ck::InvalidInput);
  EXPECT_THROW(raster::make_torus(8, 8, 1, 1), ck::InvalidInput);
  EXPECT_THROW(raster::make_torus(8, 8, 1, 0), ck::InvalidInput);
  EXPECT_THROW(raster::make_torus(8, 8, INFINITY, 0.5), ck::InvalidInput);
}

TEST(SceneGenerators, SphereCountsClosednessAndOutwardNormals) {
  for (int s = 0; s <= 4; ++s) {
    const Mesh m = raster::make_sphere(s);
    const std::size_t p4 = std::size_t(1) << (2 * s);
    EXPECT_EQ(m.faces.size(), 20 * p4);
    EXPECT_EQ(m.positions.size(), 10 * p4 + 2);
    EXPECT_TRUE(closed_and_oriented(m)) << s;
    EXPECT_TRUE(faces_follow_normals(m)) << s;
    EXPECT_EQ(m.positions.size() + m.faces.size(), edge_count(m) + 2);  // V - E + F = 2
    for (const auto& p : m.positions) EXPECT_NEAR(length(p), 1.0, 1e-15);
    // Outward from the centre: every face's Newell vector points away from 0.
    for (const auto& f : m.faces)
      EXPECT_GT(dot(raster::newell_normal(m.positions, f.v), m.positions[f.v[0]]), 0);
  }
  EXPECT_EQ(raster::make_sphere(6).faces.size(), 81920u);
  EXPECT_THROW(raster::make_sphere(-1), ck::InvalidInput);
  EXPECT_THROW(raster::make_sphere(9), ck::InvalidInput);
}

TEST(SceneGenerators, CubeIsSixOutwardQuads) {
  const Mesh c = raster::make_cube(0.5);
  EXPECT_EQ(c.faces.size(), 6u);
  EXPECT_EQ(c.positions.size(), 8u);
  EXPECT_TRUE(closed_and_oriented(c));
  EXPECT_TRUE(faces_follow_normals(c));
  for (const auto& f : c.faces) {
    ASSERT_EQ(f.v.size(), 4u);
    const Vec3 n = raster::newell_normal(c.positions, f.v);
    EXPECT_DOUBLE_EQ(length(n), 2.0);  // twice the area 1
  }
  EXPECT_THROW(raster::make_cube(0), ck::InvalidInput);
}

TEST(SceneGenerators, BuiltinSceneIsValidAndDeterministic) {
  const Mesh s = raster::builtin_scene();
  EXPECT_NO_THROW(raster::validate(s));
  EXPECT_EQ(s.materials.size(), 5u);  // two ground colours, cube, sphere, torus
  EXPECT_EQ(s.faces.size(), 64u + 6u + 1280u + 1024u);
  const Mesh t = raster::builtin_scene();
  EXPECT_EQ(s.positions, t.positions);
  const auto box = raster::bounding_box(s);
  EXPECT_EQ(box[0][1], 0.0);  // resting on the ground
  EXPECT_EQ(box[0][0], -4.0);
  EXPECT_EQ(box[1][2], 4.0);
}

TEST(SceneGenerators, EveryObjectOfTheBuiltinSceneIsVisibleFromItsCamera) {
  const Mesh s = raster::builtin_scene();
  raster::ShadeOptions so;
  so.light.ambient = 1;  // colour = the material's base colour
  so.light.diffuse = 0;
  so.shading = raster::Shading::flat;
  const raster::ShadedMesh sh = raster::shade(s, so);
  const auto cam = raster::builtin_camera();
  raster::PipelineOptions o;
  o.mvp =
      raster::perspective(45, 4.0 / 3.0, 0.5, 50) * raster::look_at(cam.eye, cam.target, cam.up);
  o.viewport = {0, 0, 160, 120, 0, 1};
  raster::Framebuffer fb(160, 120);
  fb.clear({0, 0, 0, 0});
  raster::draw_polygons(fb, sh.positions, sh.colors, sh.polygons, o);
  std::map<Colour, int> count;
  for (const auto& c : fb.colors()) ++count[{c.r, c.g, c.b, c.a}];
  for (const auto& m : s.materials) {
    const auto f = raster::fragment_color(raster::lambert(m, {0, 0, 0}, {0, 0, 1}, 1, 0));
    const Colour c{f.r, f.g, f.b, f.a};
    EXPECT_GT(count[c], 100) << std::get<0>(c) << "," << std::get<1>(c) << "," << std::get<2>(c);
  }
  const Colour sky{0, 0, 0, 0};
  EXPECT_GT(count[sky], 100);  // some background too
}

// ---------------------------------------------------------------------------
// Shading

TEST(SceneShading, LambertOnKnownNormals) {
  const Vec3 base{0.5, 1.0, 0.25}, l{0, 0, 1};
  const auto lit = raster::lambert(base, {0, 0, 1}, l, 0.2, 0.8);  // n . l = 1
  EXPECT_FLOAT_EQ(lit[0], 0.5f);
  EXPECT_FLOAT_EQ(lit[1], 1.0f);
  EXPECT_FLOAT_EQ(lit[2], 0.25f);
  EXPECT_EQ(lit[3], 1.0f);
  const auto side = raster::lambert(base, {1, 0, 0}, l, 0.2, 0.8);  // n . l = 0
  EXPECT_FLOAT_EQ(side[1], 0.2f);
  const auto back = raster::lambert(base, {0, 0, -1}, l, 0.2, 0.8);  // max(0, -1) = 0
  EXPECT_FLOAT_EQ(back[1], 0.2f);
  const double h = std::sqrt(0.5);
  const auto half = raster::lambert(base, {0, h, h}, l, 0.2, 0.8);  // cos 45 degrees
  EXPECT_FLOAT_EQ(half[0], static_cast<float>(0.5 * (0.2 + 0.8 * h)));
  const auto none = raster::lambert(base, {0, 0, 0}, l, 0.2, 0.8);  // zero normal: ambient
  EXPECT_FLOAT_EQ(none[0], 0.1f);
  const auto hot = raster::lambert(base, {0, 0, 1}, l, 0.5, 1.0);  // clamped to 1
  EXPECT_EQ(hot[1], 1.0f);
  EXPECT_FLOAT_EQ(hot[0], 0.75f);
}

TEST(SceneShading, NewellNormalIsTwiceTheVectorArea) {
  const std::vector<Vec3> p = {{0, 0, 0}, {2, 0, 0}, {2, 3, 0}, {0, 3, 0}, {1, 1, 0}};
  EXPECT_EQ(raster::newell_normal(p, std::vector<std::uint32_t>{0, 1, 2, 3}), (Vec3{0, 0, 12}));
  EXPECT_EQ(raster::newell_normal(p, std::vector<std::uint32_t>{0, 3, 2, 1}), (Vec3{0, 0, -12}));
  // Collinear: zero.
  const std::vector<Vec3> q = {{0, 0, 0}, {1, 1, 1}, {3, 3, 3}};
  EXPECT_EQ(raster::newell_normal(q, std::vector<std::uint32_t>{0, 1, 2}), (Vec3{0, 0, 0}));
  EXPECT_EQ(raster::unit_or_zero({0, 0, 0}), (Vec3{0, 0, 0}));
  EXPECT_EQ(raster::unit_or_zero({0, 3, 4}), (Vec3{0, 0.6, 0.8}));
}

TEST(SceneShading, FlatGivesEachFaceItsOwnVerticesAndColour) {
  // Two triangles sharing an edge, one facing the light (+z), one facing +x.
  Mesh m;
  m.positions = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}};
  m.faces.push_back({{0, 2, 1}, {}, 0});  // normal +z
  m.faces.push_back({{0, 1, 3}, {}, 0});  // normal -x
  m.faces.push_back({{0, 1, 1}, {}, 0});  // degenerate: ambient only
  raster::ShadeOptions o;
  o.shading = raster::Shading::flat;
  o.light = {{0, 0, 5}, 0.25, 0.5};
  o.base = {1, 0.5, 0};
  const auto s = raster::shade(m, o);
  ASSERT_EQ(s.positions.size(), 9u);
  ASSERT_EQ(s.polygons.size(), 3u);
  EXPECT_EQ(s.polygons[1], (std::vector<std::uint32_t>{3, 4, 5}));
  EXPECT_EQ(s.positions[5], (Vec3{0, 0, 1}));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(s.colors[k], (std::array<float, 4>{0.75f, 0.375f, 0, 1})) << k;
    EXPECT_EQ(s.colors[3 + k], (std::array<float, 4>{0.25f, 0.125f, 0, 1})) << k;
    EXPECT_EQ(s.colors[6 + k], (std::array<float, 4>{0.25f, 0.125f, 0, 1})) << k;
  }
}

TEST(SceneShading, GouraudAveragesFaceNormalsByArea) {
  // A roof: a big face with normal +z and a small one with normal +x share
  // the edge (0, 1). Newell vectors (0, 0, 4) and (1, 0, 0): the shared
  // vertices get normalize(1, 0, 4), the others their own face's normal.
  Mesh m;
  m.positions = {{0, 0, 0}, {0, 2, 0}, {2, 0, 0}, {0, 0, 1}};
  m.faces.push_back({{0, 2, 1}, {}, 0});  // 2 * area = 4, +z
  m.faces.push_back({{0, 3, 1}, {}, 0});  // 2 * area = 2, -x
  const Vec3 n1 = raster::newell_normal(m.positions, m.faces[1].v);
  ASSERT_EQ(n1, (Vec3{-2, 0, 0}));
  raster::ShadeOptions o;
  o.light = {{-1, 0, 4}, 0, 1};
  o.base = {1, 1, 1};
  const auto s = raster::shade(m, o);
  ASSERT_EQ(s.positions.size(), 4u);  // shared vertices shared
  EXPECT_EQ(s.polygons[0], (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(s.polygons[1], (std::vector<std::uint32_t>{0, 3, 2}));
  // Shared vertex normal normalize(-2, 0, 4) against l = normalize(-1, 0, 4).
  const double shared = (2 + 16) / (std::sqrt(20.0) * std::sqrt(17.0));
  EXPECT_FLOAT_EQ(s.colors[0][0], static_cast<float>(shared));
  EXPECT_FLOAT_EQ(s.colors[2][0], static_cast<float>(shared));
  EXPECT_FLOAT_EQ(s.colors[1][0], static_cast<float>(4 / std::sqrt(17.0)));  // +z alone
  EXPECT_FLOAT_EQ(s.colors[3][0], static_cast<float>(1 / std::sqrt(17.0)));  // -x alone
}

TEST(SceneShading, GouraudUsesObjNormalsAndSplitsVerticesByNormalAndMaterial) {
  const Mesh m = raster::parse_obj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvn 1 0 0\n"
      "f 1//1 2//1 3//1\nf 2//2 4//2 3//2\n",
      "n.obj");
  raster::ShadeOptions o;
  o.light = {{0, 0, 1}, 0.1, 0.9};
  o.base = {1, 1, 1};
  const auto s = raster::shade(m, o);
  ASSERT_EQ(s.positions.size(), 6u);  // 2 and 3 appear with two normals each
  for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(s.colors[k][0], 1.0f);
  for (int k = 3; k < 6; ++k) EXPECT_FLOAT_EQ(s.colors[k][0], 0.1f);
  // Sphere: the generator's normals, one vertex per position.
  const Mesh sp = raster::make_sphere(2);
  EXPECT_EQ(raster::shade(sp, o).positions.size(), sp.positions.size());
  o.shading = raster::Shading::flat;
  EXPECT_EQ(raster::shade(sp, o).positions.size(), 3 * sp.faces.size());
  // The built-in scene: its 5 materials keep the objects apart.
  const Mesh scene = raster::builtin_scene();
  o.shading = raster::Shading::gouraud;
  const auto ss = raster::shade(scene, o);
  EXPECT_EQ(ss.polygons.size(), scene.faces.size());
  // Ground: the 4 grid corners once, the other 77 grid points in both
  // colours; cube: 8 corners x 3 normals; sphere and torus: one per position.
  EXPECT_EQ(ss.positions.size(), 4u + 2 * 77u + 24u + 642u + 512u);
}

TEST(SceneShading, BadOptionsAreRejected) {
  const Mesh c = raster::make_cube(1);
  raster::ShadeOptions o;
  o.light.direction = {0, 0, 0};
  EXPECT_THROW(raster::shade(c, o), ck::InvalidInput);
  o = {};
  o.light.direction = {NAN, 0, 1};
  EXPECT_THROW(raster::shade(c, o), ck::InvalidInput);
  o = {};
  o.light.ambient = -0.1;
  EXPECT_THROW(raster::shade(c, o), ck::InvalidInput);
  o = {};
  o.base = {1.1, 0, 0};
  EXPECT_THROW(raster::shade(c, o), ck::InvalidInput);
}

// ---------------------------------------------------------------------------
// Through the pipeline

TEST(SceneCube, SeenFromACornerBackFaceCullingDrawsExactlyThreeFaces) {
  raster::ShadeOptions so;
  so.shading = raster::Shading::flat;
  so.light = {{1, 2, 3}, 0.1, 0.9};  // n . l differs on the +x, +y, +z faces
  const auto sh = raster::shade(raster::make_cube(1), so);
  const raster::Rgba8 bg{0, 0, 0, 0};
  auto draw = [&](raster::CullMode cull, raster::PipelineStats& st) {
    raster::Framebuffer fb(96, 96);
    fb.clear(bg);
    st = raster::draw_polygons(fb, sh.positions, sh.colors, sh.polygons, corner_view(96, cull));
    return fb;
  };
  raster::PipelineStats back, none, front;
  const auto fb_back = draw(raster::CullMode::back, back);
  EXPECT_EQ(back.polygons, 6u);
  EXPECT_EQ(back.culled, 3u);
  EXPECT_EQ(back.triangles, 6u);
  const auto seen = colours(fb_back);
  EXPECT_EQ(seen.size(), 4u);  // three faces and the background
  // No culling: the depth test hides the three back faces just the same.
  const auto fb_none = draw(raster::CullMode::none, none);
  EXPECT_EQ(none.culled, 0u);
  EXPECT_EQ(none.triangles, 12u);
  EXPECT_EQ(colours(fb_none), seen);
  // Front-face culling shows the insides of the back faces: all three get
  // the ambient term only (n . l < 0), so one colour covers the same pixels.
  const auto fb_front = draw(raster::CullMode::front, front);
  EXPECT_EQ(front.culled, 3u);
  const auto inside = colours(fb_front);
  EXPECT_EQ(inside.size(), 2u);
  const raster::Rgba8 ambient =
      raster::fragment_color(raster::lambert(so.base, {0, 0, 0}, {0, 0, 1}, 0.1, 0.9));
  EXPECT_TRUE(inside.count({ambient.r, ambient.g, ambient.b, ambient.a}));
  for (std::size_t k = 0; k < fb_back.colors().size(); ++k)
    EXPECT_EQ(fb_back.colors()[k] == bg, fb_front.colors()[k] == bg) << k;
}
