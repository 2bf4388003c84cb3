#include "planner/reps/terrain.h"

#include <gtest/gtest.h>

#include "tests/unit/planner_test_worlds.h"

namespace hmp::planner {
namespace {

// A 10 cm square post at the origin, 1 m high.
WorldModel PostWorld() {
  WorldModel w = testing::FlatWorld(-2, 2, -2, 2);
  testing::AddObstacle(&w, "post", 0.0, 0.0, 0.5, 0.05, 0.05, 0.5);
  return w;
}

// The walking body's sweep (BipedRepresentation) is the box carried from one centre to another:
// what it passes counts, not only where it starts and ends.
TEST(Terrain, SweptBoxMeetsWhatItPassesNotOnlyItsEnds) {
  const WorldModel w = PostWorld();
  const Terrain t(w);
  const Eigen::Vector2d lo(-0.1, -0.1), hi(0.1, 0.1);
  EXPECT_TRUE(t.BoxFree({-0.5, 0.0}, 0.0, lo, hi, 0.2, 1.5, false));
  EXPECT_TRUE(t.BoxFree({0.5, 0.0}, 0.0, lo, hi, 0.2, 1.5, false));
  EXPECT_FALSE(t.SweptBoxFree({-0.5, 0.0}, {0.5, 0.0}, 1.0, 0.0, lo, hi, 0.2, 1.5, false));
  // Passing beside it: the box's own side separates them.
  EXPECT_TRUE(t.SweptBoxFree({-0.5, 0.16}, {0.5, 0.16}, 1.0, 0.0, lo, hi, 0.2, 1.5, false));
  // A zero sweep is the box.
  EXPECT_FALSE(t.SweptBoxFree({0.1, 0.1}, {0.1, 0.1}, 1.0, 0.0, lo, hi, 0.2, 1.5, false));
  // Above the post: nothing in the height range.
  EXPECT_TRUE(t.SweptBoxFree({-0.5, 0.0}, {0.5, 0.0}, 1.0, 0.0, lo, hi, 1.05, 1.5, false));
}

// A diagonal sweep whose bounding box covers the post but whose swept hexagon passes beside it:
// the sweep's own normal is a separating axis (the line x + y = -0.35 is 0.177 m from the post's
// nearest corner, the hexagon reaches 0.141 m from it).
TEST(Terrain, DiagonalSweepSeparatedByItsNormal) {
  const WorldModel w = PostWorld();
  const Terrain t(w);
  const Eigen::Vector2d lo(-0.1, -0.1), hi(0.1, 0.1);
  EXPECT_TRUE(t.SweptBoxFree({-0.6, 0.25}, {0.25, -0.6}, 1.0, 0.0, lo, hi, 0.2, 1.5, false));
  // Turned with the sweep (a box along its way) the same: its corners reach 0.1 m off the line.
  const double c = std::cos(-M_PI / 4), s = std::sin(-M_PI / 4);
  EXPECT_TRUE(t.SweptBoxFree({-0.6, 0.25}, {0.25, -0.6}, c, s, lo, hi, 0.2, 1.5, false));
  // Moved 5 cm towards the post, the hexagon meets it.
  EXPECT_FALSE(t.SweptBoxFree({-0.55, 0.30}, {0.30, -0.55}, 1.0, 0.0, lo, hi, 0.2, 1.5, false));
}

TEST(Terrain, BarsCountOnlyWhenAsked) {
  WorldModel w = testing::FlatWorld(-2, 2, -2, 2);
  Bar rail;
  rail.name = "rail";
  rail.a = {-1.0, 0.0, 1.0};
  rail.b = {1.0, 0.0, 1.0};
  rail.radius = 0.02;
  w.handrails.push_back(rail);
  Shape shape;
  shape.type = ShapeType::kCylinder;
  shape.position = {0.0, 0.0, 1.0};
  shape.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  shape.size = {0.02, 1.0, 0.0};
  w.collision_geometry.push_back({"rail", SemanticClass::kHandrail, shape});
  const Terrain t(w);
  const Eigen::Vector2d lo(-0.1, -0.1), hi(0.1, 0.1);
  EXPECT_TRUE(t.SweptBoxFree({0.0, -0.5}, {0.0, 0.5}, 1.0, 0.0, lo, hi, 0.5, 1.5, false));
  EXPECT_FALSE(t.SweptBoxFree({0.0, -0.5}, {0.0, 0.5}, 1.0, 0.0, lo, hi, 0.5, 1.5, true));
}

}  // namespace
}  // namespace hmp::planner
