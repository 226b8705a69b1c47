// clipkit boolean: intersection, union, difference and xor of two polygon
// sets under fill rules (clip/boolean.hpp), and polylines clipped by a
// polygon set (clip_polylines).
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "cli.hpp"
#include "clipkit/clip/boolean.hpp"
#include "clipkit/core/error.hpp"
#include "clipkit/core/fill_rule.hpp"
#include "clipkit/core/parallel.hpp"
#include "clipkit/core/polygon.hpp"
#include "commands.hpp"

namespace clipkit::cli {
namespace {

constexpr const char* kBooleanHelp =
    R"(usage: clipkit boolean --op intersection|union|difference|xor [--fill RULE]
                       [--clip-fill RULE] [--kernel K] [--frac-bits F] [--decimal]
                       [--stats] A B
       clipkit boolean --op OP [options] [--jobs N] --batch FILE|-
       clipkit boolean --lines [--outside] [--fill RULE] [options] A B

Computes op(A, B) of two polygon sets and writes it as one canonical
MULTIPOLYGON line ('MULTIPOLYGON EMPTY' if empty): valid in the OGC sense
(simple rings, holes inside their shells, interiors disjoint and connected),
shells counter-clockwise, holes clockwise, each ring from its smallest vertex
(by x, then y), holes and polygons sorted, no repeated or collinear vertices,
no parts of zero area.

Operands. Each of A and B is a POLYGON, a MULTIPOLYGON, or a
GEOMETRYCOLLECTION of those (EMPTY forms allowed), given as
  WKT text    an argument whose first word is a WKT keyword (POLYGON,
              MULTIPOLYGON, GEOMETRYCOLLECTION, LINESTRING, MULTILINESTRING,
              POINT; any case), e.g. 'POLYGON((0 0, 2 0, 2 2, 0 0))';
  '-'         stdin (for at most one of A and B);
  FILE        any other argument: a file of WKT geometries, one per line
              (empty and '#' lines skipped); all of them form the operand.
(A file whose name starts with a WKT keyword: write ./NAME.) All rings of an
operand, exactly as written, form one polygon set: a point is in its region
when the fill rule accepts its winding number (the sum over the rings,
counter-clockwise +1, each ring with the orientation it is written in, holes
included). So under nonzero, positive and negative a MULTIPOLYGON of one-ring
polygons can carry any set of closed paths; even-odd ignores orientation.
Rings may self-intersect, overlap, touch, repeat or line up vertices.

Batch. --batch FILE (or '-' for stdin) reads one case per line, 'A<TAB>B'
(two WKT texts, split at the first tab), and writes one line per case, in
order. Empty and '#' lines are skipped and give no output. A bad line N is an
error naming line N, and then nothing is written. The lines are computed in
parallel (--jobs); output and errors are those of reading them in order.

Lines. With --lines, A is a LINESTRING, a MULTILINESTRING or a
GEOMETRYCOLLECTION of those, B a polygon set; the output is one
MULTILINESTRING of the parts of A inside B's closed region (--outside: the
parts outside), each in its polyline's direction ('MULTILINESTRING EMPTY' if
none). B's rule is --clip-fill if given, else --fill. --op is not used.

