// The seed chapter's figures as exact data, shared by the unit tests and the
// demo report (public: a textbook case for anyone's clipper or tessellator).
#pragma once

#include <array>

#include "clipkit/core/polygon.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit::testing {

// Figure 7.10: the concave polygon (a comb of three teeth hanging from a bar)
// that a window whose top edge crosses the teeth cuts into three pieces;
// counter-clockwise, 16 vertices, integer coordinates.
inline Ring<Rational> seed_concave_comb() {
  static constexpr std::array<std::array<int, 2>, 16> kComb = {{{11, 14},
                                                                {0, 14},
                                                                {0, 12},
                                                                {1, 12},
                                                                {1, 5},
                                                                {2, 5},
                                                                {2, 12},
                                                                {4, 12},
                                                                {4, 5},
                                                                {5, 5},
                                                                {5, 12},
                                                                {7, 12},
                                                                {7, 5},
                                                                {8, 5},
                                                                {8, 12},
                                                                {11, 12}}};
  Ring<Rational> r;
  for (const auto& p : kComb) r.push_back({Rational(p[0]), Rational(p[1])});
  return r;
}

}  // namespace clipkit::testing
