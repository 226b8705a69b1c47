// libFuzzer harness for the WKT reader (src/io/wkt.cpp): the bytes are one
// WKT text, read by parse_wkt and by parse_wkt_members (GEOMETRYCOLLECTION,
// MULTILINESTRING). Contract: a geometry or InvalidInput (short message);
// and a geometry read by parse_wkt is written by format_wkt (exact and
// decimal) as text that reads back: the same geometry for exact output.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "clipkit/io/wkt.hpp"
#include "fuzz_parser.hpp"

namespace ck = clipkit;
namespace io = clipkit::io;

namespace {

constexpr std::string_view kHarness = "fuzz_wkt";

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
  for (const auto kinds : {io::MemberKinds::any, io::MemberKinds::polygons, io::MemberKinds::lines})
    ck::fuzz::expect_parse_or_invalid(kHarness, text, [&] {
      const auto members = io::parse_wkt_members(text, kinds, "fuzz");
      for (const auto& m : members)
        if (m.label.size() > 200)
          ck::fuzz::parser_violation(
              kHarness, text, "member label of " + std::to_string(m.label.size()) + " bytes");
    });
  return 0;
}
