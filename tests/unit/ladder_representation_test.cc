#include "planner/reps/ladder_representation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/reps/multi_rep_graph.h"
#include "tests/unit/planner_test_worlds.h"

namespace hmp::planner {
namespace {

// Floor, platform y in [1, 3] at z = 1.5, ladder at y = 0.82 with rungs 0.3 ... 1.5.
WorldModel LadderWorld() {
  WorldModel w = testing::FlatWorld(-2, 2, -2, 3);
  testing::AddPlatform(&w, "top", 0.0, 2.0, 1.5, 1.0, 1.5);
  testing::AddLadder(&w, -0.3, 0.3, 0.82, 0.3, 0.3, 5);
  return w;
}

TEST(LadderRepresentation, FindsLadderStancesAndMovesAllFourLimbsOneRung) {
  const WorldModel w = LadderWorld();
  Terrain terrain(w);
  LadderRepresentation rep(terrain, RobotGeometry{}, CostModel{});
  ASSERT_EQ(rep.ladders().size(), 1u);
  const Ladder& l = rep.ladders()[0];
  EXPECT_EQ(l.num_rungs(), 5);
  EXPECT_NEAR(l.behind.y(), 1.0, 1e-9);
  ASSERT_TRUE(l.base_height);
  EXPECT_NEAR(*l.base_height, 0.0, 1e-9);
  ASSERT_TRUE(l.top_height);
  EXPECT_NEAR(*l.top_height, 1.5, 1e-9);
  LadderState s{0, 0};
  ASSERT_TRUE(rep.IsValid(s));
  ActionKind kind;
  double cost;
  EXPECT_FALSE(rep.Apply(s, -1, &kind, &cost));
  auto up = rep.Apply(s, +1, &kind, &cost);
  ASSERT_TRUE(up);
  EXPECT_EQ(kind, ActionKind::kLadderUp);
  const LadderGrasp a = rep.Waypoint(s), b = rep.Waypoint(*up);
  for (int limb = 0; limb < kNumLimbs; ++limb) {
    EXPECT_NEAR(b.targets[limb].position.z() - a.targets[limb].position.z(), 0.3, 1e-9) << limb;
    EXPECT_TRUE(b.hooked[limb]);
  }
  // Hands three rungs above the feet.
  EXPECT_NEAR(a.targets[LimbIndex(Limb::kLeftArm)].position.z(), 1.2, 1e-9);
}

TEST(LadderRepresentation, MountFromSpecialStanceAndDismountOnTop) {
  const WorldModel w = LadderWorld();
  Terrain terrain(w);
  GoalRegion goal;
  goal.position = {0.0, 2.0, 1.5};
  MultiRepGraph graph(terrain, RobotGeometry{}, CostModel{}, goal);
  std::string why;
  const StateId start = graph.AddStart(0.0, 0.3, M_PI / 2, &why);
  ASSERT_NE(start, kInvalidStateId) << why;
  std::vector<Successor> succ;
  graph.GetSuccessors(start, &succ);
  StateId stance = kInvalidStateId;
  for (const auto& s : succ) {
    if (static_cast<ActionKind>(s.action_id) == ActionKind::kLadderStance) stance = s.id;
  }
  ASSERT_NE(stance, kInvalidStateId);
  std::vector<Successor> mount;
  graph.GetSuccessors(stance, &mount);
  ASSERT_EQ(mount.size(), 1u);
  EXPECT_EQ(graph.RepresentationOf(mount[0].id), Representation::kLadder);
  // Top rung (z 1.5 = platform): dismount onto the platform.
  const StateId top = graph.AddLadder({0, 4});
  std::vector<Successor> off;
  graph.GetSuccessors(top, &off);
  bool dismounts = false;
  for (const auto& s : off) {
    if (static_cast<ActionKind>(s.action_id) == ActionKind::kDismountTop) {
      dismounts = true;
      EXPECT_NEAR(graph.Reference(s.id).z(), 1.5, 0.01);
    }
  }
  EXPECT_TRUE(dismounts);
}

// A ladder wider than the hands' spread on the rungs (1.0 m, a body 0.66 m wide passes between
// its stiles): above the top rung the hands hold the stiles beside the rungs' ends, so the
// grasps up to the dismount exist.
TEST(LadderRepresentation, HandsHoldTheStilesOfAWideLadderAboveItsTopRung) {
  WorldModel w = testing::FlatWorld(-2, 2, -2, 3);
  testing::AddPlatform(&w, "top", 0.0, 2.0, 1.5, 1.0, 1.5);
  testing::AddLadder(&w, -0.5, 0.5, 0.82, 0.3, 0.3, 5);
  Terrain terrain(w);
  LadderRepresentation rep(terrain, RobotGeometry{}, CostModel{});
  ASSERT_EQ(rep.ladders().size(), 1u);
  const Ladder& l = rep.ladders()[0];
  ASSERT_EQ(l.num_rungs(), 5);
  for (int k = 0; k < l.num_rungs(); ++k) {
    ASSERT_TRUE(l.grasps[k].has_value()) << "feet on rung " << k;
    for (Limb arm : {Limb::kLeftArm, Limb::kRightArm}) {
      const Eigen::Vector3d& hand = l.grasps[k]->targets[LimbIndex(arm)].position;
      if (k + RobotGeometry{}.hand_rung_offset < l.num_rungs()) {
        EXPECT_NEAR(std::abs(hand.x()), RobotGeometry{}.ladder_hand_spread, 1e-9);
      } else {
        EXPECT_NEAR(std::abs(hand.x()), 0.52, 1e-9) << "on a stile, feet on rung " << k;
      }
    }
  }
}

}  // namespace
}  // namespace hmp::planner
