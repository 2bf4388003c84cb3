// The support slip monitor: loaded soles that stay put read (nearly) zero, soles dragged over a
// slippery floor read how far they went, and every loaded period counts as one stance.

#include <gtest/gtest.h>

#include "sim/simulation.h"
#include "sim/support_slip.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

// The crawl keyframe on flat ground, its servos holding it (the keyframe's ctrl), for `seconds`;
// `push` (N, world x) on the torso all along.
SupportSlip OnAllFours(double friction, double push, double seconds,
                       const std::array<bool, kNumLimbs>& latched = {}) {
  Simulation sim = Simulation::FromFile(test::SourcePath("worlds/flat.xml"));
  sim.ResetToKeyframe("crawl");
  mjModel* m = sim.mutable_model();
  // Declared test set-up: every geom's sliding friction (MuJoCo takes the larger of a pair's).
  for (int g = 0; g < m->ngeom; ++g) m->geom_friction[3 * g] = friction;
  SupportSlipMonitor monitor(sim);
  double* wrench = sim.data()->xfrc_applied + 6 * sim.robot().root_body;
  const int steps = static_cast<int>(seconds / m->opt.timestep);
  for (int i = 0; i < steps; ++i) {
    wrench[0] = push;
    EXPECT_TRUE(sim.Step().ok());
    monitor.Sample(sim, planner::Representation::kCrawl, latched);
  }
  return monitor.result();
}

TEST(SupportSlip, SolesHoldingTheCrawlPostureStayPut) {
  const SupportSlip s = OnAllFours(/*friction=*/1.0, /*push=*/0.0, 2.0);
  for (int l = 0; l < kNumLimbs; ++l) {
    EXPECT_EQ(s.limbs[l].stances, 1) << kLimbNames[l];
    EXPECT_LT(s.limbs[l].distance, 0.005) << kLimbNames[l];
  }
  EXPECT_LT(s.max_distance, 0.005);
  EXPECT_EQ(s.max_by_mode[static_cast<int>(planner::Representation::kBiped)], 0.0);
}

// 300 N forward on a floor of friction 0.1 (the robot weighs about 1.5 kN): the whole robot
// slides about 1.1 m on its soles, each of which the monitor follows from where it took its
// load. The sliding soles chatter (their load drops to zero for a few milliseconds at a time):
// that does not end a stance.
TEST(SupportSlip, SolesDraggedOverASlipperyFloorAreMeasured) {
  const SupportSlip s = OnAllFours(/*friction=*/0.1, /*push=*/300.0, 1.5);
  for (int l = 0; l < kNumLimbs; ++l) {
    EXPECT_GT(s.limbs[l].distance, 0.5) << kLimbNames[l];
    EXPECT_LE(s.limbs[l].stances, 2) << kLimbNames[l];
    EXPECT_EQ(s.limbs[l].mode, planner::Representation::kCrawl);
  }
  EXPECT_GT(s.max_by_mode[static_cast<int>(planner::Representation::kCrawl)], 0.5);
  EXPECT_EQ(s.ToJson()["max"].get<double>(), s.max_distance);
  for (int l = 0; l < kNumLimbs; ++l) EXPECT_GE(s.limbs[l].total, s.limbs[l].distance);
}

// The total adds every stance's slide: the legs' stance is ended half-way by latching them for
// a moment (a latched limb is not measured), and the second stance slides from where the legs
// were then (the robot speeds up under the push: the second slides further). The largest is one
// stance's; the total is both.
TEST(SupportSlip, TheTotalAddsTheSlidesOfEveryStance) {
  Simulation sim = Simulation::FromFile(test::SourcePath("worlds/flat.xml"));
  sim.ResetToKeyframe("crawl");
  mjModel* m = sim.mutable_model();
  for (int g = 0; g < m->ngeom; ++g) m->geom_friction[3 * g] = 0.1;
  SupportSlipMonitor monitor(sim);
  double* wrench = sim.data()->xfrc_applied + 6 * sim.robot().root_body;
  std::array<double, 2> start_x{};
  for (int l = 0; l < 2; ++l) start_x[l] = sim.data()->site_xpos[3 * sim.robot().sole_site[l]];
  const int steps = static_cast<int>(1.5 / m->opt.timestep);
  for (int i = 0; i < steps; ++i) {
    wrench[0] = 300.0;
    EXPECT_TRUE(sim.Step().ok());
    const bool break_stance = i == steps / 2;
    monitor.Sample(sim, planner::Representation::kCrawl,
                   {break_stance, break_stance, false, false});
  }
  const SupportSlip& s = monitor.result();
  for (int l = 0; l < 2; ++l) {
    const double travelled = sim.data()->site_xpos[3 * sim.robot().sole_site[l]] - start_x[l];
    EXPECT_EQ(s.limbs[l].stances, 2) << kLimbNames[l];
    EXPECT_GT(s.limbs[l].total, s.limbs[l].distance + 0.1) << kLimbNames[l];  // both stances
    EXPECT_NEAR(s.limbs[l].total, travelled, 0.05) << kLimbNames[l];
  }
}

// Latched limbs are the latch's to report (a hooked foot pivots about its rung): not measured.
TEST(SupportSlip, LatchedLimbsAreNotMeasured) {
  const SupportSlip s = OnAllFours(/*friction=*/0.1, /*push=*/300.0, 1.0, {true, true, false, false});
  for (int l = 0; l < 2; ++l) {
    EXPECT_EQ(s.limbs[l].stances, 0) << kLimbNames[l];
    EXPECT_EQ(s.limbs[l].distance, 0.0) << kLimbNames[l];
  }
  EXPECT_GT(s.limbs[2].distance, 0.3);
}

}  // namespace
}  // namespace hmp::sim
