#include <gtest/gtest.h>
#include "clipkit/clipkit.hpp"
#include "clipkit/oracle/line_oracle.hpp"
TEST(Smoke, Builds) {
  using namespace clipkit;
  auto r = clip(Segment2<double>{{-1, 0.5}, {2, 0.5}}, Box2<double>{0, 0, 1, 1});
  EXPECT_EQ(r.status, ClipStatus::clipped);
  EXPECT_EQ(r.segment.a.x, 0);
  EXPECT_EQ(r.segment.b.x, 1);
}
