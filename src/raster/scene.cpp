// Meshes, the OBJ subset, generators, the built-in scene and shading
// (include/clipkit/raster/scene.hpp).
#include "clipkit/raster/scene.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <numbers>
#include <optional>
#include <unordered_map>
#include <utility>

#include <sys/stat.h>

#include "clipkit/core/error.hpp"
#include "clipkit/core/kernel.hpp"

namespace clipkit::raster {

namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;  // no normal index

std::string num(double v) {
  return format_double(v);
}

Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

bool finite3(const Vec3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// ---------------------------------------------------------------------------
// The OBJ reader: one statement per line, split into tokens with their columns.

struct Token {
  std::string_view text;
  std::size_t column;  // 1-based
};

std::vector<Token> tokenize(std::string_view line) {
  if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
  std::vector<Token> out;
  std::size_t i = 0;
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; };
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !blank(line[i])) ++i;
    if (i > start) out.push_back({line.substr(start, i - start), start + 1});
  }
  return out;
}

// Calls statement(tokens, line_number) for each line of text.
template <class F>
void for_each_statement(std::string_view text, F&& statement) {
  std::size_t line_no = 0;
  while (!text.empty() || line_no == 0) {
    ++line_no;
    const auto nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    statement(tokenize(line), line_no);
    if (nl == std::string_view::npos) break;
  }
}

// Errors "NAME:LINE: column C: why", for the OBJ and MTL readers.
class LineErrors {
 public:
  explicit LineErrors(std::string_view name) : name_(name) {}

 protected:
  [[noreturn]] void fail(std::size_t column, const std::string& why) const {
    throw InvalidInput(std::string(name_) + ":" + std::to_string(line_) +
                       (column ? ": column " + std::to_string(column) : std::string()) + ": " +
                       why);
  }

  double number(const Token& tk) const {
    std::string_view s = tk.text;
    if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
    double v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec == std::errc::result_out_of_range)
      fail(tk.column, "number '" + excerpt(tk.text) + "' is out of the double range");
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
      fail(tk.column,
           "invalid number '" + excerpt(tk.text) + "' (expected a decimal number such as -1.25e3)");
    if (!std::isfinite(v)) fail(tk.column, "number '" + excerpt(tk.text) + "' is not finite");
    return v;
  }

  std::string_view name_;
  std::size_t line_ = 0;
};

class MtlParser : public LineErrors {
 public:
  using LineErrors::LineErrors;

  std::vector<std::pair<std::string, Vec3>> read(std::string_view text) {
    for_each_statement(text, [&](const std::vector<Token>& t, std::size_t line_no) {
      line_ = line_no;
      statement(t);
    });
    return std::move(out_);
  }

 private:
  void statement(const std::vector<Token>& t) {
    if (t.empty()) return;
    if (t[0].text == "newmtl") {
      if (t.size() != 2)
        fail(t[0].column,
             "'newmtl' expects one material name, got " + std::to_string(t.size() - 1) + " words");
      current_ = std::string(t[1].text);
      return;
    }
    if (t[0].text != "Kd") return;  // Ka, Ks, Ns, d, illum, maps, ...: not used
    if (!current_)
      fail(t[0].column, "'Kd' before any 'newmtl' (a colour needs a material to belong to)");
    if (t.size() > 1 && (t[1].text == "spectral" || t[1].text == "xyz"))
      fail(t[1].column, "'Kd " + std::string(t[1].text) + "' is not supported (expected Kd r g b)");
    if (t.size() != 2 && t.size() != 4)
      fail(t[0].column,
           "'Kd' expects 1 or 3 numbers (r [g b]), got " + std::to_string(t.size() - 1));
    Vec3 c;
    for (std::size_t i = 0; i < 3; ++i) {
      const Token& tk = t[t.size() == 2 ? 1 : i + 1];
      c[i] = number(tk);
      if (!(c[i] >= 0 && c[i] <= 1))
        fail(tk.column, "colour component " + excerpt(tk.text) + " is not in [0, 1]");
    }
    out_.emplace_back(*current_, c);
  }

