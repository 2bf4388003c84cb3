// Kinematics without MuJoCo: FK against hand-computed positions, IK accuracy and failure
// reporting, mass/COM, and the FCL collision checker (world and self).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "planner/kinematics/collision_checker.h"
#include "planner/kinematics/forward_kinematics.h"
#include "planner/kinematics/inverse_kinematics.h"
#include "planner/kinematics/robot_model.h"

namespace hmp::planner {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kL = 0.40;                                       // upper = lower limb length
const Vector3d kSole(0.03, 0.0, -0.08), kHook(0.18, 0.0, -0.05);  // in the ankle frame

const RobotModel& Model() {
  static const RobotModel model =
      RobotModel::LoadUrdf(std::string(HMP_SOURCE_DIR) + "/models/mhi_humanoid.urdf");
  return model;
}

constexpr std::array<Limb, kNumLimbs> kLimbs = {Limb::kLeftLeg, Limb::kRightLeg, Limb::kLeftArm,
                                                Limb::kRightArm};

Vector3d Base(Limb limb) {
  switch (limb) {
    case Limb::kLeftLeg:
      return {0, 0.11, -0.06};
    case Limb::kRightLeg:
      return {0, -0.11, -0.06};
    case Limb::kLeftArm:
      return {0, 0.27, 0.48};
    case Limb::kRightArm:
      return {0, -0.27, 0.48};
  }
  return {};
}

// A planar limb (yaw = roll = 0): ankle centre and foot pitch in the torso frame.
Vector3d PlanarAnkle(Limb limb, double hip_pitch, double knee) {
  const auto down = [](double a) { return Vector3d(-kL * std::sin(a), 0, -kL * std::cos(a)); };
  return Base(limb) + down(hip_pitch) + down(hip_pitch + knee);
}

Eigen::Matrix3d Ry(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitY()).toRotationMatrix(); }

LimbJoints RandomLimb(const RobotModel& model, Limb limb, std::mt19937* rng) {
  LimbJoints q;
  for (int j = 0; j < kJointsPerLimb; ++j) {
    const int a = LimbIndex(limb) * kJointsPerLimb + j;
    q[j] = std::uniform_real_distribution<double>(model.lower(a), model.upper(a))(*rng);
  }
  return q;
}

bool WithinLimits(const RobotModel& model, Limb limb, const LimbJoints& q) {
  for (int j = 0; j < kJointsPerLimb; ++j) {
    const int a = LimbIndex(limb) * kJointsPerLimb + j;
    if (q[j] < model.lower(a) - 1e-12 || q[j] > model.upper(a) + 1e-12) return false;
  }
  return true;
}

// ---- Model ------------------------------------------------------------------------------------

TEST(RobotModelTest, LoadsTreeJointsAndMass) {
  const RobotModel& m = Model();
  EXPECT_EQ(m.links()[0].name, "torso");
  for (int i = 1; i < m.num_links(); ++i) EXPECT_LT(m.links()[i].parent, i) << m.links()[i].name;
  for (int a = 0; a < kNumActuatedJoints; ++a) {
    const LinkInfo& link = m.links()[m.ActuatedLink(a)];
    EXPECT_EQ(link.joint_name, ActuatedJointName(a));
    EXPECT_EQ(link.actuated_index, a);
  }
  EXPECT_EQ(m.links()[m.ActuatedLink(3)].joint_name, "left_leg_knee");
  EXPECT_NEAR(m.upper(3), 145 * M_PI / 180, 1e-10);
  EXPECT_NEAR(m.lower(2), -185 * M_PI / 180, 1e-10);
  EXPECT_NEAR(m.total_mass(), 150.0, 1e-9);
  EXPECT_NEAR(m.limb(Limb::kRightArm).upper_length, 0.40, 1e-12);
  EXPECT_TRUE(m.limb(Limb::kLeftLeg).sole_offset.isApprox(kSole));
  // Capsules come back as one primitive with the MJCF geom name.
  const int upper = CollisionChecker(m, {}).GeometryIndex("left_leg_upper");
  ASSERT_GE(upper, 0);
  EXPECT_EQ(m.geometries()[upper].type, GeometryType::kCapsule);
  EXPECT_NEAR(m.geometries()[upper].size.y(), 0.30, 1e-12);
  EXPECT_EQ(m.geometries().size(), 22u);  // torso, head, 4 x (upper, lower, sole, bar, tip)
}

