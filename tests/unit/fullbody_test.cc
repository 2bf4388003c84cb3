// The full-body representation's machinery: validity (limits, collision, stability), kneeling
// down and standing up at any stance, quasi-static stepping, and tracking phase-1 paths into
// executable ones (planner/fullbody/, planner/adaptive/tracking.h).

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "controllers/joint_trajectory_controller.h"
#include "controllers/segment_contract.h"
#include "planner/adaptive/adaptive_planner.h"
#include "planner/adaptive/tracking.h"
#include "planner/fullbody/fullbody_validity.h"
#include "planner/fullbody/kneeling.h"
#include "planner/fullbody/ladder_mounting.h"
#include "planner/fullbody/quasi_static_stepping.h"
#include "planner/reps/rep_types.h"
#include "tests/unit/planner_test_worlds.h"

namespace hmp::planner {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

using testing::Robot;

controllers::JointLimits JointLimitsOf(const RobotModel& robot) {
  controllers::JointLimits limits;
  for (int i = 0; i < kNumActuatedJoints; ++i) {
    limits.lower[i] = robot.lower(i);
    limits.upper[i] = robot.upper(i);
    limits.velocity[i] = robot.links()[robot.ActuatedLink(i)].velocity;
  }
  return limits;
}

std::pair<Isometry3d, Isometry3d> Stance(const Vector2d& mid, double yaw, double z = 0.0) {
  return StanceSoles(mid, yaw, z, RobotGeometry{}.foot_separation);
}

// A root pose written as roll, pitch, yaw recomposes the rotation it came from, also at pitch
// +-90 degrees (the crawl posture's torso), where roll and yaw share an axis: at any heading.
TEST(WholeBodyMotion, RootPosesRecomposeTheirRotationAtAnyPitchAndHeading) {
  for (double heading = -M_PI; heading < M_PI; heading += M_PI / 12) {
    for (double pitch : {-M_PI / 2, -1.2, 0.0, 0.4, M_PI / 2}) {
      for (double roll : {0.0, 0.3}) {
        const Isometry3d t = PoseFromRpy(Vector3d(1, 2, 0.5), roll, pitch, heading);
        const Isometry3d back = ToIsometry(ToRootPose(t));
        EXPECT_LT((back.linear() - t.linear()).norm(), 1e-9)
            << "heading " << heading << " pitch " << pitch << " roll " << roll;
        EXPECT_LT((back.translation() - t.translation()).norm(), 1e-12);
      }
    }
  }
}

TEST(FullBodyValidity, StandingOnTheFloorIsValidAndAWallThroughTheTorsoIsNot) {
  WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
  WholeBody body(Robot());
  const auto [left, right] = Stance({0, 0}, 0.0);
  const auto stand = StandPostureAt(body, left, right);
  ASSERT_TRUE(stand);
  {
    FullBodyValidity validity(Robot(), world);
    const ValidityReport r = validity.Check(*stand, LimbContacts::Feet());
    EXPECT_TRUE(r.ok) << r.message;
    // The closest link that is not a foot is a shin, above the ankle.
    EXPECT_GT(validity.BodyClearance(*stand), 0.05);
  }
  testing::AddObstacle(&world, "pillar", 0.0, 0.0, 1.2, 0.05, 0.05, 0.2);
  FullBodyValidity validity(Robot(), world);
  const ValidityReport r = validity.Check(*stand, LimbContacts::Feet());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("pillar"), std::string::npos) << r.message;
}