  std::optional<std::string> current_;
  std::vector<std::pair<std::string, Vec3>> out_;
};

// ---------------------------------------------------------------------------
// The OBJ reader: one statement per line, split into tokens with their columns.

class ObjReader : public LineErrors {
 public:
  ObjReader(std::string_view name, const MtlReader& read_mtl)
      : LineErrors(name), read_mtl_(read_mtl) {}

  Mesh read(std::string_view text) {
    for_each_statement(text, [&](const std::vector<Token>& t, std::size_t line_no) {
      line_ = line_no;
      statement(t);
    });
    if (mesh_.materials.empty())
      for (auto& f : mesh_.faces) f.material = 0;
    return std::move(mesh_);
  }

 private:
  void statement(const std::vector<Token>& t) {
    if (t.empty()) return;
    const std::string_view kw = t[0].text;
    if (kw == "v") {
      vertex(t);
    } else if (kw == "vn") {
      normal(t);
    } else if (kw == "vt") {
      texcoord(t);
    } else if (kw == "f") {
      face(t);
    } else if (kw == "mtllib") {
      mtllib(t);
    } else if (kw == "usemtl") {
      usemtl(t);
    } else if (kw == "o" || kw == "g" || kw == "s") {
      return;
    } else {
      fail(t[0].column, "unsupported statement '" + excerpt(kw) +
                            "' (supported: v, vn, vt, f, mtllib, usemtl; o, g, s are ignored)");
    }
  }

  void mtllib(const std::vector<Token>& t) {
    if (!read_mtl_) return;
    for (std::size_t i = 1; i < t.size(); ++i) {
      const std::optional<std::string> text = read_mtl_(t[i].text);
      if (!text) continue;
      const std::string lib = excerpt(t[i].text);  // the name in messages
      for (auto& [name, kd] : MtlParser(lib).read(*text)) library_[name] = kd;
    }
  }

  void usemtl(const std::vector<Token>& t) {
    material_ = Mesh::kBaseMaterial;
    if (t.size() < 2) return;
    const std::string name(t[1].text);
    const auto it = library_.find(name);
    if (it == library_.end()) return;
    const auto [at, fresh] =
        index_.try_emplace(name, static_cast<std::uint32_t>(mesh_.materials.size()));
    if (fresh) {
      check_room(mesh_.materials.size(), t[0]);
      mesh_.materials.push_back(it->second);
    } else if (mesh_.materials[at->second] != it->second) {
      // Redefined by a later library: a new material.
      at->second = static_cast<std::uint32_t>(mesh_.materials.size());
      mesh_.materials.push_back(it->second);
    }
    material_ = at->second;
  }

  void check_count(const std::vector<Token>& t, std::size_t lo, std::size_t hi,
                   const char* form) const {
    const std::size_t n = t.size() - 1;
    if (n < lo || n > hi)
      fail(t[0].column, "'" + excerpt(t[0].text) + "' expects " + form + ", got " +
                            std::to_string(n) + (n == 1 ? " number" : " numbers"));
  }

  void check_room(std::size_t size, const Token& tk) const {
    if (size >= kNone) fail(tk.column, "more than 2^32 - 2 elements of one kind");
  }

  void vertex(const std::vector<Token>& t) {
    check_count(t, 3, 4, "3 or 4 numbers (x y z [w])");
    check_room(mesh_.positions.size(), t[0]);
    Vec3 p{number(t[1]), number(t[2]), number(t[3])};
    if (t.size() == 5) {
      const double w = number(t[4]);
      if (w == 0) fail(t[4].column, "vertex weight w is 0");
      p = {p[0] / w, p[1] / w, p[2] / w};
      if (!finite3(p)) fail(t[4].column, "x/w, y/w or z/w is not finite");
    }
    mesh_.positions.push_back(p);
  }

