// Andrew's monotone chain on indices: the order and start of the hull, collinear and interior
// points dropped, both tolerances, few points.
#include "controller/geometry/monotone_chain.h"

#include <gtest/gtest.h>

namespace ukemi::geometry {
namespace {

using V2 = Eigen::Vector2d;

TEST(MonotoneChain, CounterClockwiseFromTheLowestPointWithoutCollinearOrInteriorPoints) {
  // A 2 × 1 rectangle's corners (indices 1, 3, 4, 6), an edge midpoint (0) and interior points
  // (2, 5, 7).
  const std::vector<V2> p = {{1, 0}, {0, 0},     {1, 0.5}, {2, 1},
                             {2, 0}, {0.5, 0.5}, {0, 1},   {1.5, 0.2}};
  EXPECT_EQ(MonotoneChain(p, 0.0, 0.0), (std::vector<int>{1, 4, 3, 6}));
}

TEST(MonotoneChain, AreaToleranceDropsNearlyStraightTurns) {
  // (1, 1e-6) bulges out of the bottom edge by 1e-6: a vertex without tolerance, none with an
  // area tolerance above its cross product (2e-6) or a distance tolerance above 1e-6.
  const std::vector<V2> p = {{0, 0}, {1, -1e-6}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_EQ(MonotoneChain(p, 0.0, 0.0), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(MonotoneChain(p, 1e-6, 0.0), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(MonotoneChain(p, 3e-6, 0.0), (std::vector<int>{0, 2, 3, 4}));
  EXPECT_EQ(MonotoneChain(p, 0.0, 0.5e-6), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(MonotoneChain(p, 0.0, 1.5e-6), (std::vector<int>{0, 2, 3, 4}));
}

TEST(MonotoneChain, FewOrCollinearPoints) {
  EXPECT_TRUE(MonotoneChain({}, 0.0, 0.0).empty());
  EXPECT_EQ(MonotoneChain({{3, 4}}, 0.0, 0.0), (std::vector<int>{0}));
  EXPECT_EQ(MonotoneChain({{1, 1}, {0, 0}}, 0.0, 0.0), (std::vector<int>{1, 0}));
  // Collinear: the two ends, the lower first.
  EXPECT_EQ(MonotoneChain({{1, 1}, {3, 3}, {0, 0}, {2, 2}}, 0.0, 0.0), (std::vector<int>{2, 1}));
}

}  // namespace
}  // namespace ukemi::geometry
