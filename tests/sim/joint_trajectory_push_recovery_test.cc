// Push recovery of the joint-trajectory controller (controllers/joint_trajectory_controller.h,
// JointTrajectoryConfig::push_recovery, off by default, on through
// controllers/config/joint_trajectory_push_recovery.yaml): the robot stepping up the stairs on one
// leg, pushed by a declared 150 N, 0.2 s push on the torso (sim/disturbance.h), sets its swing sole
// down where the plan had it (before lift-off or after landing), waits until its body is calm, and
// climbs on to the top. Each push is the push before the failure of a seeded `hmp bench-controllers
// --perturb pose,friction,gain,push150` run of stairs_up that ended in `tracking_error` without
// the recovery (main at dd3dfc6: the torso 0.35 m off its plan 1.3-1.6 s after the push, tipping
// over the stance sole), declared here alone with that seed's pose, friction and gain
// perturbations. Judged by the harness (sim/fall_detector, execution_judge); bounded by
// simulated time (the path's budget).

#include <gtest/gtest.h>

#include <string>

#include "sim/disturbance.h"
#include "sim/execute_run.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

struct PushCase {
  const char* name;
  std::uint64_t seed;
  const char* push;  // T:FX,FY,FZ:D as `hmp execute --push`
};

void PrintTo(const PushCase& c, std::ostream* os) { *os << c.name; }

class JointTrajectoryPushRecoveryTest : public ::testing::TestWithParam<PushCase> {};

TEST_P(JointTrajectoryPushRecoveryTest, ClimbsTheStairsAfterAPushOnOneLeg) {
  const PushCase& c = GetParam();
  ExecuteOptions o;
  o.world = test::SourcePath("worlds/stairs.xml");
  o.path_file = test::SourcePath("tests/data/paths/stairs_up.json");
  o.source_dir = test::SourcePath("");
  o.seed = c.seed;
  o.perturb = DefaultPerturbClasses();  // pose, friction, gain of that seed
  o.pushes = {ParsePush(c.push)};
  o.clearance_period = 0;
  // The default controller (no recovery) aborts on this push, as main did.
  const ExecuteResult without = RunExecute(o);
  ASSERT_EQ(without.pushes.size(), 1u);  // declared and applied
  EXPECT_EQ(without.reason, "tracking_error") << without.message;
  o.controller_config = test::SourcePath("controllers/config/joint_trajectory_push_recovery.yaml");
  const ExecuteResult r = RunExecute(o);
  ASSERT_EQ(r.pushes.size(), 1u);
  EXPECT_TRUE(r.success) << r.reason << ": " << r.message;
  EXPECT_NE(r.reason, "tracking_error") << r.message;
  EXPECT_NE(r.reason, "fell") << r.message;
  EXPECT_GE(r.error_to_last_waypoint, 0.0);
  EXPECT_LT(r.error_to_last_waypoint, 0.10) << r.error_measure;  // the full-body root tolerance
}

INSTANTIATE_TEST_SUITE_P(
    DeclaredPushes, JointTrajectoryPushRecoveryTest,
    ::testing::Values(
        // Towards the swing (left) side, 0.9 s into the left foot's lift: without the recovery
        // the body tipped over the inner edge of the right sole (abort 1.3 s after the push).
        PushCase{"towards_the_swing_leg", 5, "19.992:56.60,138.91,0:0.2"},
        // Forwards and to the right, on the left leg as the right foot swings up a step.
        PushCase{"forward_towards_the_swing_leg", 10, "42.039:87.34,-121.95,0:0.2"}),
    [](const ::testing::TestParamInfo<PushCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace hmp::sim