// A hand or foot touches supports, treads and bars on purpose, never an obstacle: the end links
// keep ValidityOptions::effector_clearance (3 cm) from obstacles. A post 2 cm beside the hanging
// hand makes the stand invalid, 4.5 cm does not; a handrail 2 cm beside it is no obstacle.
TEST(FullBodyValidity, HandsKeepClearOfObstaclesButMayTouchBars) {
  WholeBody body(Robot());
  const auto [left, right] = Stance({0, 0}, 0.0);
  const auto stand = StandPostureAt(body, left, right);
  ASSERT_TRUE(stand);
  KinematicsData fk(Robot());
  ForwardKinematics(Robot(), stand->root, stand->q, &fk);
  const Eigen::Vector3d hand = fk.SolePose(Limb::kLeftArm).translation();
  // An upright post (box 4 x 4 cm, 0.6 m tall at the hand's height) `y` to the left of the hand.
  auto world_with = [&](double y, bool as_bar) {
    WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
    if (as_bar) {
      testing::AddHandrail(&world, "rail", hand + Eigen::Vector3d(0, y, -0.3),
                           hand + Eigen::Vector3d(0, y, 0.3));
    } else {
      testing::AddObstacle(&world, "post", hand.x(), hand.y() + y, hand.z(), 0.02, 0.02, 0.3);
    }
    return world;
  };
  FullBodyValidity plain(Robot(), testing::FlatWorld(-5, 5, -5, 5));
  EXPECT_TRUE(std::isinf(plain.EffectorClearance(*stand)));  // no obstacles at all
  EXPECT_TRUE(plain.Check(*stand, LimbContacts::Feet()).ok);
  // Where the post's face is a gap of d from the hand's geometry, it is d - 0.2 + gap further.
  const double probe_y = 0.2;
  const double d = FullBodyValidity(Robot(), world_with(probe_y, false)).EffectorClearance(*stand);
  ASSERT_GT(d, 0.05);
  {
    FullBodyValidity v(Robot(), world_with(probe_y - d + 0.02, false));
    EXPECT_NEAR(v.EffectorClearance(*stand), 0.02, 1e-3);
    const ValidityReport r = v.Check(*stand, LimbContacts::Feet());
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("post"), std::string::npos) << r.message;
  }
  {
    FullBodyValidity v(Robot(), world_with(probe_y - d + 0.045, false));
    const ValidityReport r = v.Check(*stand, LimbContacts::Feet());
    EXPECT_TRUE(r.ok) << r.message;
  }
  {
    FullBodyValidity v(Robot(), world_with(probe_y - d + 0.02, true));
    const ValidityReport r = v.Check(*stand, LimbContacts::Feet());
    EXPECT_TRUE(r.ok) << r.message;
  }
}

TEST(FullBodyValidity, StaticStabilityNeedsTheComOverTheSupport) {
  const WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
  WholeBody body(Robot());
  const auto [left, right] = Stance({0, 0}, 0.0);
  const auto stand = StandPostureAt(body, left, right);
  ASSERT_TRUE(stand);
  FullBodyValidity validity(Robot(), world);
  // The COM is between the feet: inside both feet's polygon, outside one foot alone.
  EXPECT_GT(validity.StabilityMargin(*stand, LimbContacts::Feet()), 0.05);
  EXPECT_LT(validity.StabilityMargin(*stand, LimbContacts::SingleSupport(0)), 0.0);
  const ValidityReport r = validity.Check(*stand, LimbContacts::SingleSupport(0));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("unstable"), std::string::npos) << r.message;
}

// The same kneel anywhere: the motion at a moved and turned stance is the canonical one moved
// rigidly (joints equal), the feet never move, and the hands end flat on the floor.
TEST(Kneeling, KneelsAtAnyStanceAndHeadingTheSameWay) {
  WholeBody body(Robot());
  const auto [l0, r0] = Stance({0, 0}, 0.0);
  const auto [l1, r1] = Stance({3.2, -1.7}, 2.3, 0.25);
  const auto canonical = KneelDown(body, l0, r0, KneelParameters{});
  std::string why;
  const auto moved = KneelDown(body, l1, r1, KneelParameters{}, &why);
  ASSERT_TRUE(canonical);
  ASSERT_TRUE(moved) << why;
  ASSERT_EQ(canonical->poses.size(), moved->poses.size());
  for (std::size_t k = 0; k < moved->poses.size(); ++k) {
    EXPECT_LT((canonical->poses[k].q - moved->poses[k].q).cwiseAbs().maxCoeff(), 1e-6) << k;
    const auto soles = body.Soles(moved->poses[k].root, moved->poses[k].q);
    EXPECT_LT((soles[0].translation() - l1.translation()).norm(), 1e-6) << k;
    EXPECT_LT((soles[1].translation() - r1.translation()).norm(), 1e-6) << k;
  }
  EXPECT_TRUE(moved->contacts.back().sole[LimbIndex(Limb::kLeftArm)]);
  const auto last = body.Soles(moved->poses.back().root, moved->poses.back().q);
  for (Limb arm : {Limb::kLeftArm, Limb::kRightArm}) {
    EXPECT_NEAR(last[LimbIndex(arm)].translation().z(), 0.25, 1e-6);
    EXPECT_NEAR(last[LimbIndex(arm)].linear()(2, 2), 1.0, 1e-6);  // flat
  }
  // On a free floor every pose and every move is valid.
  WorldModel world = testing::FlatWorld(-10, 10, -10, 10);
  for (auto& s : world.supports) s.top_z = 0.25;
  for (auto& c : world.collision_geometry) c.shape.position.z() = 0.25;
  FullBodyValidity validity(Robot(), world);
  for (std::size_t k = 0; k < moved->poses.size(); ++k) {
    const ValidityReport r = validity.Check(moved->poses[k], moved->contacts[k]);
    EXPECT_TRUE(r.ok) << k << ": " << r.message;
  }
}

