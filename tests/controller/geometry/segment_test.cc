// The closest point of a segment: inside, beyond either end, a degenerate segment.
#include "controller/geometry/segment.h"

#include <gtest/gtest.h>

namespace ukemi::geometry {
namespace {

using V2 = Eigen::Vector2d;

TEST(ClosestPointOnSegment, InsideAndBeyondTheEnds) {
  EXPECT_EQ(ClosestPointOnSegment(V2(0, 0), V2(4, 0), V2(1, 3)), V2(1, 0));
  EXPECT_EQ(ClosestPointOnSegment(V2(0, 0), V2(4, 0), V2(-2, 1)), V2(0, 0));
  EXPECT_EQ(ClosestPointOnSegment(V2(0, 0), V2(4, 0), V2(7, -1)), V2(4, 0));
  EXPECT_TRUE(ClosestPointOnSegment(V2(1, 1), V2(3, 3), V2(3, 1)).isApprox(V2(2, 2), 1e-15));
}

TEST(ClosestPointOnSegment, ADegenerateSegmentIsItsPoint) {
  EXPECT_EQ(ClosestPointOnSegment(V2(2, -1), V2(2, -1), V2(5, 5)), V2(2, -1));
}

}  // namespace
}  // namespace ukemi::geometry