options:
  --op OP            intersection | union | difference (A minus B) | xor
  --fill RULE        evenodd (default; also even-odd) | nonzero | positive |
                     negative | abs-geq-two: the rule of A, and of B unless
                     --clip-fill is given
  --clip-fill RULE   B's own rule
  --batch FILE       one case per line, A<TAB>B ('-': stdin); no operands then
  --lines            clip the polylines A by the region of B
  --outside          with --lines: the parts outside instead of inside
  --kernel K         float (default) | fixed | exact
  --frac-bits F      fractional bits of the fixed kernel, 0..24 (default 8)
  --decimal          write fixed and exact coordinates as decimals instead of
                     exact p/q tokens
  --jobs N           --batch: compute the lines on N threads (default, and 0:
                     every hardware thread); the output is the same for any N
  --stats            after a successful run, one line per case on stderr:
                     'boolean: [line N: ]path=P polygons=N holes=H vertices=V
                     area=A' (--lines: 'parts=N vertices=V'), then
                     'peak_rss_kib=K' (the process's peak resident set so far)
  -h, --help         this text

Path: simple, touching, general (edges cross: exact crossings in the exact
kernel, snap rounding to the grid in fixed and float) or convex (the
convex-window clipper, for an intersection with one strictly convex ring).
Numbers are read as exact decimals or p/q rationals and converted per kernel
as in 'clipkit clip'.

examples:
  clipkit boolean --op intersection 'POLYGON((0 0, 2 0, 2 2, 0 2, 0 0))' \
      'POLYGON((1 1, 3 1, 3 3, 1 3, 1 1))'
  MULTIPOLYGON(((1 1, 2 1, 2 2, 1 2, 1 1)))
  clipkit boolean --op union --fill nonzero --kernel exact \
      'POLYGON((0 0, 2 2, 2 0, 0 2, 0 0))' 'POLYGON EMPTY'
  MULTIPOLYGON(((0 0, 1 1, 0 2, 0 0)), ((1 1, 2 0, 2 2, 1 1)))
  printf 'POLYGON((0 0,2 0,2 2,0 2,0 0))\tPOLYGON((1 0,3 0,3 1,1 1,1 0))\n' |
      clipkit boolean --op difference --batch -
  MULTIPOLYGON(((0 0, 1 0, 1 1, 2 1, 2 2, 0 2, 0 0)))

exit status: 0 ok, 2 bad input or usage (nothing is written to stdout).
)";

// ---- reading operands ----

// One POLYGON / MULTIPOLYGON / LINESTRING of an operand, with where its
// errors are reported: CliError{where, label + what}.
struct Part {
  io::Geometry g;    // the exact reading, or
  io::GeometryD gd;  // the float kernel's fast reading (when `fast`)
  bool fast = false;
  std::string where;
  std::string label;
};

bool blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f';
}
bool alpha(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

bool is_wkt_keyword(std::string_view w) {
  static constexpr std::string_view kKeywords[] = {
      "POLYGON", "MULTIPOLYGON", "GEOMETRYCOLLECTION", "LINESTRING", "MULTILINESTRING", "POINT"};
  for (std::string_view k : kKeywords) {
    if (k.size() != w.size()) continue;
    bool same = true;
    for (std::size_t i = 0; i < k.size() && same; ++i)
      same = (w[i] >= 'a' && w[i] <= 'z' ? static_cast<char>(w[i] - 'a' + 'A') : w[i]) == k[i];
    if (same) return true;
  }
  return false;
}

// Whether an operand argument is WKT text (else a file name).
bool looks_like_wkt(std::string_view arg) {
  std::size_t p = 0;
  while (p < arg.size() && blank(arg[p])) ++p;
  const std::size_t b = p;
  while (p < arg.size() && alpha(arg[p])) ++p;
  return is_wkt_keyword(arg.substr(b, p - b)) &&
         (p == arg.size() || blank(arg[p]) || arg[p] == '(');
}

template <class T>
void add_parts(std::vector<io::BasicWktMember<T>>&& members, const std::string& where,
               const std::string& label, std::vector<Part>& out) {
  for (auto& m : members) {
    Part& p = out.emplace_back();
    if constexpr (std::is_same_v<T, double>) {
      p.gd = std::move(m.geometry);
      p.fast = true;
    } else {
      p.g = std::move(m.geometry);
    }
    p.where = where;
    p.label = label + m.label;
  }
}

// Parses text as one operand (by the fast reader when `fast`, falling back
// to the exact one); errors become CliError{where, label + what}.
void read_text(std::string_view text, io::MemberKinds kinds, bool fast, const std::string& where,
               std::vector<Part>& out) {
  if (fast)
    if (auto m = io::parse_wkt_members_float(text, kinds)) {
      add_parts(std::move(*m), where, "", out);
      return;
    }
  try {
    add_parts(io::parse_wkt_members(text, kinds), where, "", out);
  } catch (const InvalidInput& ex) {
    throw CliError{where, ex.what()};
  }
}

// The operand argument `arg` (A or B): WKT text, '-' or a file of lines.
// `fast`: the float kernel's fast reading (io::parse_wkt_float).
std::vector<Part> read_operand(const std::string& arg, const std::string& name,
                               io::MemberKinds kinds, bool fast) {
  std::vector<Part> out;
  if (arg != "-" && looks_like_wkt(arg)) {
    read_text(arg, kinds, fast, name, out);
    return out;
  }
  const std::string text = read_input(arg);
  const std::string prefix = arg == "-" ? std::string("stdin") : arg;
  const auto lines = split_lines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (skip_line(lines[i])) continue;
    read_text(lines[i], kinds, fast, prefix + ": " + input_line_where(i + 1), out);
  }
  return out;
}

