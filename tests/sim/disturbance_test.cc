// Declared disturbances (sim/disturbance.h): perturbation classes are parsed strictly, drawn from
// the seed (same seed, same perturbation; another class leaves the others' draws alone), applied
// by the harness and declared in every result.

#include "sim/disturbance.h"

#include <gtest/gtest.h>

#include "planner/path/path_json.h"
#include "sim/execute_run.h"
#include "sim/sim_robot_interface.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

TEST(DisturbanceTest, PerturbClassesAreParsedStrictly) {
  EXPECT_EQ(ParsePerturbClasses("push100, pose,mass"),
            (std::vector<std::string>{"pose", "mass", "push100"}));
  EXPECT_TRUE(ParsePerturbClasses("none").empty());
  EXPECT_EQ(ParsePerturbClasses("pose,friction,gain"), DefaultPerturbClasses());
  EXPECT_THROW(ParsePerturbClasses("pose,wind"), InputError);
  EXPECT_THROW(ParsePerturbClasses("push50,push100"), InputError);
  EXPECT_THROW(ParsePerturbClasses("latency1,latency2"), InputError);
  EXPECT_EQ(PushForceOf({"push150"}), 150.0);
  EXPECT_EQ(LatencyTicksOf({"pose", "latency2"}), 2);
  EXPECT_EQ(LatencyTicksOf({"pose"}), 0);
}

TEST(DisturbanceTest, PushesAreSeededHorizontalAndCoverTheRun) {
  const std::vector<Push> a = DrawPushes(7, 100.0, 120.0);
  const std::vector<Push> b = DrawPushes(7, 100.0, 120.0);
  const std::vector<Push> c = DrawPushes(8, 100.0, 120.0);
  ASSERT_GE(a.size(), 8u);  // every 5-15 s over 120 s
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].time, b[i].time);
    EXPECT_EQ(a[i].force, b[i].force);
    EXPECT_NEAR(a[i].force.norm(), 100.0, 1e-9);
    EXPECT_EQ(a[i].force.z(), 0.0);
    EXPECT_DOUBLE_EQ(a[i].duration, 0.2);
    EXPECT_LT(a[i].time, 120.0);
  }
  EXPECT_GE(a.front().time, 2.0);
  EXPECT_LT(a.front().time, 12.0);
  EXPECT_NE(a.front().time, c.front().time);
}

TEST(DisturbanceTest, MassScalesAreSeededWithinTenPercent) {
  const std::vector<double> a = DrawMassScales(3, 40), b = DrawMassScales(3, 40);
  EXPECT_EQ(a, b);
  double lo = 2, hi = 0;
  for (double s : a) {
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  EXPECT_GE(lo, 0.9);
  EXPECT_LE(hi, 1.1);
  EXPECT_GT(hi - lo, 0.05);  // not all the same
}

TEST(DisturbanceTest, CommandLatencyDelaysTheServoTargetsByWholeTicks) {
  Simulation sim = Simulation::FromFile(test::SourcePath("worlds/flat.xml"));
  sim.ResetToKeyframe("stand");
  SimRobotInterface robot(&sim, 0.002);
  robot.SetCommandLatency(2);
  const int a = sim.robot().actuator[3];  // left knee
  const double before = sim.data()->ctrl[a];
  controllers::JointVector q = robot.State().q;
  q[3] = before + 0.1;
  robot.CommandJointPositions(q);  // tick 0
  EXPECT_EQ(sim.data()->ctrl[a], before);
  ASSERT_TRUE(sim.Step(robot.StepsPerTick()).ok());
  robot.Refresh();  // tick 1: still the old target
  EXPECT_EQ(sim.data()->ctrl[a], before);
  robot.CommandJointPositions(q);
  ASSERT_TRUE(sim.Step(robot.StepsPerTick()).ok());
  robot.Refresh();  // tick 2: tick 0's command drives the servo
  EXPECT_DOUBLE_EQ(sim.data()->ctrl[a], before + 0.1);
}

ExecuteOptions Walk(const std::vector<std::string>& perturb) {
  ExecuteOptions o;
  o.path_file = test::SourcePath("tests/data/paths/walk_turn_90.json");
  o.world = test::SourcePath("worlds/flat.xml");
  o.source_dir = test::SourcePath("");
  o.seed = 5;
  o.perturb = perturb;
  o.max_sim_time = 12.5;  // bounded (the first push comes before 12 s): not the walk itself
  o.clearance_period = 0;
  return o;
}

TEST(DisturbanceTest, ClassesAreDeclaredAppliedAndDeterministic) {
  const ExecuteResult mass = RunExecute(Walk({"mass", "latency1", "push150"}));
  const ExecuteResult again = RunExecute(Walk({"mass", "latency1", "push150"}));
  EXPECT_EQ(mass.trajectory_hash, again.trajectory_hash);
  const nlohmann::json p = mass.ToJson()["perturbation"];
  EXPECT_EQ(p["classes"], (nlohmann::json{"mass", "latency1", "push150"}));
  EXPECT_EQ(p["latency_ticks"], 1);
  EXPECT_EQ(p["push_force"], 150.0);
  EXPECT_GE(p["mass_scale_min"].get<double>(), 0.9);
  EXPECT_LE(p["mass_scale_max"].get<double>(), 1.1);
  EXPECT_LT(p["mass_scale_min"].get<double>(), p["mass_scale_max"].get<double>());
  EXPECT_EQ(p["dx"], 0.0);  // pose not named: nominal
  EXPECT_EQ(p["friction_scale"], 1.0);
  EXPECT_FALSE(mass.pushes.empty());
  // The default classes are the seeded run as it always was; a class changes the trajectory.
  const ExecuteResult base = RunExecute(Walk(DefaultPerturbClasses()));
  EXPECT_NE(base.trajectory_hash, mass.trajectory_hash);
  EXPECT_NE(base.ToJson()["perturbation"]["dx"], 0.0);
  const ExecuteResult latency = RunExecute(Walk({"latency2"}));
  const ExecuteResult none = RunExecute(Walk({}));
  EXPECT_NE(latency.trajectory_hash, none.trajectory_hash);
}

}  // namespace
}  // namespace hmp::sim
