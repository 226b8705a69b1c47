// Fill rules: which winding numbers are inside. Shared by scan conversion
// (raster/fill.hpp), tessellation (tess/) and the Boolean operations (clip/).
// The winding number of a point is the sum over rings of the ring's winding
// number around it (counter-clockwise +1), with the rings as given.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace clipkit {

// abs_geq_two: |w| >= 2 (GLU_TESS_WINDING_ABS_GEQ_TWO: where shapes overlap).
enum class FillRule : std::uint8_t { even_odd, nonzero, positive, negative, abs_geq_two };

constexpr bool fills(FillRule r, int winding) {
  switch (r) {
    case FillRule::even_odd:
      return (winding & 1) != 0;
    case FillRule::nonzero:
      return winding != 0;
    case FillRule::positive:
      return winding > 0;
    case FillRule::negative:
      return winding < 0;
    case FillRule::abs_geq_two:
      return winding >= 2 || winding <= -2;
  }
  return false;
}

// "even-odd", "nonzero", "positive", "negative", "abs-geq-two".
constexpr std::string_view to_string(FillRule r) {
  switch (r) {
    case FillRule::even_odd:
      return "even-odd";
    case FillRule::nonzero:
      return "nonzero";
    case FillRule::positive:
      return "positive";
    case FillRule::negative:
      return "negative";
    case FillRule::abs_geq_two:
      return "abs-geq-two";
  }
  return "?";
}

// Also accepts "evenodd", "non-zero" and "absgeqtwo".
constexpr std::optional<FillRule> parse_fill_rule(std::string_view s) {
  if (s == "even-odd" || s == "evenodd") return FillRule::even_odd;
  if (s == "nonzero" || s == "non-zero") return FillRule::nonzero;
  if (s == "positive") return FillRule::positive;
  if (s == "negative") return FillRule::negative;
  if (s == "abs-geq-two" || s == "absgeqtwo") return FillRule::abs_geq_two;
  return std::nullopt;
}

}  // namespace clipkit
