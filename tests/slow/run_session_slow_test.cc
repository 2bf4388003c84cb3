// `hmp run --interleave` where tracking has several segments to do (the crawl world: walk, kneel
// down, crawl, stand up, walk): the planner hands the path over piece by piece, the first before
// the plan is complete. Unpaced (the physics waits for the planner
// if it runs out of path), so the trajectory equals the sequential run's. About 25 s of wall time.

#include <gtest/gtest.h>

#include "sim/run_session.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

RunOptions CrawlRun(bool interleave) {
  RunOptions o;
  o.world = test::SourcePath("worlds/crawl.xml");
  o.source_dir = test::SourcePath("");
  o.query.goal_name = "goal_exit";
  o.planner.max_expansions = 400000;
  o.planner.time_limit = 1e9;
  o.interleave = interleave;
  o.pace = 0.0;
  return o;
}

TEST(RunSessionSlow, InterleavedCrawlStartsBeforeThePlanIsCompleteAndMatchesSequential) {
  const RunResult inter = RunPlanAndExecute(CrawlRun(true));
  ASSERT_TRUE(inter.execution.has_value()) << inter.reason << ": " << inter.message;
  EXPECT_TRUE(inter.success) << inter.reason << ": " << inter.message;
  // One handover per tracked phase-1 segment (lookahead 0), the first before tracking ended.
  // How many of them reach the physics as separate pieces depends on the threads' timing (it
  // failed once with 0 right after a sanitizer build: the planner thread handed every piece over
  // before the physics thread took the first), so it is not asserted here; a scripted feed checks
  // Append deterministically
  // (RunSession.SegmentRefusedWhileStandingIsReplannedFromTheMeasuredStance).
  ASSERT_GE(inter.handover_times.size(), 3u);
  EXPECT_LT(inter.handover_times.front(), inter.handover_times.back());
  const RunResult seq = RunPlanAndExecute(CrawlRun(false));
  ASSERT_TRUE(seq.execution.has_value());
  EXPECT_TRUE(seq.success) << seq.reason << ": " << seq.message;
  EXPECT_EQ(inter.execution->trajectory_hash, seq.execution->trajectory_hash);
}

}  // namespace
}  // namespace hmp::sim