TEST(RobotModelTest, MissingFileNamesIt) {
  try {
    RobotModel::LoadUrdf("/nonexistent/robot.urdf");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos);
  }
}

// ---- Forward kinematics -----------------------------------------------------------------------

TEST(ForwardKinematicsTest, ZeroPose) {
  const RobotModel& m = Model();
  KinematicsData d(m);
  ForwardKinematics(m, Isometry3d::Identity(), JointVector::Zero(), &d);
  for (Limb limb : kLimbs) {
    const Vector3d ankle = Base(limb) + Vector3d(0, 0, -2 * kL);
    EXPECT_TRUE(d.SolePose(limb).translation().isApprox(ankle + kSole, 1e-12));
    EXPECT_TRUE(d.HookPose(limb).translation().isApprox(ankle + kHook, 1e-12));
    EXPECT_TRUE(d.SolePose(limb).linear().isIdentity(1e-12));
    EXPECT_TRUE(LimbFk(m, limb, LimbJoints::Zero()).isApprox(d.SolePose(limb), 1e-12));
  }
  // COM by hand: torso 61 kg at z 0.27, neck 1 at 0.58, head 4 at 0.675; per leg 1.5+1.5 at the
  // hip (-0.06), 7 at -0.26, 5.5 at -0.66, 1+1 at -0.86, 3.5 at -0.915 (x 0.03); per arm the
  // same 0.54 m higher. In x only the feet/hands (3.5 kg at 0.03) and the head (4 kg at 0.01).
  const double leg = 3 * -0.06 + 7 * -0.26 + 5.5 * -0.66 + 2 * -0.86 + 3.5 * -0.915;
  const double arm = leg + 21 * 0.54;
  const double z = (61 * 0.27 + 1 * 0.58 + 4 * 0.675 + 2 * leg + 2 * arm) / 150;
  EXPECT_NEAR(d.mass, 150.0, 1e-12);
  EXPECT_TRUE(d.com.isApprox(Vector3d((4 * 3.5 * 0.03 + 4 * 0.01) / 150, 0, z), 1e-12))
      << d.com.transpose();
}

TEST(ForwardKinematicsTest, StandKeyframeSolesOnTheFloor) {
  const RobotModel& m = Model();
  const Keyframe stand = StandKeyframe();
  EXPECT_NEAR(stand.root.translation().z(), 0.9310168623, 1e-10);  // the MJCF keyframe
  KinematicsData d(m);
  ForwardKinematics(m, stand.root, stand.q, &d);
  for (Limb limb : {Limb::kLeftLeg, Limb::kRightLeg}) {
    EXPECT_TRUE(d.SolePose(limb).translation().isApprox(Vector3d(0.03, Base(limb).y(), 0.0), 1e-9))
        << d.SolePose(limb).translation().transpose();
    EXPECT_TRUE(d.SolePose(limb).linear().isIdentity(1e-12));
    EXPECT_TRUE(
        d.HookPose(limb).translation().isApprox(Vector3d(0.18, Base(limb).y(), 0.03), 1e-9));
  }
  for (Limb limb : {Limb::kLeftArm, Limb::kRightArm}) {
    const Vector3d ankle = stand.root * PlanarAnkle(limb, 0.05, 0.15);
    EXPECT_TRUE(d.SolePose(limb).translation().isApprox(ankle + Ry(0.2) * kSole, 1e-12));
    EXPECT_TRUE(d.SolePose(limb).linear().isApprox(Ry(0.2), 1e-12));
  }
}

TEST(ForwardKinematicsTest, CrawlKeyframeAllSolesFlatOnTheFloor) {
  const RobotModel& m = Model();
  const Keyframe crawl = CrawlKeyframe();
  KinematicsData d(m);
  ForwardKinematics(m, crawl.root, crawl.q, &d);
  for (Limb limb : kLimbs) {
    EXPECT_NEAR(d.SolePose(limb).translation().z(), 0.0, 1e-12) << kLimbNames[LimbIndex(limb)];
    EXPECT_TRUE(d.SolePose(limb).linear().isIdentity(1e-12));
    // Under its hip/shoulder: torso +z is world +x after the 90 degree pitch.
    EXPECT_NEAR(d.SolePose(limb).translation().x(), Base(limb).z() + 0.03, 1e-12);
  }
}

