// End to end: both planner phases (phase 1, then tracking into full-body motion where the
// controllers need it), then execution in physics, judged from the physics state. From (0, 0,
// heading 0) in the repository's worlds whose paths track today: the stairs (full-body stair
// steps) and the crawl passage (kneel down, crawl under the ceiling, stand up). Perturbed starts
// run with a seed. Bounded by planner expansions and simulated time.

#include <gtest/gtest.h>

#include <optional>
#include <ostream>
#include <string>

#include "planner/adaptive/adaptive_planner.h"
#include "sim/execute_run.h"
#include "sim/plan_query.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

struct Scenario {
  std::string world, goal;
  std::vector<std::string> modes;  // of the tracked path
  std::optional<std::uint64_t> seed;
};
std::ostream& operator<<(std::ostream& out, const Scenario& s) {
  return out << s.world << " -> " << s.goal << (s.seed ? " seed " + std::to_string(*s.seed) : "");
}

class PlanAndExecute : public ::testing::TestWithParam<Scenario> {};

TEST_P(PlanAndExecute, TrackedPathExecutesWithoutTouchingAnything) {
  const Scenario& s = GetParam();
  const std::string world_file = "worlds/" + s.world + ".xml";
  const PlanningWorld world = LoadPlanningWorld(test::SourcePath(world_file), test::SourcePath(""));
  planner::PlanQuery query;
  query.goal_name = s.goal;
  planner::PlannerOptions options;
  options.phase = planner::PlanPhase::kFull;
  options.max_expansions = 400000;
  options.time_limit = 1e9;  // bounded by expansions
  const planner::PlanResult plan = planner::Plan(world.world, world.robot.get(), query, options);
  ASSERT_TRUE(plan.ok()) << planner::ToString(plan.status) << ": " << plan.message;
  ASSERT_TRUE(plan.path.AllExecutable());
  EXPECT_EQ(plan.modes, s.modes);

  ExecuteOptions o;
  o.world = test::SourcePath(world_file);
  o.path = plan.path;
  o.path->metadata.world_file = world_file;
  o.source_dir = test::SourcePath("");
  o.seed = s.seed;
  const ExecuteResult r = RunExecute(o);
  EXPECT_FALSE(r.rejected) << r.reason << ": " << r.message;
  EXPECT_TRUE(r.success) << r.reason << ": " << r.message << " (t=" << r.sim_time << " s)";
  EXPECT_FALSE(r.fallen) << r.fall_reason;
  // Nothing but the soles and hooks touched the world: the closest approach of every other body.
  EXPECT_GT(r.clearance_body.distance, 0.0)
      << r.clearance_body.robot_body << " touched " << r.clearance_body.world_geom;
  ::testing::Test::RecordProperty("sim_time_s", std::to_string(r.sim_time));
}

const std::vector<std::string> kStairs = {"biped", "fullbody", "biped"};
const std::vector<std::string> kCrawl = {"biped", "fullbody", "crawl", "fullbody", "biped"};

INSTANTIATE_TEST_SUITE_P(Worlds, PlanAndExecute,
                         ::testing::Values(Scenario{"stairs", "goal_landing", kStairs, std::nullopt},
                                           Scenario{"stairs", "goal_landing", kStairs, 7u},
                                           Scenario{"crawl", "goal_exit", kCrawl, std::nullopt}),
                         [](const ::testing::TestParamInfo<Scenario>& info) {
                           return info.param.world + (info.param.seed ? "_seed" : "");
                         });

}  // namespace
}  // namespace hmp::sim