TEST(Kneeling, StandingUpIsTheKneelBackwardsEndingInTheStandPosture) {
  WholeBody body(Robot());
  const auto [l, r] = Stance({1.0, 0.5}, -0.7);
  const auto down = KneelDown(body, l, r, KneelParameters{});
  const auto up = StandUp(body, l, r, KneelParameters{});
  const auto stand = StandPostureAt(body, l, r);
  ASSERT_TRUE(down && up && stand);
  ASSERT_EQ(up->poses.size(), down->poses.size());
  EXPECT_LT((up->poses.front().q - down->poses[down->poses.size() - 2].q).norm(), 1e-9);
  EXPECT_LT((up->poses.back().q - stand->q).norm(), 1e-9);
  EXPECT_FALSE(up->contacts.back().sole[LimbIndex(Limb::kLeftArm)]);
}

// The soles `l` / `r` moved 0.3 m ahead along `yaw` and 0.15 m up (one step onto a face).
std::pair<Isometry3d, Isometry3d> OneStepUp(const Isometry3d& l, const Isometry3d& r, double yaw) {
  const Vector3d step(0.3 * std::cos(yaw), 0.3 * std::sin(yaw), 0.15);
  Isometry3d target_l = l, target_r = r;
  target_l.translation() += step;
  target_r.translation() += step;
  return {target_l, target_r};
}

TEST(QuasiStaticStepping, StepsUpOntoAFaceAtAnyHeading) {
  WholeBody body(Robot());
  const double yaw = 1.0;
  const auto [l, r] = Stance({0.0, 0.0}, yaw);
  const auto stand = StandPostureAt(body, l, r);
  ASSERT_TRUE(stand);
  QuasiStaticStepper stepper(body, *stand, l, r, SteppingParameters{});
  const auto [target_l, target_r] = OneStepUp(l, r, yaw);
  ASSERT_TRUE(stepper.Step(0, target_l)) << stepper.failure();
  ASSERT_TRUE(stepper.Step(1, target_r)) << stepper.failure();
  ASSERT_TRUE(stepper.Settle()) << stepper.failure();
  const BodyPose& end = stepper.motion().poses.back();
  const auto soles = body.Soles(end.root, end.q);
  EXPECT_LT((soles[0].translation() - target_l.translation()).norm(), 1e-6);
  EXPECT_LT((soles[1].translation() - target_r.translation()).norm(), 1e-6);
  EXPECT_NEAR(HeadingOf(end.root.linear()), yaw, 1e-6);
  // Whenever a foot is in the air the COM is over the stance sole.
  const WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
  FullBodyValidity validity(Robot(), world);
  for (std::size_t k = 0; k < stepper.motion().poses.size(); ++k) {
    EXPECT_GT(validity.StabilityMargin(stepper.motion().poses[k], stepper.motion().contacts[k]),
              0.02)
        << k;
  }
}

