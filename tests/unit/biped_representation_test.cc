#include "planner/reps/biped_representation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "planner/adaptive/adaptive_planner.h"
#include "planner/reps/multi_rep_graph.h"
#include "tests/unit/planner_test_worlds.h"

namespace hmp::planner {
namespace {

TEST(BipedRepresentation, PaperPrimitivesThenShortBackAndSideSteps) {
  const auto& p = BipedRepresentation::Primitives();
  ASSERT_EQ(p.size(), 18u);
  ASSERT_EQ(BipedRepresentation::kNumPaperPrimitives, 15);
  // The paper's 15: 13 forward (2-24 cm), 2 turning.
  int forward = 0, turning = 0;
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < BipedRepresentation::kNumPaperPrimitives; ++i) {
    const BipedPrimitive& q = p[i];
    EXPECT_EQ(q.lateral, 0.0);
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
  // Then 10 cm back, 10 cm out, 6 cm in; none turns.
  EXPECT_NEAR(p[15].forward, -0.10, 1e-12);
  EXPECT_NEAR(p[16].lateral, 0.10, 1e-12);
  EXPECT_NEAR(p[17].lateral, -0.06, 1e-12);
  for (int i = 15; i < 18; ++i) EXPECT_EQ(p[i].yaw, 0.0);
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

// A wall face along y = -0.42: standing with the feet midpoint at y = 0 clears it (the standing
// box reaches 0.37 m to the side), but the walking controller carries the body over the staying
// sole: a step of the left foot puts the COM over the right sole (y = -0.11), and the walking
// body reaches 0.395 m beyond it.
TEST(BipedRepresentation, WalkingBodyGoesOverTheStayingSole) {
  WorldModel w = testing::FlatWorld(-1, 1, -1, 1);
  testing::AddObstacle(&w, "wall", 0.0, -0.52, 1.0, 1.0, 0.1, 1.0);
  Terrain terrain(w);
  const RobotGeometry g;
  BipedRepresentation biped(terrain, g, CostModel{});
  ASSERT_GT(0.42 - g.stand_body_half.y(), 0.0);            // the standing box is clear
  ASSERT_LT(0.42 - 0.11 + g.walk_body_min.y(), 0.0);       // the body over the right sole is not
  ASSERT_GT(0.42 + g.walk_body_min.y(), 0.0);              // over the midpoint it is clear
  auto s = biped.MakeState({0.0, 0.11, 0, 0}, {0.0, -0.11, 0, 0}, Foot::kLeft, true);
  ASSERT_TRUE(s);
  EXPECT_TRUE(biped.IsValid(*s));
  ActionKind kind;
  double cost;
  // Moving the left foot: the weight goes onto the right sole, beside the wall: refused.
  EXPECT_FALSE(biped.Apply(*s, kLeft, {0.12, 0.0, false}, &kind, &cost));
  // Moving the right foot: over the left sole, away from the wall, then back over the midpoint.
  EXPECT_TRUE(biped.Apply(*s, kRight, {0.12, 0.0, false}, &kind, &cost));
}

// The torso turns over the staying sole during a turning step: the walking body's corners sweep
// out beyond where a straight step puts them. Wall face at y = -0.52 (1.5 cm beyond a straight
// step's reach over the right sole, 0.11 + 0.395 m): the straight step passes, either turn is
// refused (the back or front corner, 0.259 or 0.195 m from the COM, turns towards the wall).
TEST(BipedRepresentation, TurnSweepsTheBodysCorners) {
  WorldModel w = testing::FlatWorld(-1, 1, -1, 1);
  testing::AddObstacle(&w, "wall", 0.0, -0.62, 1.0, 1.0, 0.1, 1.0);
  Terrain terrain(w);
  const RobotGeometry g;
  ASSERT_NEAR(0.11 - g.walk_body_min.y(), 0.505, 1e-9);
  BipedRepresentation biped(terrain, g, CostModel{});
  auto s = biped.MakeState({0.0, 0.11, 0, 0}, {0.0, -0.11, 0, 0}, Foot::kLeft, true);
  ASSERT_TRUE(s);
  ActionKind kind;
  double cost;
  EXPECT_TRUE(biped.Apply(*s, kLeft, {0.04, 0.0, false}, &kind, &cost));
  EXPECT_FALSE(biped.Apply(*s, kLeft, {0.04, 15.0 * M_PI / 180.0, true}, &kind, &cost));
  EXPECT_FALSE(biped.Apply(*s, kLeft, {0.04, -15.0 * M_PI / 180.0, true}, &kind, &cost));
}

// The foot's hook sticks out 0.078 m ahead of the sole plate: a sole whose front is 5 cm from a
// wall is no foothold, 9 cm is.
TEST(BipedRepresentation, ToeKeepsOffWalls) {
  WorldModel w = testing::FlatWorld(-1, 2, -1, 1);
  testing::AddObstacle(&w, "wall", 1.1, 0.0, 1.0, 0.1, 1.0, 1.0);  // face at x = 1.0
  Terrain terrain(w);
  BipedRepresentation biped(terrain, RobotGeometry{}, CostModel{});
  EXPECT_FALSE(biped.MakeState({0.83, 0.11, 0, 0}, {0.83, -0.11, 0, 0}, Foot::kLeft, true));
  EXPECT_TRUE(biped.MakeState({0.79, 0.11, 0, 0}, {0.79, -0.11, 0, 0}, Foot::kLeft, true));
  // Turned away from the wall, the same sole position is fine.
  EXPECT_TRUE(biped.MakeState({0.83, 0.11, 0, M_PI}, {0.83, -0.11, 0, M_PI}, Foot::kLeft, true));
}

// Below the standing body box only each sole's own leg band was checked, so a low post between
// wide-apart feet, or on the way of a moving sole, went unseen (a planned walk swung a foot past a
// 0.3 m post and the knee hit it in physics). Now the legs of every stance (the soles' hull) and
// every moving sole's way keep legs_margin from low obstacles.
double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t =
      ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

TEST(BipedRepresentation, TheLegsKeepOffALowObstacle) {
  WorldModel w = testing::FlatWorld(-1, 3, -1, 1);
  testing::AddObstacle(&w, "post", 1.0, 0.0, 0.15, 0.01, 0.01, 0.15);
  Terrain terrain(w);
  const RobotGeometry g;
  BipedRepresentation biped(terrain, g, CostModel{});
  // Feet 0.28 m apart astride the post: each sole's leg band is clear of it, the legs are not.
  const auto astride = biped.MakeState({1.0, 0.14, 0, 0}, {1.0, -0.14, 0, 0}, Foot::kLeft, true);
  ASSERT_TRUE(astride);
  const char* why = "";
  EXPECT_FALSE(biped.IsValid(*astride, false, &why));
  EXPECT_STREQ(why, "the legs meet a low obstacle");
  const auto behind = biped.MakeState({0.6, 0.14, 0, 0}, {0.6, -0.14, 0, 0}, Foot::kLeft, true);
  ASSERT_TRUE(behind);
  EXPECT_TRUE(biped.IsValid(*behind));

  // Planned through, no sole stands or moves within the legs' margin of it.
  const PlanResult plan = Plan(w, nullptr, PlanQuery{0.0, 0.0, 0.0, {}, "", {2.5, 0.0, 0.0}});
  ASSERT_TRUE(plan.ok()) << plan.message;
  const auto& steps = plan.path.segments.front().As<FootstepWaypoint>();
  const double keep = 0.01 + g.sole_half.y() + g.legs_margin;
  const Eigen::Vector2d post(1.0, 0.0);
  for (std::size_t k = 1; k < steps.size(); ++k) {
    for (const auto side : {&FootstepWaypoint::left, &FootstepWaypoint::right}) {
      const FootPose& a = steps[k - 1].*side;
      const FootPose& b = steps[k].*side;
      EXPECT_GT(DistanceToSegment(post, {a.x, a.y}, {b.x, b.y}), keep)
          << "step " << k << ": (" << a.x << ", " << a.y << ") -> (" << b.x << ", " << b.y << ")";
    }
  }
}

// A handrail beside the way at 1 m height: the standing torso clears it, the walking body over
// the sole next to it does not. That step is valid (phase 2 moves the arms) but not a walk.
TEST(BipedRepresentation, StepsWhoseArmsMeetABarAreNotWalks) {
  WorldModel w = testing::FlatWorld(-1, 2, -1, 1);
  Bar rail;
  rail.name = "rail";
  rail.a = {-1.0, -0.45, 1.0};
  rail.b = {2.0, -0.45, 1.0};
  rail.radius = 0.02;
  w.handrails.push_back(rail);
  Shape shape;
  shape.type = ShapeType::kCylinder;
  shape.position = {0.5, -0.45, 1.0};
  shape.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  shape.size = {0.02, 1.5, 0.0};
  w.collision_geometry.push_back({"rail", SemanticClass::kHandrail, shape});
  Terrain terrain(w);
  const CostModel costs;
  BipedRepresentation biped(terrain, RobotGeometry{}, costs);
  auto s = biped.MakeState({0.0, 0.11, 0, 0}, {0.0, -0.11, 0, 0}, Foot::kLeft, true);
  ASSERT_TRUE(s);
  ASSERT_TRUE(biped.IsValid(*s));
  ActionKind kind;
  double cost;
  // Over the right sole the arm reaches y = -0.505: across the rail.
  auto n = biped.Apply(*s, kLeft, {0.12, 0.0, false}, &kind, &cost);
  ASSERT_TRUE(n);
  EXPECT_EQ(kind, ActionKind::kBipedBarStep);
  EXPECT_FALSE(IsExecutable(kind));
  EXPECT_DOUBLE_EQ(cost, costs.stair_step_time);
  // Over the left sole and back to the midpoint: clear of it, a walk.
  n = biped.Apply(*s, kRight, {0.12, 0.0, false}, &kind, &cost);
  ASSERT_TRUE(n);
  EXPECT_EQ(kind, ActionKind::kBipedStep);
  EXPECT_TRUE(IsExecutable(kind));
}

// After a step out (feet 0.32 m apart) only the step in follows.
TEST(BipedRepresentation, AfterAStepOutOnlyTheStepIn) {
  WorldModel w = testing::FlatWorld(-1, 2, -1, 1);
  Terrain terrain(w);
  BipedRepresentation biped(terrain, RobotGeometry{}, CostModel{});
  const auto& p = BipedRepresentation::Primitives();
  auto s = biped.MakeState({0.0, 0.11, 0, 0}, {0.0, -0.11, 0, 0}, Foot::kLeft, true);
  ASSERT_TRUE(s);
  ActionKind kind;
  double cost;
  auto wide = biped.Apply(*s, kRight, p[16], &kind, &cost);  // right foot out
  ASSERT_TRUE(wide);
  EXPECT_EQ(wide->y[kRight], ToCell(-0.21));
  EXPECT_EQ(kind, ActionKind::kBipedStep);
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    auto n = biped.Apply(*wide, kLeft, p[i], &kind, &cost);
    EXPECT_EQ(n.has_value(), i == 17) << "primitive " << i;
  }
  // The step in: the left foot 0.16 m from the right, the body 0.16 m to the right of the start.
  auto in = biped.Apply(*wide, kLeft, p[17], &kind, &cost);
  ASSERT_TRUE(in);
  EXPECT_NEAR(in->Reference().y(), -0.13, 0.011);
}

// The graph offers the short back and side steps only where the body meets something: beside a
// wall, not in the open.
TEST(BipedRepresentation, ShortStepsOnlyBesideWalls) {
  auto count_short = [](MultiRepGraph& graph, StateId id) {
    std::vector<Successor> succ;
    graph.GetSuccessors(id, &succ);
    int n = 0;
    for (const Successor& s : succ) {
      // The moving foot in the staying foot's frame: a paper primitive puts it 0.22 m to the
      // side and 2-24 cm ahead.
      const BipedState& b = graph.biped(s.id);
      const int stay = b.pivot, moved = 1 - b.pivot;
      const double yaw = FromYawBin(b.yaw[stay]);
      const double dx = FromCell(b.x[moved] - b.x[stay]), dy = FromCell(b.y[moved] - b.y[stay]);
      const double ahead = std::cos(yaw) * dx + std::sin(yaw) * dy;
      const double side = -std::sin(yaw) * dx + std::cos(yaw) * dy;
      if (std::abs(std::abs(side) - 0.22) > 0.015 || ahead < 0.0) ++n;
    }
    return n;
  };
  GoalRegion goal;
  goal.position = {1.5, 0.0, 0.0};
  {
    WorldModel w = testing::FlatWorld(-2, 2, -2, 2);
    Terrain terrain(w);
    MultiRepGraph graph(terrain, RobotGeometry{}, CostModel{}, goal);
    std::string why;
    const StateId start = graph.AddStart(0.0, 0.0, 0.0, &why);
    ASSERT_NE(start, kInvalidStateId) << why;
    EXPECT_EQ(count_short(graph, start), 0);
  }
  {
    // A wall 0.5 m to the left (face at y = 0.5): over the left sole the body touches it.
    WorldModel w = testing::FlatWorld(-2, 2, -2, 2);
    testing::AddObstacle(&w, "wall", 0.0, 0.6, 1.0, 2.0, 0.1, 1.0);
    Terrain terrain(w);
    MultiRepGraph graph(terrain, RobotGeometry{}, CostModel{}, goal);
    std::string why;
    const StateId start = graph.AddStart(0.0, 0.0, 0.0, &why);
    ASSERT_NE(start, kInvalidStateId) << why;
    EXPECT_GT(count_short(graph, start), 0);
    MultiRepGraphOptions paper_only;
    paper_only.short_step_reach = -1.0;
    MultiRepGraph graph2(terrain, RobotGeometry{}, CostModel{}, goal, paper_only);
    EXPECT_EQ(count_short(graph2, graph2.AddStart(0.0, 0.0, 0.0, &why)), 0);
  }
}

// Beside a wall 0.5 m to the left, facing along it, with the goal behind: turning in place there
// swings the body's corners into the wall (the facility's starts along its long walls). The short
// steps let the robot step away first; with the paper's 15 alone there is no way.
TEST(BipedRepresentation, StepsAwayFromAWallBeforeTurning) {
  WorldModel w = testing::FlatWorld(-2, 2, -1.5, 1.5);
  testing::AddObstacle(&w, "wall", 0.0, 0.6, 1.0, 2.0, 0.1, 1.0);  // face at y = 0.5
  w.goals["goal"] = {-1.2, -0.3, 0.0};
  const AdaptivePlanner planner(w, /*robot=*/nullptr);
  PlanQuery q;
  q.x = 0.0, q.y = 0.0, q.yaw = 0.0, q.goal_name = "goal";
  PlannerOptions o;
  o.time_limit = 1e9;
  o.max_expansions = 200000;
  const PlanResult r = planner.Plan(q, o);
  ASSERT_TRUE(r.ok()) << ToString(r.status) << ": " << r.message;
  ASSERT_EQ(r.path.segments.size(), 1u);
  EXPECT_TRUE(r.path.segments[0].executable);
  // The start's waypoint names the foot the first step keeps (the right one, away from the
  // wall): the walking controller shifts the weight onto waypoint 0's pivot sole first.
  const auto& steps = r.path.segments[0].As<FootstepWaypoint>();
  ASSERT_GE(steps.size(), 2u);
  EXPECT_EQ(steps[0].pivot, steps[1].pivot);
  EXPECT_EQ(steps[0].pivot, Foot::kRight);
  o.graph.short_step_reach = -1.0;
  const PlanResult paper = planner.Plan(q, o);
  EXPECT_EQ(paper.status, PlanStatus::kNoPathExists) << paper.message;
}

// A start on the soles themselves (a replan from where a walk stopped, mid-stride): the path's
// first stance is that staggered one, not the squared stance about its midpoint (which put both
// soles 0.1 m off the measured ones, beyond the walking controller's re-anchoring). Soles that
// are not numbers are refused as an invalid start.
TEST(BipedRepresentation, StartsFromTheGivenSoles) {
  WorldModel w = testing::FlatWorld(-2, 2, -1.5, 1.5);
  w.goals["goal"] = {1.2, 0.0, 0.0};
  const AdaptivePlanner planner(w, /*robot=*/nullptr);
  PlanQuery q;
  q.goal_name = "goal";
  q.start_soles =
      std::array<FootPose, 2>{FootPose{0.10, 0.10, 0.0, 0.0}, FootPose{-0.10, -0.10, 0.0, 0.0}};
  q.x = 0.0, q.y = 0.0, q.yaw = 0.0;
  PlannerOptions o;
  o.time_limit = 1e9;
  o.max_expansions = 200000;
  const PlanResult r = planner.Plan(q, o);
  ASSERT_TRUE(r.ok()) << ToString(r.status) << ": " << r.message;
  const auto& first = r.path.segments[0].As<FootstepWaypoint>().front();
  EXPECT_NEAR(first.left.x, 0.10, 0.011);
  EXPECT_NEAR(first.left.y, 0.10, 0.011);
  EXPECT_NEAR(first.right.x, -0.10, 0.011);
  EXPECT_NEAR(first.right.y, -0.10, 0.011);
  q.start_soles->at(1).x = std::nan("");
  const PlanResult bad = planner.Plan(q, o);
  EXPECT_EQ(bad.status, PlanStatus::kInvalidStart);
  EXPECT_NE(bad.message.find("start sole"), std::string::npos) << bad.message;
}

TEST(BipedRepresentation, StairStepsAreNotExecutable) {
  WorldModel w = testing::FlatWorld(-1, 2, -1, 1);
  testing::AddStairTread(&w, "step_1", 0.5, 0.0, 0.15, 0.6, 1.0 / 6.0);
  Terrain terrain(w);
  BipedRepresentation biped(terrain, RobotGeometry{}, CostModel{});
  // Feet with their hook tips 5 mm before the riser (x = 0.35; the hook reaches 0.195 m ahead of
  // the sole centre). A foot on the tread keeps its hook out of the next riser (none here) and
  // overhangs the tread's back edge by at most 3 cm: its centre lies in [0.44, 0.455].
  // The plate's front at the riser puts the hook 7.5 cm into it: no foothold.
  EXPECT_FALSE(biped.MakeState({0.23, 0.11, 0, 0}, {0.23, -0.11, 0, 0}, Foot::kLeft, true));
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

// Where on a tread (from its back edge) a sole's centre may stand, with the other foot on the
// floor.
std::vector<double> FootholdsOnTread(double depth, const RobotGeometry& geometry,
                                     double yaw = 0.0) {
  WorldModel w = testing::FlatWorld(-1, 2, -1, 1);
  const double riser = 0.18, x0 = 0.5;
  testing::AddStairTread(&w, "step_1", x0 + 0.5 * depth, 0.0, 0.5 * depth, 0.6, riser);
  testing::AddStairTread(&w, "step_2", x0 + 1.5 * depth, 0.0, 0.5 * depth, 0.6, 2 * riser);
  Terrain terrain(w);
  BipedRepresentation biped(terrain, geometry, CostModel{});
  std::vector<double> along;
  for (int cm = 0; cm <= 100 * depth; ++cm) {
    const double x = x0 + 0.01 * cm;
    if (biped.MakeState({x, 0.11, 0, yaw}, {0.2, -0.11, 0, yaw}, Foot::kLeft, true)) {
      along.push_back(0.01 * cm);
    }
  }
  return along;
}

// A 0.28 m tread (building stairs: 18 cm risers) is shorter than the foot needs with the nominal
// 3 cm heel overhang (sole 0.24 m less the overhang, plus the hook 7.5 cm ahead of it: 0.285 m),
// so the heel may overhang by what is missing plus 1 cm; facing down, the sole and the leg's band
// behind the heel need 0.29 m, so the toe may overhang the nose. A 0.30 m tread keeps the
// nominal footholds exactly.
TEST(BipedRepresentation, ShortTreadsLetTheHeelOverhangMore) {
  RobotGeometry nominal_only;
  nominal_only.short_tread_overhang = 0.0;
  EXPECT_TRUE(FootholdsOnTread(0.28, nominal_only).empty());
  const std::vector<double> short_tread = FootholdsOnTread(0.28, RobotGeometry{});
  ASSERT_FALSE(short_tread.empty());
  // The hook stays out of the riser ahead (centre <= 0.28 - 0.195) and the heel overhangs by
  // at most 4.5 cm (centre >= 0.12 - 0.045).
  EXPECT_GE(short_tread.front(), 0.075 - 1e-9);
  EXPECT_LE(short_tread.back(), 0.085 + 1e-9);
  EXPECT_TRUE(FootholdsOnTread(0.28, nominal_only, M_PI).empty());
  const std::vector<double> facing_down = FootholdsOnTread(0.28, RobotGeometry{}, M_PI);
  ASSERT_FALSE(facing_down.empty());
  // The leg's band 5 cm behind the heel clear of the riser behind (centre <= 0.28 - 0.17) and
  // the toe over the nose by at most 2 cm (centre >= 0.12 - 0.02).
  EXPECT_GE(facing_down.front(), 0.10 - 1e-9);
  EXPECT_LE(facing_down.back(), 0.11 + 1e-9);
  EXPECT_EQ(FootholdsOnTread(0.30, RobotGeometry{}), FootholdsOnTread(0.30, nominal_only));
  EXPECT_EQ(FootholdsOnTread(0.30, RobotGeometry{}, M_PI),
            FootholdsOnTread(0.30, nominal_only, M_PI));
  EXPECT_FALSE(FootholdsOnTread(0.30, RobotGeometry{}).empty());
}

// A step onto a tread lands aligned with it and does not turn the feet apart: the quasi-static
// stair stepping that phase 2 makes of it met the thighs (and a hand the lifted thigh) with the
// feet 15-30 degrees apart (Table I starts 4, 134, 148).
TEST(BipedRepresentation, StairStepsDoNotTurnTheFeetApart) {
  WorldModel w = testing::FlatWorld(-1, 2, -1, 1);
  testing::AddStairTread(&w, "step_1", 0.5, 0.0, 0.15, 0.6, 1.0 / 6.0);
  Terrain terrain(w);
  BipedRepresentation biped(terrain, RobotGeometry{}, CostModel{});
  ActionKind kind;
  double cost;
  // Feet at 15 degrees to the stair: the first foot up would snap onto the tread's heading, 15
  // degrees from the other foot: refused, straight or turning. On the floor it may turn.
  const double yaw = 15.0 * M_PI / 180.0;
  auto turned = biped.MakeState({0.09, 0.12, 0, yaw}, {0.15, -0.09, 0, yaw}, Foot::kLeft, true);
  ASSERT_TRUE(turned);
  for (const BipedPrimitive& p : BipedRepresentation::Primitives()) {
    auto n = biped.Apply(*turned, kRight, p, &kind, &cost);
    if (n) {
      EXPECT_EQ(n->z[kRight], 0) << "forward " << p.forward << " yaw " << p.yaw;
    }
  }
  // Aligned with the stair, the same step goes up.
  auto square = biped.MakeState({0.15, 0.11, 0, 0}, {0.15, -0.11, 0, 0}, Foot::kLeft, true);
  ASSERT_TRUE(square);
  auto up = biped.Apply(*square, kRight, {0.30, 0.0, false}, &kind, &cost);
  ASSERT_TRUE(up);
  EXPECT_EQ(up->z[kRight], ToCell(1.0 / 6.0));
  EXPECT_EQ(up->yaw[kRight], 0);
  // Whatever the primitive (turning ones too), a foot that lands on the tread is aligned with it.
  int ups = 0;
  for (const BipedPrimitive& p : BipedRepresentation::Primitives()) {
    auto n = biped.Apply(*square, kRight, p, &kind, &cost);
    if (!n || n->z[kRight] == 0) continue;
    ++ups;
    EXPECT_EQ(n->yaw[kRight], 0) << "forward " << p.forward << " yaw " << p.yaw;
  }
  EXPECT_GT(ups, 0);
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
