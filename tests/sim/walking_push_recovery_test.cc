// Push recovery of the walking controller (controllers/walking_controller.h,
// WalkingConfig::push_recovery): a walking robot pushed by a declared 150 N, 0.2 s push on the
// torso (sim/disturbance.h) walks on to its goal without falling. Each push below is the first
// push of a seeded `hmp bench-controllers --perturb pose,friction,gain,push150` run that fell
// without the recovery (the walking controller of main before it: fell 2.4, 1.6 and 3.3 s after
// the push, sideways over a sole's outer edge), declared here alone with that seed's pose,
// friction and gain perturbations. Judged by the harness (sim/fall_detector, execution_judge);
// bounded by simulated time (the path's budget).

#include <gtest/gtest.h>

#include <string>

#include "sim/disturbance.h"
#include "sim/execute_run.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

struct PushCase {
  const char* name;
  const char* fixture;
  std::uint64_t seed;
  const char* push;  // T:FX,FY,FZ:D as `hmp execute --push`
};

void PrintTo(const PushCase& c, std::ostream* os) { *os << c.name; }

class WalkingPushRecoveryTest : public ::testing::TestWithParam<PushCase> {};

TEST_P(WalkingPushRecoveryTest, WalksOnToTheGoalWithoutFalling) {
  const PushCase& c = GetParam();
  ExecuteOptions o;
  o.world = test::SourcePath("worlds/flat.xml");
  o.path_file = test::SourcePath(std::string("tests/data/paths/") + c.fixture);
  o.source_dir = test::SourcePath("");
  o.seed = c.seed;
  o.perturb = DefaultPerturbClasses();  // pose, friction, gain of that seed
  o.pushes = {ParsePush(c.push)};
  o.clearance_period = 0;
  const ExecuteResult r = RunExecute(o);
  ASSERT_EQ(r.pushes.size(), 1u);  // declared and applied
  EXPECT_TRUE(r.success) << r.reason << ": " << r.message;
  EXPECT_NE(r.reason, "fell") << r.message;
  EXPECT_GE(r.error_to_last_waypoint, 0.0);
  EXPECT_LT(r.error_to_last_waypoint, 0.05) << r.error_measure;  // the walk's goal tolerance
}

INSTANTIATE_TEST_SUITE_P(
    DeclaredPushes, WalkingPushRecoveryTest,
    ::testing::Values(
        // Sideways (to the right) early in the shift onto the left sole: it lifted and slid that
        // sole 3 cm, and the rebound, driven by a wound-up COM integral, rolled the robot over it.
        PushCase{"turn_right_push_in_shift", "walk_turn_90.json", 10, "5.036:29.66,-147.04,0:0.2"},
        // Forward, in the shift: the same rebound over the left sole.
        PushCase{"turn_forward_push_in_shift", "walk_turn_90.json", 3, "9.511:149.45,-12.84,0:0.2"},
        // Backward as the front foot lands: it lifted and slid 3 cm inwards, the COM was then
        // shifted 2 cm past that sole's centre and rolled over its outer edge in single support.
        PushCase{"walk_backward_push_at_landing", "walk_3m.json", 18, "8.267:-145.24,37.51,0:0.2"}),
    [](const ::testing::TestParamInfo<PushCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace hmp::sim
