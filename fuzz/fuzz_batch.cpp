// libFuzzer harness for the line format of `clipkit boolean --batch`
// ("A<TAB>B", io::parse_wkt_pair, the reader the CLI uses): the bytes are
// split into lines as the CLI does and each line is read with A as polygons
// and, with --lines, as polylines. Contract: a pair of operands or
// InvalidInput (short message), and every member of A and B has the kind
// that was asked for.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "clipkit/io/wkt.hpp"
#include "fuzz_parser.hpp"

namespace ck = clipkit;
namespace io = clipkit::io;

namespace {

constexpr std::string_view kHarness = "fuzz_batch";

bool is_polygonal(const io::Geometry& g) {
  return g.type == io::GeometryType::polygon || g.type == io::GeometryType::multipolygon;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > ck::fuzz::kMaxParserInput) return 0;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string_view rest = input;
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    std::string_view line = rest.substr(0, nl);
    rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    for (const auto kinds : {io::MemberKinds::polygons, io::MemberKinds::lines})
      ck::fuzz::expect_parse_or_invalid(kHarness, line, [&] {
        const io::WktPair pair = io::parse_wkt_pair(line, kinds);
        for (const auto& m : pair.a)
          if (kinds == io::MemberKinds::polygons ? !is_polygonal(m.geometry)
                                                 : m.geometry.type != io::GeometryType::linestring)
            ck::fuzz::parser_violation(kHarness, line, "A has a member of the wrong kind");
        for (const auto& m : pair.b)
          if (!is_polygonal(m.geometry))
            ck::fuzz::parser_violation(kHarness, line, "B has a member that is not polygonal");
      });
  }
  return 0;
}