  void normal(const std::vector<Token>& t) {
    check_count(t, 3, 3, "3 numbers (x y z)");
    check_room(mesh_.normals.size(), t[0]);
    mesh_.normals.push_back({number(t[1]), number(t[2]), number(t[3])});
  }

  void texcoord(const std::vector<Token>& t) {
    check_count(t, 1, 3, "1 to 3 numbers (u [v [w]])");
    check_room(texcoords_, t[0]);
    for (std::size_t i = 1; i < t.size(); ++i) number(t[i]);
    ++texcoords_;
  }

  // A 1-based or negative (relative) OBJ index into `count` elements; the
  // 0-based index. `column` is that of the index text within its token.
  std::uint32_t index(std::string_view s, std::size_t column, std::size_t count, const char* what,
                      const char* plural) const {
    long long v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
      fail(column, "invalid " + std::string(what) + " index '" + excerpt(s) +
                       "' (expected a nonzero integer)");
    if (v == 0) fail(column, std::string(what) + " index 0 (OBJ indices start at 1)");
    const long long n = static_cast<long long>(count);
    const long long i = v > 0 ? v - 1 : n + v;
    if (i < 0 || i >= n)
      fail(column, std::string(what) + " index " + excerpt(s) + " is out of range (" +
                       std::to_string(count) + " " + (count == 1 ? what : plural) + ")");
    return static_cast<std::uint32_t>(i);
  }

  void face(const std::vector<Token>& t) {
    if (t.size() < 4)
      fail(t[0].column, "a face needs at least 3 corners, got " + std::to_string(t.size() - 1));
    Mesh::Face f;
    bool first_has_normal = false;
    for (std::size_t k = 1; k < t.size(); ++k) {
      const std::string_view c = t[k].text;
      std::array<std::string_view, 3> part{};
      std::array<std::size_t, 3> col{};
      std::size_t parts = 0, start = 0;
      for (std::size_t i = 0; i <= c.size(); ++i) {
        if (i == c.size() || c[i] == '/') {
          if (parts == 3) fail(t[k].column, "corner '" + excerpt(c) + "' has more than 3 parts");
          part[parts] = c.substr(start, i - start);
          col[parts] = t[k].column + start;
          ++parts;
          start = i + 1;
        }
      }
      f.v.push_back(index(part[0], col[0], mesh_.positions.size(), "vertex", "vertices"));
      if (parts >= 2 && !(parts == 3 && part[1].empty()))
        index(part[1], col[1], texcoords_, "texture coordinate", "texture coordinates");
      const bool has_normal = parts == 3;
      if (k == 1) {
        first_has_normal = has_normal;
      } else if (has_normal != first_has_normal) {
        fail(t[k].column, "corner '" + excerpt(c) + "' " +
                              (has_normal ? "gives a normal but corner 1 does not"
                                          : "gives no normal but corner 1 does"));
      }
      if (has_normal)
        f.n.push_back(index(part[2], col[2], mesh_.normals.size(), "normal", "normals"));
    }
    f.material = material_;
    mesh_.faces.push_back(std::move(f));
  }

  const MtlReader& read_mtl_;
  std::size_t texcoords_ = 0;
  std::map<std::string, Vec3> library_;           // material name -> Kd, from mtllib
  std::map<std::string, std::uint32_t> index_;    // material name -> index in materials
  std::uint32_t material_ = Mesh::kBaseMaterial;  // of the following faces
  Mesh mesh_;
};

// Reverses a face's corners (and normal indices) unless its Newell vector
// points along `outward`.
void orient_outward(const std::vector<Vec3>& pos, Mesh::Face& f, const Vec3& outward) {
  if (dot(newell_normal(pos, f.v), outward) < 0) {
    std::reverse(f.v.begin(), f.v.end());
    std::reverse(f.n.begin(), f.n.end());
  }
}