TEST(ForwardKinematicsTest, RootPoseMovesEverythingRigidly) {
  const RobotModel& m = Model();
  std::mt19937 rng(7);
  JointVector q;
  for (int a = 0; a < kNumActuatedJoints; ++a) {
    q[a] = std::uniform_real_distribution<double>(m.lower(a), m.upper(a))(rng);
  }
  const Isometry3d root = MakePose(Vector3d(1, -2, 0.5), Eigen::Quaterniond(0.3, 0.5, -0.2, 0.7));
  KinematicsData d(m), d0(m);
  ForwardKinematics(m, root, q, &d);
  ForwardKinematics(m, Isometry3d::Identity(), q, &d0);
  for (Limb limb : kLimbs) {
    EXPECT_TRUE(d.SolePose(limb).isApprox(root * d0.SolePose(limb), 1e-12));
    EXPECT_TRUE(d0.SolePose(limb).isApprox(LimbFk(m, limb, LimbSegment(q, limb)), 1e-12));
    EXPECT_TRUE(d0.HookPose(limb).isApprox(LimbHookFk(m, limb, LimbSegment(q, limb)), 1e-12));
  }
  EXPECT_TRUE(d.com.isApprox(root * d0.com, 1e-12));
}

// ---- Inverse kinematics -----------------------------------------------------------------------

TEST(InverseKinematicsTest, PoseTargetsFromRandomConfigurationsAreExact) {
  const RobotModel& m = Model();
  std::mt19937 rng(42);
  int solved = 0, total = 0;
  for (Limb limb : kLimbs) {
    for (int i = 0; i < 500; ++i, ++total) {
      const LimbJoints truth = RandomLimb(m, limb, &rng);
      const Isometry3d target = LimbFk(m, limb, truth);
      const IkResult r = SolveLimbPose(m, limb, target, LimbJoints::Zero());
      const Isometry3d got = LimbFk(m, limb, r.q);
      ASSERT_TRUE(WithinLimits(m, limb, r.q));
      if (!r.ok()) continue;
      ++solved;
      EXPECT_LT((got.translation() - target.translation()).norm(), 1e-6);
      EXPECT_LT(RotationDistance(got.linear(), target.linear()), 1e-6);
      EXPECT_LT(r.position_error, 1e-9);
    }
  }
  EXPECT_EQ(solved, total);
}

TEST(InverseKinematicsTest, SeedSelectsTheSwivel) {
  const RobotModel& m = Model();
  std::mt19937 rng(3);
  int recovered = 0;
  for (int i = 0; i < 200; ++i) {
    const LimbJoints truth = RandomLimb(m, Limb::kLeftArm, &rng);
    const IkResult r = SolveLimbPose(m, Limb::kLeftArm, LimbFk(m, Limb::kLeftArm, truth), truth);
    ASSERT_TRUE(r.ok()) << r.message;
    recovered += (r.q - truth).norm() < 1e-6;
  }
  EXPECT_GE(recovered, 198);  // seeded with the answer, the answer comes back
}

TEST(InverseKinematicsTest, HookAndHookPoseTargets) {
  const RobotModel& m = Model();
  std::mt19937 rng(11);
  int solved = 0, total = 0;
  for (Limb limb : kLimbs) {
    for (int i = 0; i < 200; ++i, ++total) {
      const LimbJoints truth = RandomLimb(m, limb, &rng);
      const Isometry3d hook = LimbHookFk(m, limb, truth);
      const IkResult r = SolveLimbPosition(m, limb, hook.translation(), LimbJoints::Zero());
      ASSERT_TRUE(WithinLimits(m, limb, r.q));
      if (r.ok()) {
        ++solved;
        EXPECT_LT((LimbHookFk(m, limb, r.q).translation() - hook.translation()).norm(), 1e-6);
      }
      const IkResult p = SolveLimbPose(m, limb, hook, LimbJoints::Zero(), {}, EndFrame::kHook);
      ASSERT_TRUE(p.ok()) << p.message;
      EXPECT_TRUE(LimbHookFk(m, limb, p.q).isApprox(hook, 1e-9));
    }
  }
  EXPECT_GE(solved, total * 99 / 100);
}

