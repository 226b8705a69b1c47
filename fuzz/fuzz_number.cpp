// libFuzzer harness for the number reader (clipkit::parse_rational, behind
// every coordinate of the WKT and clip-homogeneous formats). The bytes are
// one number token. Contract: a rational or InvalidInput (short message),
// with bounded work (the digit and exponent limits of rational.hpp keep
// every value small for GMP); a parsed value's exact text (to_string) and
// decimal text (to_decimal_string, for a terminating decimal exactly) read
// back; each kernel converts it or throws InvalidInput.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "clipkit/core/kernel.hpp"
#include "fuzz_parser.hpp"

namespace ck = clipkit;

namespace {

constexpr std::string_view kHarness = "fuzz_number";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > ck::fuzz::kMaxParserInput) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  ck::fuzz::expect_parse_or_invalid(kHarness, text, [&] {
    const ck::Rational v = ck::parse_rational(text, "fuzz");
    const std::size_t bits =
        mpz_sizeinbase(v.get_num_mpz_t(), 2) + mpz_sizeinbase(v.get_den_mpz_t(), 2);
    if (bits > 80000)
      ck::fuzz::parser_violation(kHarness, text,
                                 "a value of " + std::to_string(bits) + " bits passed the limits");
    // Within the limits (a value with more digits than a number may have,
    // e.g. 10^4 digits times 10^1000, is written but not read back).
    try {
      const std::string exact = ck::to_string(v);
      if (exact.size() <= ck::kMaxNumberDigits && ck::parse_rational(exact) != v)
        ck::fuzz::parser_violation(kHarness, text, "to_string does not read back");
      const std::string decimal = ck::to_decimal_string(v);
      // (A non-terminating value beyond the double range is written as the
      // nearest double, inf: not a number to read back.)
      if (decimal.size() <= ck::kMaxNumberDigits && std::isfinite(ck::round_to_double(v)))
        (void)ck::parse_rational(decimal);
    } catch (const ck::InvalidInput& e) {
      ck::fuzz::parser_violation(
          kHarness, text, "the value's own text does not read back: " + std::string(e.what()));
    }
    auto convert = [&]<ck::Kernel K>(int frac_bits) {
      try {
        (void)K::from_rational(v, frac_bits, "fuzz");
      } catch (const ck::InvalidInput&) {
      }
    };
    convert.template operator()<ck::FloatKernel>(0);
    convert.template operator()<ck::FixedKernel>(8);
    convert.template operator()<ck::FixedKernel>(24);
    convert.template operator()<ck::ExactKernel>(0);
  });
  return 0;
}