// With carry_arms, the hands are carried in front of the chest while stepping (hook sites where the
// parameters put them in the torso frame, both inside the shoulders), swung there and back down
// without touching the body, and the motion still ends in the stand posture.
// Hands 0.17 m from the middle (the dismount's) and 0.08 m (the closest stair candidate: moved
// straight in from swinging forward, its plates met half way; it comes in from 0.12 m now).
TEST(QuasiStaticStepping, CarriesTheHandsInFrontOfTheChestWhileStepping) {
  for (double carry_side : {0.17, 0.08}) {
    SCOPED_TRACE("carry_side " + std::to_string(carry_side));
    WholeBody body(Robot());
    const double yaw = -2.0;
    const auto [l, r] = Stance({1.0, -0.5}, yaw);
    const auto stand = StandPostureAt(body, l, r);
    ASSERT_TRUE(stand);
    SteppingParameters p;
    p.carry_arms = true;
    p.carry_side = carry_side;
    QuasiStaticStepper stepper(body, *stand, l, r, p);
    const auto [target_l, target_r] = OneStepUp(l, r, yaw);
    ASSERT_TRUE(stepper.Step(0, target_l)) << stepper.failure();
    ASSERT_TRUE(stepper.Step(1, target_r)) << stepper.failure();
    ASSERT_TRUE(stepper.Settle()) << stepper.failure();
    const BodyMotion& m = stepper.motion();
    KinematicsData fk(Robot());
    // Waypoint 0 swings the arms forward (then, close hands, 1 carries them 0.12 m from the
    // middle); from there to the settle the hands are carried; then (close hands, out to 0.12 m
    // first) swung forward and hanging.
    const std::size_t wide = carry_side < 0.12 ? 1 : 0;
    for (std::size_t k = 1 + wide; k + 2 + wide < m.poses.size(); ++k) {
      ForwardKinematics(Robot(), m.poses[k].root, m.poses[k].q, &fk);
      for (Limb arm : {Limb::kLeftArm, Limb::kRightArm}) {
        const Vector3d local = m.poses[k].root.inverse() * fk.HookPose(arm).translation();
        const double side = arm == Limb::kLeftArm ? 1.0 : -1.0;
        EXPECT_LT((local - Vector3d(p.carry_forward, side * p.carry_side, p.carry_up)).norm(), 1e-6)
            << "waypoint " << k;
      }
    }
    EXPECT_LT((m.poses.back().q - StandPostureAt(body, target_l, target_r)->q).norm(), 1e-9);
    const WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
    FullBodyValidity validity(Robot(), world);
    BodyPose before = *stand;
    LimbContacts before_contacts = LimbContacts::Feet();
    for (std::size_t k = 0; k < m.poses.size(); ++k) {
      LimbContacts held;  // what the move into waypoint k holds throughout: both ends' contacts
      for (int l = 0; l < kNumLimbs; ++l) held.sole[l] = before_contacts.sole[l] && m.contacts[k].sole[l];
      ValidityReport v = validity.Check(m.poses[k], m.contacts[k]);
      if (v.ok) v = validity.CheckMotion(before, m.poses[k], held);
      EXPECT_TRUE(v.ok) << "waypoint " << k << ": " << v.message;
      before = m.poses[k];
      before_contacts = m.contacts[k];
    }
  }
}

// A phase-1 path that kneels at the origin and crawls 10 cm.
HybridPath KneelAndCrawl(const RobotGeometry& g) {
  FootstepWaypoint w;
  w.left = {0.0, 0.5 * g.foot_separation, 0.0, 0.0};
  w.right = {0.0, -0.5 * g.foot_separation, 0.0, 0.0};
  const Vector2d hind = 0.5 * (g.crawl_sole[0] + g.crawl_sole[1]);
  HybridPath path;
  path.AppendWaypoints(std::vector<FootstepWaypoint>{w}, true);
  path.AppendWaypoints(std::vector<CrawlPose>{{-hind.x(), 0.0, g.crawl_com_height, 0.0},
                                              {-hind.x() + 0.1, 0.0, g.crawl_com_height, 0.0}},
                       true);
  return path;
}