// ---- conversion and output ----

// All rings of the parts, as written (closing points dropped).
template <Kernel K>
std::vector<Ring<typename K::FT>> kernel_rings(const K& k, const std::vector<Part>& parts) {
  std::vector<Ring<typename K::FT>> rings;
  auto add = [&](const auto& polys) {
    for (std::size_t m = 0; m < polys.size(); ++m)
      for (std::size_t r = 0; r < polys[m].rings.size(); ++r) {
        const auto& in = polys[m].rings[r];
        Ring<typename K::FT> ring;
        ring.reserve(in.size() - 1);
        for (std::size_t i = 0; i + 1 < in.size(); ++i)
          ring.push_back(kernel_point(k, in[i], [&] {
            return (polys.size() > 1 ? "polygon " + std::to_string(m + 1) + " " : "") + "ring " +
                   std::to_string(r + 1) + " point " + std::to_string(i + 1);
          }));
        rings.push_back(std::move(ring));
      }
  };
  for (const Part& part : parts) {
    try {
      part.fast ? add(part.gd.polygons) : add(part.g.polygons);
    } catch (const InvalidInput& ex) {
      throw CliError{part.where, part.label + ex.what()};
    }
  }
  return rings;
}

template <Kernel K>
std::vector<Polyline<typename K::FT>> kernel_lines(const K& k, const std::vector<Part>& parts) {
  std::vector<Polyline<typename K::FT>> lines;
  auto add = [&](const auto& points) {
    Polyline<typename K::FT> line;
    for (std::size_t i = 0; i < points.size(); ++i)
      line.push_back(kernel_point(k, points[i], [&] { return "point " + std::to_string(i + 1); }));
    lines.push_back(std::move(line));
  };
  for (const Part& part : parts) {
    try {
      part.fast ? add(part.gd.points) : add(part.g.points);
    } catch (const InvalidInput& ex) {
      throw CliError{part.where, part.label + ex.what()};
    }
  }
  return lines;
}

template <Kernel K>
void append_point(const K& k, std::string& s, const Point2<typename K::FT>& p, const Settings& st) {
  s += io::format(k, p.x, st.style);
  s += ' ';
  s += io::format(k, p.y, st.style);
}

template <Kernel K>
void append_ring(const K& k, std::string& s, const Ring<typename K::FT>& r, const Settings& st) {
  s += '(';
  for (std::size_t i = 0; i <= r.size(); ++i) {
    if (i) s += ", ";
    append_point(k, s, r[i % r.size()], st);
  }
  s += ')';
}

template <Kernel K>
std::string multipolygon_wkt(const K& k, const MultiPolygon<typename K::FT>& mp,
                             const Settings& st) {
  if (mp.empty()) return "MULTIPOLYGON EMPTY\n";
  std::string s = "MULTIPOLYGON(";
  for (std::size_t p = 0; p < mp.size(); ++p) {
    s += p ? ", (" : "(";
    append_ring(k, s, mp[p].outer(), st);
    for (const auto& h : mp[p].holes()) {
      s += ", ";
      append_ring(k, s, h, st);
    }
    s += ')';
  }
  return s + ")\n";
}