void check_generator(bool ok, const std::string& what) {
  if (!ok) throw InvalidInput(what);
}

}  // namespace

// ---------------------------------------------------------------------------

void validate(const Mesh& m) {
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    if (!finite3(m.positions[i]))
      throw InvalidInput("mesh: position " + std::to_string(i) + " is not finite");
  for (std::size_t i = 0; i < m.normals.size(); ++i)
    if (!finite3(m.normals[i]))
      throw InvalidInput("mesh: normal " + std::to_string(i) + " is not finite");
  for (std::size_t i = 0; i < m.materials.size(); ++i)
    for (double c : m.materials[i])
      if (!(c >= 0 && c <= 1))
        throw InvalidInput("mesh: material " + std::to_string(i) + " component " + num(c) +
                           " is not in [0, 1]");
  for (std::size_t k = 0; k < m.faces.size(); ++k) {
    const auto& f = m.faces[k];
    const std::string where = "mesh: face " + std::to_string(k);
    if (f.v.size() < 3)
      throw InvalidInput(where + " has " + std::to_string(f.v.size()) + " corners (< 3)");
    if (!f.n.empty() && f.n.size() != f.v.size())
      throw InvalidInput(where + " has " + std::to_string(f.n.size()) + " normal indices for " +
                         std::to_string(f.v.size()) + " corners");
    for (std::size_t i = 0; i < f.v.size(); ++i)
      if (f.v[i] >= m.positions.size())
        throw InvalidInput(where + " corner " + std::to_string(i) + ": position index " +
                           std::to_string(f.v[i]) + " is out of range (" +
                           std::to_string(m.positions.size()) + " positions)");
    for (std::size_t i = 0; i < f.n.size(); ++i)
      if (f.n[i] >= m.normals.size())
        throw InvalidInput(where + " corner " + std::to_string(i) + ": normal index " +
                           std::to_string(f.n[i]) + " is out of range (" +
                           std::to_string(m.normals.size()) + " normals)");
    if (!m.materials.empty() && f.material != Mesh::kBaseMaterial &&
        f.material >= m.materials.size())
      throw InvalidInput(where + ": material " + std::to_string(f.material) + " is out of range (" +
                         std::to_string(m.materials.size()) + " materials)");
  }
}

Mesh parse_obj(std::string_view text, std::string_view name_for_errors, const MtlReader& read_mtl) {
  return ObjReader(name_for_errors, read_mtl).read(text);
}

std::vector<std::pair<std::string, Vec3>> parse_mtl(std::string_view text,
                                                    std::string_view name_for_errors) {
  return MtlParser(name_for_errors).read(text);
}

namespace {

// The whole file, or nullopt with *error set ("cannot open: ...", ...).
std::optional<std::string> read_file(const std::string& path, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    *error = std::string("cannot open: ") + std::strerror(errno);
    return std::nullopt;
  }
  struct stat st {};
  if (::fstat(::fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
    std::fclose(f);
    *error = "cannot read: it is a directory";
    return std::nullopt;
  }
  std::string text;
  char buf[65536];
  std::size_t n;
  errno = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  const int read_errno = errno;
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) {
    *error = std::string("read failed: ") +
             (read_errno != 0 ? std::strerror(read_errno) : "input error");
    return std::nullopt;
  }
  return text;
}

}  // namespace

MtlReader mtl_files_next_to(const std::string& obj_path) {
  const std::size_t slash = obj_path.rfind('/');
  const std::string dir =
      slash == std::string::npos || obj_path == "-" ? std::string() : obj_path.substr(0, slash + 1);
  return [dir](std::string_view name) -> std::optional<std::string> {
    if (name.empty()) return std::nullopt;
    const std::string path = name.front() == '/' ? std::string(name) : dir + std::string(name);
    std::string error;
    return read_file(path, &error);
  };
}

