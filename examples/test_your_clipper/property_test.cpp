// Property test of my::liang_barsky against clipkit's exact oracle, on the
// degenerate-biased cases of clipkit's generators (RapidCheck + GoogleTest).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <clipkit/testing/generators.hpp>

#include "agrees_with_oracle.hpp"

RC_GTEST_PROP(MyClipper, AgreesWithTheExactOracleOnTheIntegerGrid, ()) {
  // Integer windows and segments near them: edges, corners, zero-length, ...
  const auto [window, segment] = *clipkit::testing::gen_rect_case<clipkit::FixedKernel>();
  RC_PRE(my::on_small_grid(window, segment));  // where plain double decides exactly
  const auto bad = my::disagreement(window, segment);
  if (bad) RC_FAIL(*bad);
}