template <Kernel K>
std::string multilinestring_wkt(const K& k, const std::vector<Polyline<typename K::FT>>& lines,
                                const Settings& st) {
  if (lines.empty()) return "MULTILINESTRING EMPTY\n";
  std::string s = "MULTILINESTRING(";
  for (std::size_t l = 0; l < lines.size(); ++l) {
    s += l ? ", (" : "(";
    for (std::size_t i = 0; i < lines[l].size(); ++i) {
      if (i) s += ", ";
      append_point(k, s, lines[l][i], st);
    }
    s += ')';
  }
  return s + ")\n";
}

// The exact area of a result, in input units.
template <Kernel K>
Rational result_area(const K& k, const MultiPolygon<typename K::FT>& mp) {
  Rational twice(0);
  for (const auto& p : mp)
    for (std::size_t r = 0; r < p.num_rings(); ++r) twice += twice_signed_area<K>(p.ring(r));
  const Rational unit = io::grid_unit(k);
  return twice * unit * unit / 2;
}

struct BooleanSettings {
  Settings common;
  BooleanOp op = BooleanOp::intersection;
  BooleanOptions opts;
  bool lines = false;
  bool outside = false;
  bool stats = false;  // --stats: the fields are computed only then (the area is exact)
};

// One case: the output line; `stats` gets its --stats fields (with --stats).
template <Kernel K>
std::string run_case(const K& k, const std::vector<Part>& a, const std::vector<Part>& b,
                     const BooleanSettings& s, const std::string& where, std::string& stats) {
  using FT = typename K::FT;
  const auto clip = kernel_rings(k, b);
  try {
    if (s.lines) {
      const auto lines = kernel_lines(k, a);
      const auto r = clip_polylines<K>(std::span<const Polyline<FT>>(lines),
                                       std::span<const Ring<FT>>(clip), s.opts.clip_rule());
      const auto& parts = s.outside ? r.outside : r.inside;
      std::size_t v = 0;
      for (const auto& l : parts) v += l.size();
      stats = "parts=" + std::to_string(parts.size()) + " vertices=" + std::to_string(v);
      return multilinestring_wkt(k, parts, s.common);
    }
    const auto subject = kernel_rings(k, a);
    const auto r = boolean_op<K>(s.op, std::span<const Ring<FT>>(subject),
                                 std::span<const Ring<FT>>(clip), s.opts);
    if (!s.stats) return multipolygon_wkt(k, r.polygons, s.common);
    std::size_t holes = 0, v = 0;
    for (const auto& p : r.polygons) {
      holes += p.holes().size();
      v += p.num_vertices();
    }
    const Rational area = result_area(k, r.polygons);
    stats = "path=" + std::string(to_string(r.path)) +
            " polygons=" + std::to_string(r.polygons.size()) + " holes=" + std::to_string(holes) +
            " vertices=" + std::to_string(v) +
            " area=" + io::format_derived(k, area, s.common.style);
    return multipolygon_wkt(k, r.polygons, s.common);
  } catch (const InvalidInput& ex) {
    throw CliError{where, ex.what()};
  }
}

FillRule fill_option(const ParsedArgs& a, std::string_view name) {
  const std::string v = a.get(name, "");
  const auto f = parse_fill_rule(v);
  if (!f)
    throw CliError{"--" + std::string(name),
                   "unknown fill rule '" + excerpt(v) +
                       "' (expected evenodd, nonzero, positive, negative or abs-geq-two)"};
  return *f;
}

}  // namespace