Mesh load_obj(const std::string& path) {
  std::string error;
  const std::optional<std::string> text = read_file(path, &error);
  if (!text) throw InvalidInput(path + ": " + error);
  return parse_obj(*text, path, mtl_files_next_to(path));
}

// ---------------------------------------------------------------------------
// Generators.

Mesh make_torus(int rings, int sides, double R, double r) {
  check_generator(rings >= 3 && rings <= 4096 && sides >= 3 && sides <= 4096,
                  "make_torus: rings " + std::to_string(rings) + " and sides " +
                      std::to_string(sides) + " must be in [3, 4096]");
  check_generator(std::isfinite(R) && std::isfinite(r) && r > 0 && r < R,
                  "make_torus: needs 0 < r < R (R " + num(R) + ", r " + num(r) + ")");
  Mesh m;
  const auto ur = static_cast<std::uint32_t>(rings), us = static_cast<std::uint32_t>(sides);
  // P(theta, phi) = ((R + r cos phi) cos theta, r sin phi, (R + r cos phi) sin theta);
  // dP/dphi x dP/dtheta points outward, so (i, j) -> (i, j + 1) -> (i + 1, j + 1)
  // is counter-clockwise from outside.
  for (std::uint32_t i = 0; i < ur; ++i) {
    const double th = 2 * std::numbers::pi * i / rings;
    for (std::uint32_t j = 0; j < us; ++j) {
      const double ph = 2 * std::numbers::pi * j / sides;
      const double ring = R + r * std::cos(ph);
      m.positions.push_back({ring * std::cos(th), r * std::sin(ph), ring * std::sin(th)});
      m.normals.push_back({std::cos(ph) * std::cos(th), std::sin(ph), std::cos(ph) * std::sin(th)});
    }
  }
  auto at = [&](std::uint32_t i, std::uint32_t j) { return (i % ur) * us + (j % us); };
  for (std::uint32_t i = 0; i < ur; ++i)
    for (std::uint32_t j = 0; j < us; ++j) {
      const std::uint32_t a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
      m.faces.push_back({{a, b, c}, {a, b, c}, 0});
      m.faces.push_back({{a, c, d}, {a, c, d}, 0});
    }
  return m;
}

Mesh make_sphere(int subdivisions) {
  check_generator(
      subdivisions >= 0 && subdivisions <= 8,
      "make_sphere: subdivisions " + std::to_string(subdivisions) + " must be in [0, 8]");
  // The icosahedron: the 12 cyclic permutations of (0, +-1, +-phi), edges of
  // length 2; its faces are the triples of mutually adjacent vertices.
  const double g = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> ico;
  for (int axis = 0; axis < 3; ++axis)
    for (double s1 : {-1.0, 1.0})
      for (double s2 : {-1.0, 1.0}) {
        Vec3 p{};
        p[static_cast<std::size_t>((axis + 1) % 3)] = s1;
        p[static_cast<std::size_t>((axis + 2) % 3)] = s2 * g;
        ico.push_back(p);
      }
  auto adjacent = [&](std::size_t a, std::size_t b) {
    const Vec3 d = sub(ico[a], ico[b]);
    return dot(d, d) < 5;  // 4 for an edge, 4 phi^2 (about 10.5) or more otherwise
  };
  Mesh m;
  for (const auto& p : ico) m.positions.push_back(unit_or_zero(p));
  for (std::uint32_t a = 0; a < 12; ++a)
    for (std::uint32_t b = a + 1; b < 12; ++b)
      for (std::uint32_t c = b + 1; c < 12; ++c)
        if (adjacent(a, b) && adjacent(b, c) && adjacent(a, c)) {
          Mesh::Face f{{a, b, c}, {}, 0};
          const Vec3 centre = {ico[a][0] + ico[b][0] + ico[c][0], ico[a][1] + ico[b][1] + ico[c][1],
                               ico[a][2] + ico[b][2] + ico[c][2]};
          orient_outward(m.positions, f, centre);
          m.faces.push_back(std::move(f));
        }
  // Subdivision: each edge's midpoint once (keyed by its sorted end points),
  // pushed to the sphere; the four children keep the parent's orientation.
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const Vec3& p = m.positions[a];
      const Vec3& q = m.positions[b];
      m.positions.push_back(unit_or_zero({p[0] + q[0], p[1] + q[1], p[2] + q[2]}));
      const auto id = static_cast<std::uint32_t>(m.positions.size() - 1);
      mid.emplace(key, id);
      return id;
    };
    std::vector<Mesh::Face> next;
    next.reserve(m.faces.size() * 4);
    for (const auto& f : m.faces) {
      const std::uint32_t a = f.v[0], b = f.v[1], c = f.v[2];
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.push_back({{a, ab, ca}, {}, 0});
      next.push_back({{ab, b, bc}, {}, 0});
      next.push_back({{ca, bc, c}, {}, 0});
      next.push_back({{ab, bc, ca}, {}, 0});
    }
    m.faces = std::move(next);
  }
  m.normals = m.positions;  // the unit sphere: the normal is the position
  for (auto& f : m.faces) f.n = f.v;
  return m;
}