TEST(InverseKinematicsTest, SolePositionAndYaw) {
  const RobotModel& m = Model();
  std::mt19937 rng(5);
  int solved = 0, total = 0;
  for (Limb limb : kLimbs) {
    for (int i = 0; i < 200; ++i, ++total) {
      const LimbJoints truth = RandomLimb(m, limb, &rng);
      const Isometry3d sole = LimbFk(m, limb, truth);
      const Vector3d x = sole.linear().col(0);
      if (x.head<2>().norm() < 0.2) continue;  // heading ill-defined: sole x almost vertical
      const double yaw = std::atan2(x.y(), x.x());
      const IkResult r = SolveSolePositionYaw(m, limb, sole.translation(), yaw, LimbJoints::Zero());
      if (!r.ok()) continue;
      ++solved;
      const Isometry3d got = LimbFk(m, limb, r.q);
      EXPECT_LT((got.translation() - sole.translation()).norm(), 1e-6);
      EXPECT_NEAR(std::atan2(got.linear()(1, 0), got.linear()(0, 0)), yaw, 1e-6);
    }
  }
  EXPECT_GE(solved, total * 95 / 100);
}

TEST(InverseKinematicsTest, UnreachableTargetsSayOutOfReach) {
  const RobotModel& m = Model();
  Isometry3d far = Isometry3d::Identity();
  far.translation() = Vector3d(0.3, 0.11, -1.5);
  const IkResult pose = SolveLimbPose(m, Limb::kLeftLeg, far, LimbJoints::Zero());
  EXPECT_EQ(pose.status, IkStatus::kOutOfReach) << pose.message;
  EXPECT_GT(pose.position_error, 0.5);
  EXPECT_TRUE(WithinLimits(m, Limb::kLeftLeg, pose.q));
  const IkResult hook = SolveLimbPosition(m, Limb::kLeftLeg, far.translation(), LimbJoints::Zero());
  EXPECT_EQ(hook.status, IkStatus::kOutOfReach) << hook.message;
  const IkResult yaw =
      SolveSolePositionYaw(m, Limb::kLeftLeg, far.translation(), 0.0, LimbJoints::Zero());
  EXPECT_EQ(yaw.status, IkStatus::kOutOfReach) << yaw.message;
  EXPECT_STREQ(ToString(IkStatus::kOutOfReach), "out of reach");
}

TEST(InverseKinematicsTest, ReachableButBeyondJointLimits) {
  const RobotModel& m = Model();
  // Sole below the hip but turned 180 degrees: hip yaw + ankle yaw reach only 120.
  Isometry3d target = Isometry3d::Identity();
  target.linear() = Eigen::AngleAxisd(M_PI, Vector3d::UnitZ()).toRotationMatrix();
  target.translation() = Vector3d(0.0, 0.11, -0.8);
  const IkResult r = SolveLimbPose(m, Limb::kLeftLeg, target, LimbJoints::Zero());
  EXPECT_EQ(r.status, IkStatus::kJointLimits) << r.message;
  EXPECT_GT(r.orientation_error, 0.5);
  EXPECT_TRUE(WithinLimits(m, Limb::kLeftLeg, r.q));
  // Too close to the hip: the knee would have to fold past 145 degrees.
  target.linear().setIdentity();
  target.translation() = Vector3d(0.03, 0.11, -0.06 - 0.1 - 0.08);
  EXPECT_EQ(SolveLimbPose(m, Limb::kLeftLeg, target, LimbJoints::Zero()).status,
            IkStatus::kJointLimits);
}

