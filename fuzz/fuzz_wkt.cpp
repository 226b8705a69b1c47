// libFuzzer harness for the WKT reader (src/io/wkt.cpp): the bytes are one
// WKT text, read by parse_wkt and by parse_wkt_members (GEOMETRYCOLLECTION,
// MULTILINESTRING). Contract: a geometry or InvalidInput (short message);
// and a geometry read by parse_wkt is written by format_wkt (exact and
// decimal) as text that reads back: the same geometry for exact output.
// The float kernel's fast readers (parse_wkt_float, parse_wkt_members_float)
// either give up or give, bit for bit, the exact reading converted by
// FloatKernel::from_rational (which must then not throw).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "clipkit/core/kernel.hpp"
#include "clipkit/io/wkt.hpp"
#include "fuzz_parser.hpp"

namespace ck = clipkit;
namespace io = clipkit::io;

namespace {

constexpr std::string_view kHarness = "fuzz_wkt";

// Whether the fast reading `d` is the exact reading `g` converted to the
// float kernel, bit for bit.
bool same_as_converted(const io::GeometryD& d, const io::Geometry& g) {
  auto same = [](const std::vector<ck::Point2<double>>& a,
                 const std::vector<ck::Point2<ck::Rational>>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double x = ck::FloatKernel::from_rational(b[i].x, 0);
      const double y = ck::FloatKernel::from_rational(b[i].y, 0);
      if (std::memcmp(&x, &a[i].x, sizeof x) != 0 || std::memcmp(&y, &a[i].y, sizeof y) != 0)
        return false;
    }
    return true;
  };
  if (d.type != g.type || !same(d.points, g.points) || d.polygons.size() != g.polygons.size())
    return false;
  for (std::size_t p = 0; p < d.polygons.size(); ++p) {
    if (d.polygons[p].rings.size() != g.polygons[p].rings.size()) return false;
    for (std::size_t r = 0; r < d.polygons[p].rings.size(); ++r)
      if (!same(d.polygons[p].rings[r], g.polygons[p].rings[r])) return false;
  }
  return true;
}

// The fast reading against the exact one (which must succeed).
void check_fast(std::string_view text, const io::GeometryD& fast, const auto& read_exact,
                std::string_view what) {
  try {
    if (!same_as_converted(fast, read_exact()))
      ck::fuzz::parser_violation(kHarness, text,
                                 std::string(what) + " differs from the exact reading converted");
  } catch (const ck::InvalidInput& e) {
    ck::fuzz::parser_violation(
        kHarness, text, std::string(what) + " read text the exact path rejects: " + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > ck::fuzz::kMaxParserInput) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  ck::fuzz::expect_parse_or_invalid(kHarness, text, [&] {
    const io::Geometry g = io::parse_wkt(text, "fuzz");
    const std::string exact = io::format_wkt(g);
    io::Geometry back;
    try {
      back = io::parse_wkt(exact);
    } catch (const ck::InvalidInput& e) {
      ck::fuzz::parser_violation(kHarness, text,
                                 "format_wkt output does not read back: " + std::string(e.what()));
    }
    if (!(back == g))
      ck::fuzz::parser_violation(kHarness, text, "format_wkt output reads back differently");
    try {
      (void)io::parse_wkt(io::format_wkt(g, io::NumberStyle::decimal));
    } catch (const ck::InvalidInput& e) {
      ck::fuzz::parser_violation(kHarness, text,
                                 "decimal output does not read back: " + std::string(e.what()));
    }
  });
  for (const auto kinds :
       {io::MemberKinds::any, io::MemberKinds::polygons, io::MemberKinds::lines}) {
    ck::fuzz::expect_parse_or_invalid(kHarness, text, [&] {
      const auto members = io::parse_wkt_members(text, kinds, "fuzz");
      for (const auto& m : members)
        if (m.label.size() > 200)
          ck::fuzz::parser_violation(
              kHarness, text, "member label of " + std::to_string(m.label.size()) + " bytes");
    });
    if (const auto fast = io::parse_wkt_members_float(text, kinds)) {
      std::vector<io::WktMember> exact;
      try {
        exact = io::parse_wkt_members(text, kinds);
      } catch (const ck::InvalidInput& e) {
        ck::fuzz::parser_violation(
            kHarness, text,
            "parse_wkt_members_float read text the exact path rejects: " + std::string(e.what()));
      }
      if (exact.size() != fast->size())
        ck::fuzz::parser_violation(kHarness, text, "parse_wkt_members_float: another member count");
      for (std::size_t i = 0; i < exact.size(); ++i)
        if ((*fast)[i].label != exact[i].label)
          ck::fuzz::parser_violation(kHarness, text, "parse_wkt_members_float: another label");
        else
          check_fast(
              text, (*fast)[i].geometry, [&] { return exact[i].geometry; },
              "parse_wkt_members_float");
    }
  }
  if (const auto fast = io::parse_wkt_float(text))
    check_fast(
        text, *fast, [&] { return io::parse_wkt(text); }, "parse_wkt_float");
  return 0;
}