Mesh make_cube(double h) {
  check_generator(std::isfinite(h) && h > 0, "make_cube: half size " + num(h) + " is not > 0");
  Mesh m;
  for (std::uint32_t k = 0; k < 8; ++k)
    m.positions.push_back({k & 1 ? h : -h, k & 2 ? h : -h, k & 4 ? h : -h});
  // Face `axis = side`: the corners with that bit fixed, in a cycle over the
  // other two bits, then oriented along the face's normal.
  for (std::uint32_t axis = 0; axis < 3; ++axis)
    for (std::uint32_t side = 0; side < 2; ++side) {
      const std::uint32_t b = 1u << ((axis + 1) % 3), c = 1u << ((axis + 2) % 3);
      const std::uint32_t base = side << axis;
      Vec3 n{};
      n[axis] = side ? 1.0 : -1.0;
      m.normals.push_back(n);
      const auto ni = static_cast<std::uint32_t>(m.normals.size() - 1);
      Mesh::Face f{{base, base | b, base | b | c, base | c}, {ni, ni, ni, ni}, 0};
      orient_outward(m.positions, f, n);
      m.faces.push_back(std::move(f));
    }
  return m;
}

void append_mesh(Mesh& into, const Mesh& part, double s, const Vec3& t, const Vec3& rgb) {
  if (into.materials.empty() && !into.faces.empty())
    throw InvalidInput("append_mesh: the target mesh has faces but no materials");
  if (!(std::isfinite(s) && s > 0) || !finite3(t))
    throw InvalidInput("append_mesh: needs a finite scale > 0 and a finite translation");
  const auto p0 = static_cast<std::uint32_t>(into.positions.size());
  const auto n0 = static_cast<std::uint32_t>(into.normals.size());
  const auto mat = static_cast<std::uint32_t>(into.materials.size());
  into.materials.push_back(rgb);
  for (const auto& p : part.positions)
    into.positions.push_back({s * p[0] + t[0], s * p[1] + t[1], s * p[2] + t[2]});
  into.normals.insert(into.normals.end(), part.normals.begin(), part.normals.end());
  for (auto f : part.faces) {
    for (auto& v : f.v) v += p0;
    for (auto& n : f.n) n += n0;
    f.material = mat;
    into.faces.push_back(std::move(f));
  }
}