TEST(InverseKinematicsTest, WholeBodyRootMotionKeepsSolesPlanted) {
  const RobotModel& m = Model();
  const Keyframe stand = StandKeyframe();
  KinematicsData d(m);
  ForwardKinematics(m, stand.root, stand.q, &d);
  std::vector<LimbTarget> targets;
  for (Limb limb : {Limb::kLeftLeg, Limb::kRightLeg}) {
    targets.push_back({limb, LimbTarget::Kind::kSolePose, d.SolePose(limb), 0.0});
  }
  targets.push_back(
      {Limb::kLeftArm, LimbTarget::Kind::kHookPosition, d.HookPose(Limb::kLeftArm), 0});
  // Root moved 5 cm forward and down, yawed 22.5 degrees (paper's root motions).
  Isometry3d root = stand.root;
  root.translation() += Vector3d(0.05, 0, -0.05);
  root.linear() = Eigen::AngleAxisd(M_PI / 8, Vector3d::UnitZ()).toRotationMatrix();
  const WholeBodyIkResult r = SolveWholeBodyIk(m, root, targets, stand.q);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.limbs.size(), 3u);
  KinematicsData moved(m);
  ForwardKinematics(m, root, r.q, &moved);
  for (Limb limb : {Limb::kLeftLeg, Limb::kRightLeg}) {
    EXPECT_TRUE(moved.SolePose(limb).isApprox(d.SolePose(limb), 1e-9));
  }
  EXPECT_LT(
      (moved.HookPose(Limb::kLeftArm).translation() - d.HookPose(Limb::kLeftArm).translation())
          .norm(),
      1e-6);
  EXPECT_TRUE(LimbSegment(r.q, Limb::kRightArm).isApprox(LimbSegment(stand.q, Limb::kRightArm)));
  // A world-frame yaw target with a pitched torso.
  Isometry3d pitched = stand.root;
  pitched.linear() = Eigen::AngleAxisd(0.2, Vector3d::UnitY()).toRotationMatrix();
  Isometry3d foot = d.SolePose(Limb::kLeftLeg);
  const WholeBodyIkResult y = SolveWholeBodyIk(
      m, pitched, {{Limb::kLeftLeg, LimbTarget::Kind::kSolePositionYaw, foot, 0.3}}, stand.q);
  ASSERT_TRUE(y.ok()) << y.message;
  ForwardKinematics(m, pitched, y.q, &moved);
  const Eigen::Matrix3d r_sole = moved.SolePose(Limb::kLeftLeg).linear();
  EXPECT_NEAR(std::atan2(r_sole(1, 0), r_sole(0, 0)), 0.3, 1e-6);
}

// ---- Collision checking -----------------------------------------------------------------------

struct Posed {
  KinematicsData fk;
  explicit Posed(const Keyframe& k) : fk(Model()) { ForwardKinematics(Model(), k.root, k.q, &fk); }
};

TEST(CollisionCheckerTest, DefaultAllowedPairsAreTheJointNeighbours) {
  const std::vector<LinkPair> pairs = DefaultAllowedSelfPairs(Model());
  EXPECT_EQ(pairs.size(), 13u);
  EXPECT_NE(std::find(pairs.begin(), pairs.end(), LinkPair("torso", "left_leg_hip_pitch_link")),
            pairs.end());
  EXPECT_NE(std::find(pairs.begin(), pairs.end(),
                      LinkPair("right_arm_elbow_link", "right_arm_wrist_yaw_link")),
            pairs.end());
  EXPECT_NE(std::find(pairs.begin(), pairs.end(), LinkPair("torso", "head_pitch_link")),
            pairs.end());
}

TEST(CollisionCheckerTest, BoxAtTheTorsoCollidesFarAwayDoesNot) {
  const RobotModel& m = Model();
  const Keyframe stand = StandKeyframe();
  Posed p(stand);
  Isometry3d at_torso = stand.root;
  at_torso.translation() += Vector3d(0.1, 0, 0.3);
  const CollisionChecker hit(m, {CollisionShape::Box("crate", at_torso, Vector3d(0.1, 0.1, 0.1))});
  CollisionData data(hit);
  CollisionReport report;
  EXPECT_FALSE(hit.IsCollisionFree(p.fk, {}, &data, &report));
  ASSERT_EQ(report.contacts.size(), 1u);
  EXPECT_EQ(report.contacts[0].second, "crate");
  EXPECT_EQ(report.contacts[0].first, "torso_shell (torso)") << report.Describe();
  EXPECT_GT(report.contacts[0].depth, 0.05);

  Isometry3d far = Isometry3d::Identity();
  far.translation() = Vector3d(3, 0, 1);
  const CollisionChecker free(m, {CollisionShape::Box("crate", far, Vector3d(0.1, 0.1, 0.1)),
                                  CollisionShape::Sphere("ball", Vector3d(0, 3, 1), 0.2),
                                  CollisionShape::Capsule("pipe", far, 0.05, 1.0)});
  CollisionData free_data(free);
  EXPECT_TRUE(free.IsCollisionFree(p.fk, {}, &free_data, &report)) << report.Describe();
  CollisionContact closest;
  const double dist = free.WorldDistance(p.fk, {}, &free_data, &closest);
  EXPECT_GT(dist, 2.0);
  EXPECT_LT(dist, 3.0);
}