TEST(Tracking, AKneelBetweenBipedAndCrawlBecomesFullBodyMotionTheControllerAccepts) {
  const WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
  const TrackingResult t = TrackPath(KneelAndCrawl(RobotGeometry::FromRobot(Robot())), world, Robot());
  ASSERT_TRUE(t.ok()) << t.message;
  ASSERT_EQ(t.path.Modes(), (std::vector<std::string>{"biped", "fullbody", "crawl"}));
  EXPECT_TRUE(t.path.AllExecutable());
  EXPECT_EQ(t.candidates_tried, 1);  // nothing in the way: the nominal kneel
  controllers::JointTrajectoryController jt({}, JointLimitsOf(Robot()), &Robot());
  const controllers::ControllerResult v = jt.Validate(t.path.segments[1]);
  EXPECT_NE(v.status, controllers::ControllerStatus::kFailed) << v.message;
}

// Tracking is a search, not a recipe: footsteps over a sill a little higher than the nominal
// swing clearance are stepped with a higher one; over a wall nothing fits and tracking says why.
HybridPath StepOver(const RobotGeometry& g, double to_x) {
  const double half = 0.5 * g.foot_separation;
  FootstepWaypoint start{{0.0, half, 0.0, 0.0}, {0.0, -half, 0.0, 0.0}, Foot::kLeft};
  FootstepWaypoint left_over{{to_x, half, 0.0, 0.0}, {0.0, -half, 0.0, 0.0}, Foot::kRight};
  FootstepWaypoint right_over{{to_x, half, 0.0, 0.0}, {to_x, -half, 0.0, 0.0}, Foot::kLeft};
  HybridPath path;
  path.AppendWaypoints(std::vector<FootstepWaypoint>{start}, true);
  path.AppendWaypoints(std::vector<FootstepWaypoint>{left_over, right_over}, false);
  return path;
}

TEST(Tracking, SearchesAroundABlockedNominalMotionAndFailsWithAReasonWhenNothingFits) {
  const RobotGeometry g;
  WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
  const double sill_top = SteppingParameters{}.clearance + 0.01;
  testing::AddObstacle(&world, "sill", 0.25, 0.0, 0.5 * sill_top, 0.01, 1.0, 0.5 * sill_top);
  const TrackingResult over = TrackPath(StepOver(g, 0.5), world, Robot());
  ASSERT_TRUE(over.ok()) << over.message;
  EXPECT_GT(over.candidates_tried, 1);
  EXPECT_EQ(over.path.Modes(), (std::vector<std::string>{"biped", "fullbody"}));

  // A wall: neither the generator nor the full-body search (1 s per step here) gets a foot over.
  testing::AddObstacle(&world, "wall", 0.25, 0.0, 1.0, 0.01, 1.0, 1.0);
  TrackingOptions brief;
  brief.fullbody_search = true;
  brief.fullbody_step_time = 1.0;
  const TrackingResult blocked = TrackPath(StepOver(g, 0.5), world, Robot(), brief);
  EXPECT_EQ(blocked.status, TrackingStatus::kFailed);
  EXPECT_NE(blocked.message.find("full-body steps"), std::string::npos) << blocked.message;
  EXPECT_NE(blocked.message.find("wall"), std::string::npos) << blocked.message;
  EXPECT_NE(blocked.message.find("the full-body search"), std::string::npos) << blocked.message;
  EXPECT_EQ(blocked.fullbody_searches, 1);
}

