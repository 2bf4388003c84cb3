#include "planner/heuristics/grid_dijkstra.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/planner_test_worlds.h"

namespace hmp::planner {
namespace {

double Octile(double dx, double dy) {
  dx = std::abs(dx), dy = std::abs(dy);
  return std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy);
}

GridEdgeCost Length() {
  return [](const LayeredGrid&, int, const LayeredGrid::Edge& e) { return e.length; };
}

TEST(GridDijkstra, FlatFloorGivesOctileDistances) {
  const WorldModel w = testing::FlatWorld(0, 2, 0, 1);
  Terrain terrain(w);
  LayeredGrid grid(terrain, {}, CostModel{});
  const int goal = grid.NodeAt({0.025, 0.025, 0.0});
  ASSERT_GE(goal, 0);
  GridDistances d(grid, {goal}, Length());
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(1.975, 0.975, 0), Eigen::Vector3d(1.025, 0.525, 0),
        Eigen::Vector3d(0.025, 0.975, 0)}) {
    const int n = grid.NodeAt(p, false);
    ASSERT_GE(n, 0);
    const Eigen::Vector3d q = grid.NodePosition(n) - grid.NodePosition(goal);
    EXPECT_NEAR(d.at(n), Octile(q.x(), q.y()), 1e-4) << p.transpose();
  }
}

TEST(GridDijkstra, WallsDetourAndRisersJoinLayers) {
  WorldModel w = testing::FlatWorld(0, 3, 0, 2);
  // A wall across x = 1.5 with a gap at y in [1.6, 2].
  testing::AddObstacle(&w, "wall", 1.5, 0.55, 0.6, 0.1, 1.05, 0.6);  // y in [-0.5, 1.6]
  Terrain terrain(w);
  LayeredGrid grid(terrain, {}, CostModel{});
  const int goal = grid.NodeAt({2.5, 0.2, 0.0});
  GridDistances d(grid, {goal}, Length());
  const int start = grid.NodeAt({0.5, 0.2, 0.0});
  ASSERT_GE(start, 0);
  EXPECT_GT(d.at(start), 2.0 * std::hypot(1.0, 1.4));  // around the wall end at y = 1.6
  EXPECT_TRUE(std::isfinite(d.at(start)));
  // No node inside the wall.
  EXPECT_LT(grid.NodeAt({1.5, 0.5, 0.0}, false), 0);

  // A 1/6 m step is joined to the floor, a 0.5 m platform is not.
  WorldModel s = testing::FlatWorld(0, 3, 0, 1);
  testing::AddPlatform(&s, "high", 2.5, 0.5, 0.5, 0.5, 0.5);
  Surface tread = testing::Box("tread", 1.5, 0.5, 0.15, 0.5, 1.0 / 6.0);
  s.stair_treads.push_back(tread);
  s.collision_geometry.push_back({"tread", SemanticClass::kStair, tread.shape});
  Terrain t2(s);
  LayeredGrid g2(t2, {}, CostModel{});
  const int top = g2.NodeAt({2.5, 0.5, 0.5});
  ASSERT_GE(top, 0);
  GridDistances d2(g2, {g2.NodeAt({0.2, 0.5, 0.0})}, Length());
  EXPECT_TRUE(std::isfinite(d2.at(g2.NodeAt({1.5, 0.5, 1.0 / 6.0}))));
  EXPECT_FALSE(std::isfinite(d2.at(top)));
}

}  // namespace
}  // namespace hmp::planner