TEST(CollisionCheckerTest, SolesOnTheFloorAreAllowedOnlyWhenAsked) {
  const RobotModel& m = Model();
  Posed p(StandKeyframe());
  // The soles sit at z = 0; a floor 5 mm higher makes them penetrate.
  const CollisionChecker checker(m, {CollisionShape::Floor("floor", 0.005)});
  CollisionData data(checker);
  CollisionReport report;
  CollisionQuery query;
  query.find_all = true;
  EXPECT_FALSE(checker.IsCollisionFree(p.fk, query, &data, &report));
  EXPECT_EQ(report.contacts.size(), 2u) << report.Describe();  // the two sole plates
  EXPECT_NEAR(report.contacts[0].depth, 0.005, 1e-9);
  EXPECT_NE(report.contacts[0].first.find("sole_plate"), std::string::npos);

  CollisionQuery feet;
  feet.allowed_world_links = {checker.LimbEndLink(Limb::kLeftLeg),
                              checker.LimbEndLink(Limb::kRightLeg)};
  EXPECT_TRUE(checker.IsCollisionFree(p.fk, feet, &data, &report)) << report.Describe();

  CollisionQuery tolerant;
  tolerant.penetration_tolerance = 0.01;
  EXPECT_TRUE(checker.IsCollisionFree(p.fk, tolerant, &data, &report)) << report.Describe();

  // Allowed sole plates only: a hook pushed into the floor still counts.
  CollisionQuery plates;
  plates.allowed_world_geometries = {checker.GeometryIndex("left_leg_sole_plate"),
                                     checker.GeometryIndex("right_leg_sole_plate")};
  EXPECT_TRUE(checker.IsCollisionFree(p.fk, plates, &data, &report)) << report.Describe();
  const CollisionChecker high(m, {CollisionShape::Floor("floor", 0.05)});
  CollisionData high_data(high);
  EXPECT_FALSE(high.IsCollisionFree(p.fk, plates, &high_data, &report));
  EXPECT_NE(report.Describe().find("hook_tip"), std::string::npos) << report.Describe();
  EXPECT_NEAR(high.WorldDistance(p.fk, plates, &high_data), -0.05 + 0.015 + 0.008 + 0.0, 0.03);
}

TEST(CollisionCheckerTest, SelfCollisionCrossedLegsButNotKeyframes) {
  const RobotModel& m = Model();
  const CollisionChecker checker(m, {});
  CollisionData data(checker);
  CollisionReport report;
  CollisionQuery query;
  query.find_all = true;
  EXPECT_TRUE(checker.IsCollisionFree(Posed(StandKeyframe()).fk, query, &data, &report))
      << report.Describe();
  EXPECT_TRUE(checker.IsCollisionFree(Posed(CrawlKeyframe()).fk, query, &data, &report))
      << report.Describe();

  Keyframe crossed = StandKeyframe();
  crossed.q[1] = -0.4;  // left hip roll swings the left leg across the right one
  EXPECT_FALSE(checker.IsCollisionFree(Posed(crossed).fk, query, &data, &report));
  ASSERT_FALSE(report.contacts.empty());
  for (const CollisionContact& c : report.contacts) {
    EXPECT_NE(c.first.find("left_leg"), std::string::npos) << report.Describe();
    EXPECT_NE(c.second.find("right_leg"), std::string::npos) << report.Describe();
  }
  CollisionQuery world_only;
  world_only.check_self = false;
  EXPECT_TRUE(checker.IsCollisionFree(Posed(crossed).fk, world_only, &data));
}

}  // namespace
}  // namespace hmp::planner