int run_boolean(const std::vector<std::string>& args, std::string& out) {
  const ParsedArgs a = parse_args("boolean", args,
                                  {{"op", true},
                                   {"fill", true},
                                   {"clip-fill", true},
                                   {"batch", true},
                                   {"lines", false},
                                   {"outside", false},
                                   {"kernel", true},
                                   {"frac-bits", true},
                                   {"decimal", false},
                                   {"stats", false},
                                   {"jobs", true}});
  if (a.help) {
    out = kBooleanHelp;
    return 0;
  }
  const std::string see = " (see 'clipkit boolean --help')";
  BooleanSettings s;
  s.common = common_settings(a);
  s.lines = a.flag("lines");
  s.outside = a.flag("outside");
  if (s.outside && !s.lines) throw CliError{"boolean", "--outside needs --lines" + see};
  if (s.lines) {
    if (a.has("op"))
      throw CliError{"boolean",
                     "--op is not used with --lines (use --outside for the parts "
                     "outside)" +
                         see};
  } else {
    if (!a.has("op")) throw CliError{"boolean", "missing --op" + see};
    const std::string op = a.get("op", "");
    const auto o = parse_boolean_op(op);
    if (!o)
      throw CliError{"--op", "unknown operation '" + excerpt(op) +
                                 "' (expected intersection, union, difference or xor)"};
    s.op = *o;
  }
  if (a.has("fill")) s.opts.fill = fill_option(a, "fill");
  if (a.has("clip-fill")) s.opts.clip_fill = fill_option(a, "clip-fill");
  const io::MemberKinds want_a = s.lines ? io::MemberKinds::lines : io::MemberKinds::polygons;
  const bool stats = a.flag("stats");
  s.stats = stats;

  const unsigned jobs = parse_jobs(a);
  // The float kernel reads doubles directly where that is exact
  // (io::parse_wkt_float); everything else, and every error, the exact way.
  const bool fast = s.common.kernel == KernelId::float_kernel;
  std::string result, stats_text;
  auto run = [&](const std::vector<Part>& pa, const std::vector<Part>& pb, const std::string& where,
                 const std::string& stats_prefix, std::string& res, std::string& st) {
    std::string line_stats;
    res = with_kernel(
        s.common, [&]<Kernel K>(const K& k) { return run_case(k, pa, pb, s, where, line_stats); });
    if (stats) st = "boolean: " + stats_prefix + line_stats + peak_memory_field() + "\n";
  };

  if (a.has("batch")) {
    if (!a.positional.empty())
      throw CliError{"boolean", "--batch takes no operands, got '" + excerpt(a.positional.front()) +
                                    "'" + see};
    const std::string text = read_input(a.get("batch", "-"));
    const auto lines = split_lines(text);
    // Each line read and computed on its own, on --jobs threads; the output
    // and the error (the first bad line's) are those of the lines in order.
    std::vector<std::string> res(lines.size()), st(lines.size());
    parallel_for(lines.size(), jobs, [&](std::size_t i) {
      if (skip_line(lines[i])) return;
      const std::string where = input_line_where(i + 1);
      std::vector<Part> pa, pb;
      if (fast)
        if (auto pair = io::parse_wkt_pair_float(lines[i], want_a)) {
          add_parts(std::move(pair->a), where, "A: ", pa);
          add_parts(std::move(pair->b), where, "B: ", pb);
          run(pa, pb, where, where + ": ", res[i], st[i]);
          return;
        }
      try {
        io::WktPair pair = io::parse_wkt_pair(lines[i], want_a);
        add_parts(std::move(pair.a), where, "A: ", pa);
        add_parts(std::move(pair.b), where, "B: ", pb);
      } catch (const InvalidInput& ex) {
        throw CliError{where, ex.what()};
      }
      run(pa, pb, where, where + ": ", res[i], st[i]);
    });
    for (std::size_t i = 0; i < lines.size(); ++i) {
      result += res[i];
      stats_text += st[i];
    }
  } else {
    if (a.positional.size() != 2)
      throw CliError{"boolean", "expected two operands A and B, got " +
                                    std::to_string(a.positional.size()) + see};
    if (a.positional[0] == "-" && a.positional[1] == "-")
      throw CliError{"boolean", "only one operand can be '-' (stdin)"};
    const auto pa = read_operand(a.positional[0], "A", want_a, fast);
    const auto pb = read_operand(a.positional[1], "B", io::MemberKinds::polygons, fast);
    run(pa, pb, "boolean", "", result, stats_text);
  }
  out = std::move(result);
  if (!stats_text.empty()) std::fputs(stats_text.c_str(), stderr);
  return 0;
}

}  // namespace clipkit::cli
