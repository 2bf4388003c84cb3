// The standing posture controller keeps the robot up, judged from the physics state.

#include <gtest/gtest.h>

#include "sim/fall_detector.h"
#include "sim/sim_run.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

SimRunResult Stand(const std::string& world, const std::string& key, double seconds) {
  SimRunOptions options;
  options.world = test::SourcePath(world);
  options.keyframe = key;
  options.duration = seconds;
  return RunSim(options);
}

TEST(Standing, StaysUpForTenSecondsOnFlatGround) {
  const SimRunResult r = Stand("worlds/flat.xml", "stand", 10.0);
  EXPECT_FALSE(r.diverged) << r.divergence;
  EXPECT_FALSE(r.fallen) << r.fall_reason << " at " << r.fall_time;
  EXPECT_NEAR(r.sim_time, 10.0, 1e-6);
  EXPECT_GT(r.torso_height_min, 0.85);  // the torso frame starts at 0.93 m
  EXPECT_LT(r.torso_tilt_max, 0.1);
}

TEST(Standing, StaysUpInTheFacility) {
  const SimRunResult r = Stand("worlds/facility.xml", "stand", 10.0);
  EXPECT_FALSE(r.fallen) << r.fall_reason;
  EXPECT_FALSE(r.diverged) << r.divergence;
}

TEST(Standing, HoldsTheCrawlPostureOnAllFours) {
  const SimRunResult r = Stand("worlds/flat.xml", "crawl", 5.0);
  EXPECT_FALSE(r.fallen) << r.fall_reason;
  EXPECT_GT(r.torso_height_min, 0.55);
}

TEST(FallDetection, AnUnactuatedRobotFallsAndIsCaught) {
  // No controller and no servo strength: the robot must collapse, and the detector must say so.
  Simulation sim = Simulation::FromFile(test::SourcePath("worlds/flat.xml"));
  sim.ResetToKeyframe("stand");
  const FallCriteria criteria = FallCriteriaForKeyframe(sim);
  mjModel* m = sim.mutable_model();
  for (int a = 0; a < m->nu; ++a) {  // a declared test set-up: servos switched off
    m->actuator_gainprm[a * mjNGAIN] = 0;
    m->actuator_biasprm[a * mjNBIAS + 1] = 0;
  }
  FallReport fall;
  for (int i = 0; i < 2500 && !fall.fallen; ++i) {
    ASSERT_TRUE(sim.Step().ok());
    fall = CheckFall(sim, criteria);
  }
  EXPECT_TRUE(fall.fallen);
}

}  // namespace
}  // namespace hmp::sim
