// Determinism (issue 12 item 8): the same world, path and seed give a bit-identical trajectory
// (trajectory_hash: qpos at every control tick), run after run and on concurrent worker threads;
// and a resumed bench runs only the runs its records lack (item 9). The CLI side (two processes,
// --jobs 1 vs 2, a killed batch resumed) is tests/cli/determinism_resume_test.sh.

#include <gtest/gtest.h>

#include <thread>

#include "planner/path/path_json.h"
#include "sim/execute_run.h"
#include "sim/trajectory_hash.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

TEST(TrajectoryHashTest, SeesEveryBit) {
  const double a[2] = {0.0, 1.0};
  const double b[2] = {-0.0, 1.0};  // equal as numbers, not as bits
  const double c[2] = {1.0, 0.0};
  TrajectoryHash ha, hb, hc, ha2;
  ha.Add(a, 2);
  hb.Add(b, 2);
  hc.Add(c, 2);
  ha2.Add(a, 2);
  EXPECT_EQ(ha.value(), ha2.value());
  EXPECT_NE(ha.value(), hb.value());
  EXPECT_NE(ha.value(), hc.value());
  EXPECT_EQ(ha.samples(), 1);
  EXPECT_EQ(ha.Hex().size(), 16u);
  // Two samples are not one sample of their concatenation's reordering.
  TrajectoryHash ab, ba;
  ab.Add(a, 2);
  ab.Add(c, 2);
  ba.Add(c, 2);
  ba.Add(a, 2);
  EXPECT_NE(ab.value(), ba.value());
}

const char kFixture[] = "walk_turn_90";  // the shortest fixture: 30 s simulated

ExecuteOptions Options(std::uint64_t seed) {
  ExecuteOptions o;
  o.path_file = test::SourcePath(std::string("tests/data/paths/") + kFixture + ".json");
  o.world = test::SourcePath(planner::LoadPathFile(o.path_file).metadata.world_file);
  o.source_dir = test::SourcePath("");
  o.seed = seed;
  return o;
}

TEST(DeterminismTest, SameSeedSameTrajectoryAgainAndOnConcurrentThreads) {
  const ExecuteResult first = RunExecute(Options(1));
  ASSERT_TRUE(first.success) << first.reason << " " << first.message;
  EXPECT_EQ(first.trajectory_hash.size(), 16u);
  EXPECT_GT(first.trajectory_ticks, 1000);
  // Two runs at once, as bench-controllers --jobs 2 does (one Simulation each).
  ExecuteResult a, b;
  std::thread ta([&] { a = RunExecute(Options(1)); });
  std::thread tb([&] { b = RunExecute(Options(1)); });
  ta.join();
  tb.join();
  EXPECT_EQ(a.trajectory_hash, first.trajectory_hash);
  EXPECT_EQ(b.trajectory_hash, first.trajectory_hash);
  EXPECT_EQ(a.trajectory_ticks, first.trajectory_ticks);
  EXPECT_EQ(a.final_torso_position, first.final_torso_position);  // bit-equal, not near
  EXPECT_EQ(a.sim_time, first.sim_time);
}

TEST(DeterminismTest, ResumedBenchRunsOnlyTheMissingRuns) {
  BenchOptions options;
  options.fixtures = {test::SourcePath(std::string("tests/data/paths/") + kFixture + ".json")};
  options.seeds = 2;
  options.jobs = 2;
  options.source_dir = test::SourcePath("");
  // Seed 1 is "already done": a record of it as an earlier (killed) batch wrote it.
  const ExecuteResult seed1 = RunExecute(Options(1));
  options.done = {BenchRecord(kFixture, "worlds/flat.xml", seed1)};
  std::vector<nlohmann::json> written;
  options.on_record = [&](const nlohmann::json& r) { written.push_back(r); };
  const std::vector<BenchFixtureResult> results = RunBenchControllers(options);
  ASSERT_EQ(written.size(), 1u);
  EXPECT_EQ(written[0]["fixture"], kFixture);
  EXPECT_EQ(written[0]["seed"], 2);
  EXPECT_NE(written[0]["trajectory_hash"], seed1.trajectory_hash);  // another seed, another run
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].runs, 2);
  EXPECT_EQ(results[0].successes, 2);

  // Records that are not runs of this batch, or a run twice, are refused before anything runs.
  written.clear();
  BenchOptions other = options;
  other.seeds = 1;
  other.done = {nlohmann::json{{"fixture", kFixture}, {"seed", 2}}};
  EXPECT_THROW(RunBenchControllers(other), InputError);
  other.done = {options.done[0], options.done[0]};
  EXPECT_THROW(RunBenchControllers(other), InputError);
  EXPECT_TRUE(written.empty());
}

}  // namespace
}  // namespace hmp::sim