Mesh builtin_scene() {
  Mesh m;
  // The ground: 8 x 8 unit quads at y = 0, counter-clockwise seen from +y.
  m.materials = {{0.78, 0.78, 0.74}, {0.52, 0.52, 0.49}};
  m.normals.push_back({0, 1, 0});
  for (int k = 0; k <= 8; ++k)
    for (int i = 0; i <= 8; ++i) m.positions.push_back({i - 4.0, 0.0, k - 4.0});
  for (std::uint32_t k = 0; k < 8; ++k)
    for (std::uint32_t i = 0; i < 8; ++i) {
      const std::uint32_t a = k * 9 + i;  // (x0, z0)
      m.faces.push_back({{a, a + 9, a + 10, a + 1}, {0, 0, 0, 0}, (i + k) % 2});
    }
  append_mesh(m, make_cube(0.6), 1.0, {-1.4, 0.6, -0.5}, {0.86, 0.26, 0.2});
  // The icosphere has no vertex at its south pole: lift it onto the ground.
  const Mesh sphere = make_sphere(3);
  double low = 0;
  for (const auto& p : sphere.positions) low = std::min(low, p[1]);
  append_mesh(m, sphere, 0.75, {1.15, -0.75 * low, -0.7}, {0.25, 0.45, 0.88});
  append_mesh(m, make_torus(32, 16, 0.7, 0.25), 1.0, {0.1, 0.25, 1.35}, {0.31, 0.75, 0.35});
  return m;
}

Camera builtin_camera() {
  return {{3.5, 3.0, 4.7}, {0.0, 0.3, 0.1}, {0.0, 1.0, 0.0}};
}

// ---------------------------------------------------------------------------
// Shading.

Vec3 unit_or_zero(const Vec3& v) {
  const double len = std::hypot(v[0], v[1], v[2]);
  if (!(len > 0) || !std::isfinite(len)) return {0, 0, 0};
  const Vec3 u{v[0] / len, v[1] / len, v[2] / len};
  return finite3(u) ? u : Vec3{0, 0, 0};
}

Vec3 newell_normal(std::span<const Vec3> pos, std::span<const std::uint32_t> face) {
  Vec3 n{0, 0, 0};
  if (face.size() < 3) return n;
  const Vec3& o = pos[face[0]];
  for (std::size_t i = 1; i + 1 < face.size(); ++i) {
    const Vec3 c = cross(sub(pos[face[i]], o), sub(pos[face[i + 1]], o));
    n = {n[0] + c[0], n[1] + c[1], n[2] + c[2]};
  }
  return n;
}

std::array<float, 4> lambert(const Vec3& base, const Vec3& n, const Vec3& l, double ambient,
                             double diffuse) {
  const double k = ambient + diffuse * std::max(0.0, dot(n, l));
  std::array<float, 4> c{0, 0, 0, 1};
  for (std::size_t i = 0; i < 3; ++i) c[i] = static_cast<float>(std::clamp(base[i] * k, 0.0, 1.0));
  return c;
}

