// The full-body representation (its four primitive types, validity, projections), the tunnel,
// and the high-dimensional search over them (planner/fullbody/fullbody_representation.h,
// tunnel.h, fullbody_search.h).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "planner/fullbody/fullbody_representation.h"
#include "planner/fullbody/fullbody_search.h"
#include "planner/fullbody/kneeling.h"
#include "planner/reps/rep_types.h"
#include "tests/unit/planner_test_worlds.h"

namespace hmp::planner {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

using testing::Robot;

// Standing in the stand posture at the origin facing +x, feet loaded.
FullBodyState Standing(FullBodyRepresentation& rep) {
  const auto [left, right] = StanceSoles({0, 0}, 0.0, 0.0, RobotGeometry{}.foot_separation);
  const auto stand = StandPostureAt(rep.body(), left, right);
  EXPECT_TRUE(stand);
  return {*stand, LimbContacts::Feet()};
}

int Count(const std::vector<FullBodyMove>& moves, FullBodyPrimitive p) {
  int n = 0;
  for (const FullBodyMove& m : moves) n += m.primitive == p;
  return n;
}

TEST(Tunnel, MeasuresTheDistanceToThePathPolyline) {
  const Tunnel t({{0, 0}, {1, 0}, {1, 1}}, 0.3);
  EXPECT_NEAR(t.Distance({0.5, 0.2}), 0.2, 1e-12);
  EXPECT_NEAR(t.Distance({1.4, 0.5}), 0.4, 1e-12);
  EXPECT_NEAR(t.Distance({-0.3, -0.4}), 0.5, 1e-12);  // beyond the first point
  EXPECT_TRUE(t.Contains({0.5, 0.29}));
  EXPECT_FALSE(t.Contains({0.5, 0.31}));
  EXPECT_THROW(Tunnel({}, 0.3), std::invalid_argument);
}

// Standing: the free arms move joint by joint (14 joints, both ways, wherever within limits and
// clear); the loaded legs never do.
TEST(FullBodyRepresentation, JointPrimitivesMoveOnlyFreeLimbs) {
  const WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
  FullBodyOptions o;
  o.effectors = o.roots = o.adaptive = false;
  FullBodyRepresentation rep(Robot(), world, {}, o);
  const FullBodyState s = Standing(rep);
  ASSERT_TRUE(rep.Check(s).ok) << rep.Check(s).message;
  const auto moves = rep.Moves(s);
  EXPECT_GT(Count(moves, FullBodyPrimitive::kJoint), 14);
  EXPECT_LE(Count(moves, FullBodyPrimitive::kJoint), 28);
  for (const FullBodyMove& m : moves) {
    const JointVector dq = m.to.pose.q - s.pose.q;
    EXPECT_NEAR(dq.cwiseAbs().sum(), 5.0 * M_PI / 180.0, 1e-12) << m.label;
    EXPECT_EQ(dq.head<2 * kJointsPerLimb>().cwiseAbs().sum(), 0.0) << m.label << ": a leg moved";
    EXPECT_NEAR(m.cost, (5.0 * M_PI / 180.0) / o.joint_speed, 1e-12);
  }
}

// An effector move puts the free hand's sole frame exactly 2.5 cm away along one world axis.
TEST(FullBodyRepresentation, EffectorPrimitivesMoveAFreeSoleByTwoAndAHalfCentimetres) {
  const WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
  FullBodyOptions o;
  o.joints = o.roots = o.adaptive = false;
  FullBodyRepresentation rep(Robot(), world, {}, o);
  const FullBodyState s = Standing(rep);
  const auto moves = rep.Moves(s);
  ASSERT_GE(Count(moves, FullBodyPrimitive::kEffector), 6);
  KinematicsData fk(Robot());
  ForwardKinematics(Robot(), s.pose.root, s.pose.q, &fk);
  const auto before = fk.SolePose(Limb::kLeftArm), before_right = fk.SolePose(Limb::kRightArm);
  for (const FullBodyMove& m : moves) {
    ForwardKinematics(Robot(), m.to.pose.root, m.to.pose.q, &fk);
    const Vector3d dl = fk.SolePose(Limb::kLeftArm).translation() - before.translation();
    const Vector3d dr = fk.SolePose(Limb::kRightArm).translation() - before_right.translation();
    EXPECT_NEAR(dl.norm() + dr.norm(), 0.025, 1e-6) << m.label;
    EXPECT_NEAR(dl.cwiseAbs().maxCoeff() + dr.cwiseAbs().maxCoeff(), 0.025, 1e-6) << m.label;
  }
}

// A root move keeps the loaded soles exactly where they were (their legs re-solved by IK).
TEST(FullBodyRepresentation, RootPrimitivesKeepTheLoadedSolesInPlace) {
  const WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
  FullBodyOptions o;
  o.joints = o.effectors = o.adaptive = false;
  FullBodyRepresentation rep(Robot(), world, {}, o);
  const FullBodyState s = Standing(rep);
  const auto soles = rep.BipedProjection(s);
  std::vector<std::string> refused;
  const auto moves = rep.Moves(s, &refused);
  // Up 5 cm stretches the bent legs further than they reach? Either way x and y both ways and the
  // smallest turns must be there.
  ASSERT_GE(Count(moves, FullBodyPrimitive::kRoot), 6);
  bool forward = false, turned = false;
  for (const FullBodyMove& m : moves) {
    const auto after = rep.BipedProjection(m.to);
    for (int f = 0; f < 2; ++f) {
      EXPECT_LT((after[f].translation() - soles[f].translation()).norm(), 1e-6) << m.label;
      EXPECT_LT((after[f].linear() - soles[f].linear()).norm(), 1e-6) << m.label;
    }
    forward |= m.label == "root x +5 cm";
    turned |= m.label.rfind("root yaw +11.25", 0) == 0;
  }
  EXPECT_TRUE(forward);
  EXPECT_TRUE(turned);
}

// Standing with the COM between the feet, a foot cannot be released (the COM would leave the
// other sole's support): the lift is refused for that reason, and the adaptive primitive that
// shifts the body over the other sole is offered instead (with the left sole still there).
TEST(FullBodyRepresentation, AFootLiftsOnlyWhenTheOtherCarriesTheBody) {
  const WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
  FullBodyOptions o;
  o.joints = o.effectors = o.roots = false;
  FullBodyRepresentation rep(Robot(), world, {}, o);
  FullBodyState s = Standing(rep);
  // Arms rolled out a little: hanging straight, the right hand's plate meets the right thigh
  // when the body shifts left.
  s.pose.q[LimbIndex(Limb::kLeftArm) * kJointsPerLimb + 1] += 0.1;
  s.pose.q[LimbIndex(Limb::kRightArm) * kJointsPerLimb + 1] -= 0.1;
  ASSERT_TRUE(rep.Check(s).ok) << rep.Check(s).message;
  const auto soles = rep.BipedProjection(s);
  Isometry3d target = soles[1];
  target.translation().x() += 0.2;
  rep.SetTargets({{Limb::kRightLeg, target}});
  std::vector<std::string> refused;
  const auto moves = rep.Moves(s, &refused);
  bool lift_refused = false;
  for (const std::string& w : refused) {
    lift_refused |= w.find("right_leg lift: statically unstable") != std::string::npos;
  }
  EXPECT_TRUE(lift_refused);
  const FullBodyMove* shift_move = nullptr;
  for (const FullBodyMove& m : moves) {
    if (m.label == "right_leg: the body over the other supports") shift_move = &m;
  }
  ASSERT_NE(shift_move, nullptr);
  const FullBodyMove& shift = *shift_move;
  const auto after = rep.BipedProjection(shift.to);
  EXPECT_LT((after[0].translation() - soles[0].translation()).norm(), 1e-6);
  EXPECT_LT((rep.Com(shift.to).head<2>() - soles[0].translation().head<2>()).norm(), 0.031);
}

// The search: a step of the right foot 0.2 m forward from standing: the body over the left sole,
// then the foot lifted, carried and set down (adaptive primitives). Every state on the way is
// valid and inside the tunnel.
TEST(FullBodySearch, StepsAFootForwardByShiftingTheBodyFirst) {
  const WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
  FullBodyRepresentation rep(Robot(), world);
  const FullBodyState s = Standing(rep);
  const auto soles = rep.BipedProjection(s);
  Isometry3d target = soles[1];
  target.translation().x() += 0.2;
  rep.SetTargets({{Limb::kRightLeg, target}});
  rep.SetTunnel(Tunnel({{0, 0}, {0.1, 0}}, 0.3));
  const FullBodySearchResult r = SearchFullBody(rep, s);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(rep.AtTargets(r.states.back()));
  // The body over the left sole first, then the foot lifted, carried and set down.
  std::vector<std::string> adaptive;
  for (const FullBodyMove& m : r.moves) {
    if (m.primitive == FullBodyPrimitive::kAdaptive) adaptive.push_back(m.label);
  }
  ASSERT_EQ(adaptive.size(), 4u);
  EXPECT_EQ(adaptive[0], "right_leg: the body over the other supports");
  EXPECT_EQ(adaptive[1], "right_leg lift");
  EXPECT_EQ(adaptive[2].rfind("right_leg over its target at", 0), 0u) << adaptive[2];
  EXPECT_EQ(adaptive[3], "right_leg down onto its target");
  for (const FullBodyState& st : r.states) EXPECT_TRUE(rep.Check(st).ok) << rep.Check(st).message;
  const BodyMotion motion = r.Motion();
  EXPECT_EQ(motion.poses.size(), r.states.size());
  EXPECT_TRUE(motion.contacts.back().sole[1]);
}

// The same step with a post 12.5 cm outside the left hand's centre (4 cm clear of its plate, the
// end links' 3 cm obstacle clearance kept): shifting the body over the left sole carries the
// hanging hand into it, so the direct way (shift, lift, carry, set down) is refused at its first
// move. The search takes the hands out of the way first (carried in front of the
// chest, or joint by joint), then shifts, lifts, carries and sets the foot down: tracking is a
// search, not a fixed recipe.
TEST(FullBodySearch, FindsAnotherWayWhereTheDirectOneIsBlocked) {
  WorldModel world = testing::FlatWorld(-5, 5, -5, 5);
  FullBodyRepresentation probe(Robot(), world);
  const FullBodyState s0 = Standing(probe);
  const auto soles = probe.BipedProjection(s0);
  KinematicsData fk(Robot());
  ForwardKinematics(Robot(), s0.pose.root, s0.pose.q, &fk);
  const Vector3d hand = fk.SolePose(Limb::kLeftArm).translation();
  testing::AddObstacle(&world, "post", hand.x(), hand.y() + 0.125, hand.z() - 0.02, 0.08, 0.02,
                       0.08);
  Isometry3d target = soles[1];
  target.translation().x() += 0.2;
  FullBodyRepresentation rep(Robot(), world);
  const FullBodyState s = Standing(rep);
  ASSERT_TRUE(rep.Check(s).ok) << rep.Check(s).message;
  rep.SetTargets({{Limb::kRightLeg, target}});
  // From the start the shift is offered only with the arms carried in front of the chest.
  std::vector<std::string> offered;
  for (const FullBodyMove& m : rep.Moves(s)) offered.push_back(m.label);
  const auto has = [&](const std::string& label) {
    return std::find(offered.begin(), offered.end(), label) != offered.end();
  };
  EXPECT_FALSE(has("right_leg: the body over the other supports"));
  EXPECT_TRUE(has("right_leg: the body over the other supports, the arms carried"));

  const FullBodySearchResult r = SearchFullBody(rep, s);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(rep.AtTargets(r.states.back()));
  // The left hand went out of the post's way before the body moved over the left sole.
  bool arms_moved = false;
  for (const FullBodyMove& m : r.moves) {
    arms_moved |= m.label.rfind("left_arm", 0) == 0 ||
                  m.label == "right_leg: the body over the other supports, the arms carried";
    if (m.label.rfind("right_leg: the body over the other supports", 0) == 0) break;
  }
  EXPECT_TRUE(arms_moved);
}

}  // namespace
}  // namespace hmp::planner
