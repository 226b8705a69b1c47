// libFuzzer harness for the OBJ and MTL readers (src/raster/scene.cpp). The
// bytes up to the first NUL are the OBJ text; the bytes after it are the
// text of every material library it names (mtllib). Contract: a mesh or
// InvalidInput (short message); a parsed mesh passes raster::validate, and
// parse_mtl on the library text gives a material list or InvalidInput.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "clipkit/raster/scene.hpp"
#include "fuzz_parser.hpp"

namespace ck = clipkit;
namespace raster = clipkit::raster;

namespace {

constexpr std::string_view kHarness = "fuzz_obj";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > ck::fuzz::kMaxParserInput) return 0;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string_view obj = input.substr(0, nul);
  const std::string_view mtl =
      nul == std::string_view::npos ? std::string_view{} : input.substr(nul + 1);
  const raster::MtlReader read_mtl = [&](std::string_view name) -> std::optional<std::string> {
    if (name == "missing.mtl") return std::nullopt;
    return std::string(mtl);
  };
  ck::fuzz::expect_parse_or_invalid(kHarness, input, [&] {
    const raster::Mesh m = raster::parse_obj(obj, "fuzz.obj", read_mtl);
    try {
      raster::validate(m);
    } catch (const ck::InvalidInput& e) {
      ck::fuzz::parser_violation(kHarness, input,
                                 "a parsed mesh fails validate: " + std::string(e.what()));
    }
  });
  ck::fuzz::expect_parse_or_invalid(kHarness, input,
                                    [&] { (void)raster::parse_mtl(mtl, "fuzz.mtl"); });
  return 0;
}