ShadedMesh shade(const Mesh& mesh, const ShadeOptions& o) {
  validate(mesh);
  const Light& li = o.light;
  if (!finite3(li.direction)) throw InvalidInput("shade: the light direction is not finite");
  const Vec3 l = unit_or_zero(li.direction);
  if (l == Vec3{0, 0, 0}) throw InvalidInput("shade: the light direction is zero");
  if (!(std::isfinite(li.ambient) && li.ambient >= 0))
    throw InvalidInput("shade: ambient " + num(li.ambient) + " is not a finite number >= 0");
  if (!(std::isfinite(li.diffuse) && li.diffuse >= 0))
    throw InvalidInput("shade: diffuse " + num(li.diffuse) + " is not a finite number >= 0");
  for (double c : o.base)
    if (!(c >= 0 && c <= 1))
      throw InvalidInput("shade: base colour component " + num(c) + " is not in [0, 1]");
  auto base_of = [&](const Mesh::Face& f) -> const Vec3& {
    return mesh.materials.empty() || f.material == Mesh::kBaseMaterial ? o.base
                                                                       : mesh.materials[f.material];
  };

  ShadedMesh out;
  out.polygons.reserve(mesh.faces.size());
  if (o.shading == Shading::flat) {
    std::size_t corners = 0;
    for (const auto& f : mesh.faces) corners += f.v.size();
    if (corners >= kNone) throw InvalidInput("shade: more than 2^32 - 2 face corners");
    out.positions.reserve(corners);
    out.colors.reserve(corners);
    for (const auto& f : mesh.faces) {
      const auto c = lambert(base_of(f), unit_or_zero(newell_normal(mesh.positions, f.v)), l,
                             li.ambient, li.diffuse);
      std::vector<std::uint32_t> poly;
      poly.reserve(f.v.size());
      for (const auto v : f.v) {
        poly.push_back(static_cast<std::uint32_t>(out.positions.size()));
        out.positions.push_back(mesh.positions[v]);
        out.colors.push_back(c);
      }
      out.polygons.push_back(std::move(poly));
    }
    return out;
  }

  // Gouraud: area-weighted vertex normals for corners without OBJ normals.
  std::vector<Vec3> smooth;
  bool need_smooth = false;
  for (const auto& f : mesh.faces) need_smooth = need_smooth || f.n.empty();
  if (need_smooth) {
    smooth.assign(mesh.positions.size(), Vec3{0, 0, 0});
    for (const auto& f : mesh.faces) {
      const Vec3 n = newell_normal(mesh.positions, f.v);
      for (const auto v : f.v)
        smooth[v] = {smooth[v][0] + n[0], smooth[v][1] + n[1], smooth[v][2] + n[2]};
    }
    for (auto& n : smooth) n = unit_or_zero(n);
  }
  // One output vertex per distinct (position, normal, material).
  struct Key {
    std::uint32_t v, n, mat;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = (std::uint64_t(k.v) << 32) ^ k.n;
      h ^= std::uint64_t(k.mat) * 0x9E3779B97F4A7C15ull;
      h ^= h >> 29;
      return static_cast<std::size_t>(h * 0xBF58476D1CE4E5B9ull);
    }
  };
  std::unordered_map<Key, std::uint32_t, KeyHash> ids;
  ids.reserve(mesh.positions.size());
  for (const auto& f : mesh.faces) {
    std::vector<std::uint32_t> poly;
    poly.reserve(f.v.size());
    const std::uint32_t mat = mesh.materials.empty() ? 0 : f.material;
    for (std::size_t i = 0; i < f.v.size(); ++i) {
      const Key key{f.v[i], f.n.empty() ? kNone : f.n[i], mat};
      auto [it, fresh] = ids.try_emplace(key, static_cast<std::uint32_t>(out.positions.size()));
      if (fresh) {
        if (out.positions.size() >= kNone)
          throw InvalidInput("shade: more than 2^32 - 2 shaded vertices");
        const Vec3 n = f.n.empty() ? smooth[f.v[i]] : unit_or_zero(mesh.normals[f.n[i]]);
        out.positions.push_back(mesh.positions[f.v[i]]);
        out.colors.push_back(lambert(base_of(f), n, l, li.ambient, li.diffuse));
      }
      poly.push_back(it->second);
    }
    out.polygons.push_back(std::move(poly));
  }
  return out;
}

std::array<Vec3, 2> bounding_box(const Mesh& mesh) {
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  bool any = false;
  auto add = [&](const Vec3& p) {
    for (std::size_t k = 0; k < 3; ++k) {
      lo[k] = any ? std::min(lo[k], p[k]) : p[k];
      hi[k] = any ? std::max(hi[k], p[k]) : p[k];
    }
    any = true;
  };
  if (mesh.faces.empty()) {
    for (const auto& p : mesh.positions) add(p);
  } else {
    for (const auto& f : mesh.faces)
      for (const auto v : f.v) {
        if (v >= mesh.positions.size())
          throw InvalidInput("bounding_box: position index " + std::to_string(v) +
                             " is out of range");
        add(mesh.positions[v]);
      }
  }
  if (!any) throw InvalidInput("bounding_box: the mesh has no positions");
  return {lo, hi};
}

}  // namespace clipkit::raster
