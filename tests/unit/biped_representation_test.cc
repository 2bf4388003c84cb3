#include "planner/reps/biped_representation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/reps/multi_rep_graph.h"
#include "tests/unit/planner_test_worlds.h"

namespace hmp::planner {
namespace {

TEST(BipedRepresentation, FifteenPrimitivesThirteenForwardTwoTurning) {
  const auto& p = BipedRepresentation::Primitives();
  ASSERT_EQ(p.size(), 15u);
  int forward = 0, turning = 0;
  double lo = 1e9, hi = -1e9;
  for (const auto& q : p) {
    if (q.turning) {
      ++turning;
      EXPECT_NE(q.yaw, 0.0);
    } else {
      ++forward;
      EXPECT_EQ(q.yaw, 0.0);
      lo = std::min(lo, q.forward);
      hi = std::max(hi, q.forward);
    }
  }
  EXPECT_EQ(forward, 13);
  EXPECT_EQ(turning, 2);
  EXPECT_NEAR(lo, 0.02, 1e-12);
  EXPECT_NEAR(hi, 0.24, 1e-12);
}

TEST(BipedRepresentation, StepsStayOnSupportAndOutOfCrawlZones) {
  WorldModel w = testing::FlatWorld(-1, 1, -1, 1);
  testing::AddCrawlZone(&w, 0.3, 1.0, -1.0, 1.0);
  Terrain terrain(w);
  BipedRepresentation biped(terrain, RobotGeometry{}, CostModel{});
  auto s = biped.MakeState({0.0, 0.11, 0, 0}, {0.0, -0.11, 0, 0}, Foot::kLeft, true);
  ASSERT_TRUE(s);
  ASSERT_TRUE(biped.IsValid(*s));
  ActionKind kind;
  double cost;
  // 24 cm ahead puts the sole's toe at 0.36: inside the zone.
  EXPECT_FALSE(biped.Apply(*s, kLeft, {0.24, 0.0, false}, &kind, &cost));
  auto n = biped.Apply(*s, kLeft, {0.12, 0.0, false}, &kind, &cost);
  ASSERT_TRUE(n);
  EXPECT_EQ(kind, ActionKind::kBipedStep);
  EXPECT_TRUE(IsExecutable(kind));
  EXPECT_GT(cost, 0.0);
  EXPECT_EQ(n->pivot, kRight);  // the right foot stayed
  // Off the floor's edge.
  auto edge = biped.MakeState({0.95, 0.11, 0, 0}, {0.95, -0.11, 0, 0}, Foot::kLeft, true);
  EXPECT_FALSE(edge);
}

// A wall face along y = -0.42: standing with the feet midpoint at y = 0 clears it (the body box
// reaches 0.37 m to the side), but a swing whose pivot is the right sole (y = -0.11) carries the
// body 0.11 m towards the wall: that state is refused.
TEST(BipedRepresentation, BodySwaysOverThePivotSole) {
  WorldModel w = testing::FlatWorld(-1, 1, -1, 1);
  testing::AddObstacle(&w, "wall", 0.0, -0.52, 1.0, 1.0, 0.1, 1.0);
  Terrain terrain(w);
  const RobotGeometry g;
  BipedRepresentation biped(terrain, g, CostModel{});
  ASSERT_GT(0.42 - g.stand_body_half.y(), 0.0);         // the midpoint box is clear
  ASSERT_LT(0.42 - 0.11 - g.stand_body_half.y(), 0.0);  // the right-pivot box is not
  auto s = biped.MakeState({0.0, 0.11, 0, 0}, {0.0, -0.11, 0, 0}, Foot::kLeft, true);
  ASSERT_TRUE(s);
  EXPECT_TRUE(biped.IsValid(*s));  // the start: no swing carried the body there
  ActionKind kind;
  double cost;
  // Moving the left foot keeps the right one as the pivot, beside the wall: refused.
  EXPECT_FALSE(biped.Apply(*s, kLeft, {0.12, 0.0, false}, &kind, &cost));
  // Moving the right foot pivots on the left sole, away from the wall: fine.
  EXPECT_TRUE(biped.Apply(*s, kRight, {0.12, 0.0, false}, &kind, &cost));
}

TEST(BipedRepresentation, StairStepsAreNotExecutable) {
  WorldModel w = testing::FlatWorld(-1, 2, -1, 1);
  Surface tread = testing::Box("step_1", 0.5, 0.0, 0.15, 0.6, 1.0 / 6.0);
  w.stair_treads.push_back(tread);
  w.collision_geometry.push_back({"step_1", SemanticClass::kStair, tread.shape});
  Terrain terrain(w);
  BipedRepresentation biped(terrain, RobotGeometry{}, CostModel{});
  // Feet with their hook tips 5 mm before the riser (x = 0.35; the hook reaches 0.195 m ahead of
  // the sole centre). A foot on the tread keeps its hook out of the next riser (none here) and
  // overhangs the tread's back edge by at most 3 cm: its centre lies in [0.44, 0.455].
  auto s = biped.MakeState({0.15, 0.11, 0, 0}, {0.15, -0.11, 0, 0}, Foot::kLeft, true);
  ASSERT_TRUE(s);
  ActionKind kind;
  double cost;
  auto up = biped.Apply(*s, kRight, {0.30, 0.0, false}, &kind, &cost);
  ASSERT_TRUE(up);
  EXPECT_EQ(kind, ActionKind::kBipedStairStep);
  EXPECT_FALSE(IsExecutable(kind));
  EXPECT_EQ(up->z[kRight], ToCell(1.0 / 6.0));
  EXPECT_EQ(up->x[kRight], ToCell(0.45));
  // The heel 8 cm over the edge: the step slides onto the tread (the shortest slide, at most 8 cm).
  auto slid = biped.Apply(*s, kRight, {0.24, 0.0, false}, &kind, &cost);
  ASSERT_TRUE(slid);
  EXPECT_EQ(slid->x[kRight], ToCell(0.44));
  EXPECT_EQ(kind, ActionKind::kBipedStairStep);
  // The hook over the tread, the centre on the floor: no level change, rejected.
  EXPECT_FALSE(biped.Apply(*s, kRight, {0.06, 0.0, false}, &kind, &cost));
  // Too far from the tread's face to slide onto it.
  EXPECT_FALSE(biped.Apply(*s, kRight, {0.12, 0.0, false}, &kind, &cost));
}

TEST(BipedRepresentation, StartInsideCrawlZoneMustKneel) {
  WorldModel w = testing::FlatWorld(-2, 3, -1.5, 1.5);
  testing::AddCrawlZone(&w, -0.5, 0.5, -1.5, 1.5);
  Terrain terrain(w);
  GoalRegion goal;
  goal.position = {2.0, 0.0, 0.0};
  MultiRepGraph graph(terrain, RobotGeometry{}, CostModel{}, goal);
  std::string why;
  const StateId start = graph.AddStart(0.0, 0.0, 0.0, &why);
  ASSERT_NE(start, kInvalidStateId) << why;
  std::vector<Successor> succ;
  graph.GetSuccessors(start, &succ);
  ASSERT_EQ(succ.size(), 1u);  // no footstep, only the (special) squared stance
  EXPECT_EQ(static_cast<ActionKind>(succ[0].action_id), ActionKind::kSquareUp);
  std::vector<Successor> next;
  graph.GetSuccessors(succ[0].id, &next);
  ASSERT_EQ(next.size(), 1u);  // the special state only projects into crawl
  EXPECT_EQ(graph.RepresentationOf(next[0].id), Representation::kCrawl);
  EXPECT_EQ(static_cast<ActionKind>(next[0].action_id), ActionKind::kKneel);
}

}  // namespace
}  // namespace hmp::planner
