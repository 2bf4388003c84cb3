// Interleaved planning (planner/interleave): the handover between planner and executor, the
// slicing of a growing path into pieces, and the planner thread on a small hand-built world
// (walk, kneel, crawl under a ceiling, stand up, walk): what it hands over, merged, is exactly the
// path that planning and tracking in one call give. No MuJoCo.

#include "planner/interleave/interleave.h"

#include <gtest/gtest.h>

#include <string>

#include "planner/kinematics/robot_model.h"
#include "tests/unit/planner_test_worlds.h"

namespace hmp::planner {
namespace {

FootstepWaypoint Step(double x) {
  FootstepWaypoint w;
  w.left = {x, 0.11, 0.0, 0.0};
  w.right = {x, -0.11, 0.0, 0.0};
  return w;
}

TEST(PiecesSince, HandsOverOnlyWhatIsNewIncludingAGrownLastSegment) {
  HybridPath path;
  path.AppendWaypoints(std::vector<FootstepWaypoint>{Step(0), Step(0.1), Step(0.2)}, true);
  std::size_t segment = 0, waypoints = 0;
  std::vector<Segment> first = PiecesSince(path, &segment, &waypoints);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].size(), 3u);
  EXPECT_TRUE(PiecesSince(path, &segment, &waypoints).empty());
  // The last segment grows (AppendSegment merges), then a crawl segment follows.
  path.AppendWaypoints(std::vector<FootstepWaypoint>{Step(0.3), Step(0.4)}, true);
  path.AppendWaypoints(std::vector<CrawlPose>{CrawlPose{1, 0, 0.5, 0}}, true);
  std::vector<Segment> next = PiecesSince(path, &segment, &waypoints);
  ASSERT_EQ(next.size(), 2u);
  ASSERT_EQ(next[0].representation(), Representation::kBiped);
  EXPECT_EQ(next[0].As<FootstepWaypoint>().front(), Step(0.3));
  EXPECT_EQ(next[0].size(), 2u);
  EXPECT_EQ(next[1].representation(), Representation::kCrawl);
  EXPECT_TRUE(next[1].executable);
}

TEST(PathHandover, GivesInOrderAndFinishesOnce) {
  PathHandover h;
  EXPECT_FALSE(h.Wait(0.01));  // nothing yet: times out
  PathMetadata m;
  m.goal_name = "g";
  h.Give({Segment(std::vector<FootstepWaypoint>{Step(0)}, true)}, m);
  h.Give({Segment(std::vector<FootstepWaypoint>{Step(0.1)}, true)});
  EXPECT_TRUE(h.Wait(0.01));
  PathHandover::Delivery d = h.Take();
  ASSERT_EQ(d.pieces.size(), 2u);
  ASSERT_TRUE(d.metadata.has_value());
  EXPECT_EQ(d.metadata->goal_name, "g");
  EXPECT_TRUE(h.Take().pieces.empty());
  EXPECT_FALSE(h.finished());
  h.Finish(PlanStatus::kSuccess, "done");
  h.Finish(PlanStatus::kTimeLimit, "late");  // the first end stands
  EXPECT_TRUE(h.finished());
  EXPECT_EQ(h.status(), PlanStatus::kSuccess);
  EXPECT_TRUE(h.Wait(0.01));
}

using testing::Robot;

PlanQuery PassageQuery() {
  PlanQuery q;
  q.x = -1.5;
  q.y = 0.0;
  q.goal_position = Eigen::Vector3d(4.0, 0.0, 0.0);
  return q;
}

TEST(InterleavedPlanner, HandsOverPiecesThatMergeIntoTheOneCallPath) {
  const WorldModel world = testing::CeilingPassageWorld(testing::Frame2{0.0, 0.0, 0.0});
  const AdaptivePlanner planner(world, &Robot());
  PlannerOptions options;
  options.phase = PlanPhase::kFull;
  options.time_limit = 60.0;
  const PlanResult whole = planner.Plan(PassageQuery(), options);
  ASSERT_TRUE(whole.ok()) << whole.message;

  InterleaveOptions o;
  o.planner = options;
  InterleavedPlanner interleaved(planner, Robot(), world, o);
  interleaved.Start(PassageQuery());
  HybridPath merged;
  int deliveries = 0;
  while (true) {
    const bool finished = interleaved.handover().finished();
    PathHandover::Delivery d = interleaved.handover().Take();
    if (!d.pieces.empty()) ++deliveries;
    for (Segment& s : d.pieces) merged.AppendSegment(std::move(s));
    if (finished) break;
    interleaved.handover().Wait(0.1);
  }
  interleaved.Join();
  const InterleaveStats& st = interleaved.stats();
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(merged.segments, whole.path.segments);
  EXPECT_EQ(st.path.segments, whole.path.segments);
  // One handover per tracked phase-1 segment (lookahead 0): more than one, in time order.
  EXPECT_EQ(static_cast<int>(st.handover_times.size()), st.tracked_segments);
  EXPECT_GT(deliveries, 1);
  EXPECT_GE(st.handover_times.front(), st.phase1_time);
  interleaved.Join();  // idempotent
}

TEST(InterleavedPlanner, JoinStopsAPlanAtOnceAndFinishesTheHandover) {
  const WorldModel world = testing::CeilingPassageWorld(testing::Frame2{0.0, 0.0, 0.0});
  const AdaptivePlanner planner(world, &Robot());
  InterleaveOptions o;
  o.planner.time_limit = 60.0;
  InterleavedPlanner interleaved(planner, Robot(), world, o);
  interleaved.Start(PassageQuery());
  interleaved.Join();
  EXPECT_TRUE(interleaved.handover().finished());
}

}  // namespace
}  // namespace hmp::planner