// Two footsteps up onto a stair tread (1/6 m), tracked by the full-body search alone (the
// stepping generator off): one search per footstep in the tunnel around the steps, each pose and
// move valid (tracking checks them), and full-body waypoints the joint-trajectory controller
// accepts.
TEST(Tracking, TheFullBodySearchAloneTracksStairSteps) {
  WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
  testing::AddStairTread(&world, "step_1", 0.5, 0.0, 0.15, 0.6, 1.0 / 6.0);
  const double half = 0.5 * RobotGeometry{}.foot_separation, z = 1.0 / 6.0;
  FootstepWaypoint start{{0.15, half, 0.0, 0.0}, {0.15, -half, 0.0, 0.0}, Foot::kLeft};
  FootstepWaypoint right_up{{0.15, half, 0.0, 0.0}, {0.45, -half, z, 0.0}, Foot::kLeft};
  FootstepWaypoint left_up{{0.45, half, z, 0.0}, {0.45, -half, z, 0.0}, Foot::kRight};
  HybridPath path;
  path.AppendWaypoints(std::vector<FootstepWaypoint>{start}, true);
  path.AppendWaypoints(std::vector<FootstepWaypoint>{right_up, left_up}, false);
  TrackingOptions search_only;
  search_only.fullbody_search = true;
  search_only.stepping_generator = false;
  search_only.fullbody_step_time = 1e6;  // the expansion budget decides, on any machine
  search_only.time_limit = 1e6;
  const TrackingResult t = TrackPath(path, world, Robot(), search_only);
  ASSERT_TRUE(t.ok()) << t.message;
  EXPECT_EQ(t.fullbody_searches, 2);
  EXPECT_GT(t.fullbody_expansions, 2);
  ASSERT_EQ(t.path.Modes(), (std::vector<std::string>{"biped", "fullbody"}));
  controllers::JointTrajectoryController jt({}, JointLimitsOf(Robot()), &Robot());
  const controllers::ControllerResult v = jt.Validate(t.path.segments[1]);
  EXPECT_NE(v.status, controllers::ControllerStatus::kFailed) << v.message;
}

// The meta-controller's hand-over contract (controllers/segment_contract.h) on tracked output:
// the kneel meets both its neighbours; a phase-1 biped -> crawl, a crawl pose away from where the
// kneel ends, a mount straight from the floor and a biped segment after a foot still hooked on a
// rung do not.
// A ladder (rungs every 0.3 m from 0.3 m, plane y = 1, climbed facing +y) and the first grasp a
// phase-1 ladder segment starts with: feet on the lowest rung, hands three rungs up.
WorldModel LadderWorld() {
  WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
  testing::AddLadder(&world, -0.3, 0.3, 1.0, 0.3, 0.3, 7);
  return world;
}
LadderGrasp FirstLadderGrasp(int hand_rung) {
  LadderGrasp g;
  const double xs[kNumLimbs] = {-0.11, 0.11, -0.12, 0.12};
  for (int l = 0; l < kNumLimbs; ++l) {
    g.targets[l].position = {xs[l], 1.0, l < 2 ? 0.3 : 0.3 + 0.3 * hand_rung};
    g.hooked[l] = true;
  }
  return g;
}
double DistanceToNearestRung(const WorldModel& world, const Vector3d& p, std::string* name) {
  double best = 1e9;
  for (const Bar& r : world.rungs) {
    const double d = (r.ClosestPointOnAxis(p) - p).norm();
    if (d < best) best = d, *name = r.name;
  }
  return best;
}

// The mount from a stance 0.4 m before the ladder: a full-body reach with the feet standing, then
// a first ladder grasp that hooks both hands on the hand rung while the feet still stand.
TEST(LadderMounting, MountReachesBothHooksOntoTheHandRungWithTheFeetStanding) {
  const WorldModel world = LadderWorld();
  LadderMounting mounting(Robot(), world);
  const auto [left, right] = Stance({0.0, 0.6}, M_PI / 2);
  std::string why;
  const auto motion = mounting.Mount(left, right, FirstLadderGrasp(3), &why);
  ASSERT_TRUE(motion) << why;
  EXPECT_EQ(motion->reach.waypoints.size(),
            static_cast<size_t>(mounting.options().reach_steps));
  ASSERT_FALSE(motion->grasps.empty());
  const LadderGrasp& seated = motion->grasps.back();
  for (Limb arm : {Limb::kLeftArm, Limb::kRightArm}) {
    EXPECT_TRUE(seated.is_hooked(arm));
    std::string rung;
    EXPECT_LT(DistanceToNearestRung(world, seated.target(arm).position, &rung), 0.03);
    EXPECT_EQ(rung, "rung_3");
  }
  for (Limb leg : {Limb::kLeftLeg, Limb::kRightLeg}) EXPECT_FALSE(seated.is_hooked(leg));
}

