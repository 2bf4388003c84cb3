#include "planner/reps/crawl_representation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/reps/biped_representation.h"
#include "tests/unit/planner_test_worlds.h"

namespace hmp::planner {
namespace {

TEST(CrawlRepresentation, TenCentimetresForwardBackAndFortyFiveDegreeTurns) {
  const auto& p = CrawlRepresentation::Primitives();
  ASSERT_EQ(p.size(), 4u);
  int moves = 0, turns = 0;
  for (const auto& q : p) {
    if (q.turn_bins == 0) {
      ++moves;
      EXPECT_NEAR(std::abs(q.forward), 0.10, 1e-12);
    } else {
      ++turns;
      EXPECT_EQ(q.forward, 0.0);
      EXPECT_NEAR(std::abs(q.turn_bins) * kYawStep, M_PI / 4, 1e-12);
    }
  }
  EXPECT_EQ(moves, 2);
  EXPECT_EQ(turns, 2);
  EXPECT_GT(p[0].forward * p[1].forward, -1.0);  // sanity
}

TEST(CrawlRepresentation, FitsUnderLowCeilingThatBlocksStanding) {
  WorldModel w = testing::FlatWorld(-2, 4, -2, 2);
  // Ceiling slab z in [1.0, 1.1] over x in [1, 3].
  testing::AddObstacle(&w, "ceiling", 2.0, 0.0, 1.05, 1.0, 1.0, 0.05);
  Terrain terrain(w);
  CrawlRepresentation crawl(terrain, RobotGeometry{}, CostModel{});
  auto under = crawl.MakeState(2.0, 0.0, 0.0);
  ASSERT_TRUE(under);
  ActionKind kind;
  double cost;
  auto n = crawl.Apply(*under, CrawlRepresentation::Primitives()[0], &kind, &cost);
  ASSERT_TRUE(n);
  EXPECT_EQ(kind, ActionKind::kCrawlForward);
  EXPECT_TRUE(IsExecutable(kind));
  EXPECT_NEAR(FromCell(n->x) - FromCell(under->x), 0.10, 0.011);
  // A wall at crawl height blocks.
  testing::AddObstacle(&w, "beam", 3.5, 0.0, 0.5, 0.05, 2.0, 0.5);
  Terrain walled(w);
  CrawlRepresentation blocked(walled, RobotGeometry{}, CostModel{});
  EXPECT_FALSE(blocked.MakeState(3.2, 0.0, 0.0));
  // Unsupported: hind limbs off the floor's edge.
  EXPECT_FALSE(crawl.MakeState(-1.8, 0.0, 0.0));
  // The standing body does not fit under the ceiling.
  BipedRepresentation biped(terrain, RobotGeometry{}, CostModel{});
  auto standing = biped.MakeState({2.0, 0.11, 0, 0}, {2.0, -0.11, 0, 0}, Foot::kLeft, true);
  ASSERT_TRUE(standing);
  EXPECT_FALSE(biped.IsValid(*standing));
}

}  // namespace
}  // namespace hmp::planner