// Climbing one rung, the hands first: each hand goes the way the ladder controller takes it
// (up out of its rung, back off the ladder, up, forward over the next rung, down onto it:
// planner/kinematics/hook_way.h). A shelf behind the rungs across that way, clear of every grasp
// the climb holds, makes the climb invalid; without it the same climb is tracked.
TEST(LadderMounting, ClimbIsRefusedWhenAHooksWayToTheNextRungIsBlocked) {
  // Hooks level on their rungs, facing the ladder (+y), as phase 1 gives them.
  auto facing_ladder = [](LadderGrasp g) {
    for (auto& t : g.targets) {
      t.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()));
    }
    return g;
  };
  const LadderGrasp from = facing_ladder(FirstLadderGrasp(3));
  LadderGrasp next = facing_ladder(FirstLadderGrasp(4));
  for (int leg : {0, 1}) next.targets[leg].position.z() = 0.6;
  const std::vector<LadderGrasp> phase1 = {next};
  {
    const WorldModel world = LadderWorld();
    LadderMounting mounting(Robot(), world);
    std::string why;
    EXPECT_TRUE(mounting.Climb(from, phase1, &why)) << why;
  }
  WorldModel world = LadderWorld();
  // 2-8 cm behind the rung plane (y = 1), 8-12 cm over the hand rung (z = 1.2): under the next
  // rung's hooks, above the hand rung's, in front of the hanging body.
  testing::AddObstacle(&world, "shelf", 0.0, 0.95, 1.30, 0.3, 0.03, 0.02);
  LadderMounting mounting(Robot(), world);
  for (const LadderGrasp& g : {from, next}) {
    EXPECT_TRUE(mounting.Check(g, mounting.TorsoPoseFor(g)).ok)
        << mounting.Check(g, mounting.TorsoPoseFor(g)).message;
  }
  std::string why;
  EXPECT_FALSE(mounting.Climb(from, phase1, &why));
  EXPECT_NE(why.find("on its way"), std::string::npos) << why;
  EXPECT_NE(why.find("shelf"), std::string::npos) << why;
}

// The plan/track iteration (planner/reps/hd_region.h): two handrails at shoulder height, 0.54 m
// apart, on the straight way to the goal (tests/data/worlds/rail_gap.xml). Phase 1's torso box
// (0.5 m wide) passes between them facing the goal, the robot's torso shell does not: tracking
// fails at those steps. The region round them bars the steps that need full-body motion there,
// and the second phase 1 turns the robot sideways and side-steps through the gap, which tracks
// (and executes in physics: PlannedWalkTest.TurnsSidewaysThroughARailGap). With no time for
// the second search, the query fails with tracking's reason and says why.
TEST(PlanTrackIteration, PlansAgainRoundWhereTrackingFailed) {
  WorldModel world = testing::FlatWorld(-1, 4, -2, 2);
  testing::AddHandrail(&world, "rail_left", {1.0, 0.27, 1.3}, {2.0, 0.27, 1.3});
  testing::AddHandrail(&world, "rail_right", {1.0, -0.27, 1.3}, {2.0, -0.27, 1.3});
  PlanQuery query;
  query.goal_position = {3.0, 0.0, 0.0};
  PlannerOptions options;
  options.phase = PlanPhase::kFull;
  // Bounded by expansions, not wall time (the way round takes 265k; sanitizer builds are slow).
  options.max_expansions = 2000000;
  options.time_limit = options.replan_time_limit = options.tracking.time_limit = 1e9;
  options.max_iterations = 1;
  const PlanResult once = Plan(world, &Robot(), query, options);
  ASSERT_EQ(once.status, PlanStatus::kTrackingFailed) << once.message;
  ASSERT_TRUE(once.tracking);
  EXPECT_GE(once.tracking->failed_segment, 0);
  EXPECT_NE(once.message.find("rail_"), std::string::npos) << once.message;
  EXPECT_TRUE(once.hd_regions.empty());

  options.max_iterations = 4;
  const PlanResult again = Plan(world, &Robot(), query, options);
  ASSERT_TRUE(again.ok()) << again.message;
  EXPECT_EQ(again.iterations, 2);
  ASSERT_EQ(again.hd_regions.size(), 1u);
  EXPECT_EQ(again.hd_regions[0].reason, once.tracking->message);
  EXPECT_TRUE(again.path.AllExecutable());
  EXPECT_EQ(again.modes, std::vector<std::string>{"biped"});
  int between = 0;
  for (const FootstepWaypoint& w : again.path.segments.front().As<FootstepWaypoint>()) {
    const double mid_x = 0.5 * (w.left.x + w.right.x);
    if (mid_x < 1.1 || mid_x > 1.9) continue;
    ++between;
    EXPECT_NEAR(std::abs(std::sin(w.left.yaw)), 1.0, 0.15) << "at x " << mid_x;  // sideways
  }
  EXPECT_GT(between, 0);

  options.replan_time_limit = 0.0;
  const PlanResult no_time = Plan(world, &Robot(), query, options);
  EXPECT_EQ(no_time.status, PlanStatus::kTrackingFailed);
  EXPECT_EQ(no_time.iterations, 2);
  EXPECT_NE(no_time.message.find("then phase 1 found no path round the 1 high-dimensional region"),
            std::string::npos)
      << no_time.message;
}

TEST(SegmentContract, TrackedSegmentsMeetAndPhaseOneJumpsAreRefused) {
  using controllers::CheckHandOver;
  using controllers::ControllerStatus;
  const WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
  const HybridPath phase1 = KneelAndCrawl(RobotGeometry::FromRobot(Robot()));
  const TrackingResult t = TrackPath(phase1, world, Robot());
  ASSERT_TRUE(t.ok()) << t.message;
  for (std::size_t i = 1; i < t.path.segments.size(); ++i) {
    const auto r = CheckHandOver(t.path.segments[i - 1], t.path.segments[i], Robot());
    EXPECT_NE(r.status, ControllerStatus::kFailed) << i << ": " << r.message;
  }
  const auto jump = CheckHandOver(phase1.segments[0], phase1.segments[1], Robot());
  EXPECT_EQ(jump.status, ControllerStatus::kFailed);
  EXPECT_NE(jump.message.find("kneel"), std::string::npos) << jump.message;

  Segment far = t.path.segments[2];
  for (CrawlPose& p : far.As<CrawlPose>()) p.x += 0.3;
  const auto away = CheckHandOver(t.path.segments[1], far, Robot());
  EXPECT_EQ(away.status, ControllerStatus::kFailed);
  EXPECT_NE(away.message.find("COM"), std::string::npos) << away.message;

  LadderGrasp on_rungs;
  on_rungs.hooked = {true, true, true, true};
  const Segment ladder(std::vector<LadderGrasp>{on_rungs}, true);
  EXPECT_EQ(CheckHandOver(phase1.segments[0], ladder, Robot()).status, ControllerStatus::kFailed);
  EXPECT_EQ(CheckHandOver(ladder, phase1.segments[0], Robot()).status, ControllerStatus::kFailed);
  LadderGrasp standing = on_rungs;
  standing.hooked = {false, false, true, true};
  const Segment off(std::vector<LadderGrasp>{standing}, true);
  EXPECT_NE(CheckHandOver(off, phase1.segments[0], Robot()).status, ControllerStatus::kFailed);
}

TEST(Tracking, PlansThroughACeilingPassageAndBackUpInEveryHeading) {
  for (double yaw : {0.0, 2.1}) {
    const testing::Frame2 frame{1.5, -0.5, yaw};
    const WorldModel world = testing::CeilingPassageWorld(frame);
    AdaptivePlanner planner(world, &Robot());
    PlannerOptions options;
    options.phase = PlanPhase::kFull;
    options.time_limit = 60.0;
    const Vector2d start = frame.Point(-1.5, 0.0), goal = frame.Point(4.0, 0.0);
    PlanQuery query;
    query.x = start.x();
    query.y = start.y();
    query.yaw = yaw;
    query.goal_position = Vector3d(goal.x(), goal.y(), 0.0);
    const PlanResult result = planner.Plan(query, options);
    ASSERT_TRUE(result.ok()) << "yaw " << yaw << ": " << result.message;
    EXPECT_TRUE(result.path.AllExecutable());
    EXPECT_EQ(result.tracking->motions, 2);  // kneel down and stand up
  }
}

}  // namespace
}  // namespace hmp::planner
