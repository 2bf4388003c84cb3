#include "controllers/meta_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace hmp::controllers {
namespace {

using planner::CrawlPose;
using planner::FootstepWaypoint;
using planner::FullBodyWaypoint;
using planner::HybridPath;
using planner::LadderGrasp;
using planner::Representation;
using planner::Segment;

// Counts commands so a test can tell whether anything moved.
class FakeRobot : public RobotInterface {
 public:
  const RobotState& State() const override { return state; }
  const JointLimits& Limits() const override { return limits; }
  double ControlPeriod() const override { return 0.01; }
  void CommandJointPositions(const JointVector& q) override {
    ++commands;
    last = q;
  }
  LatchResult RequestLatch(Limb) override { return LatchResult::kTooFar; }
  void RequestRelease(Limb) override {}
  void Advance() { state.time += ControlPeriod(); }

  RobotState state;
  JointLimits limits;
  JointVector last = JointVector::Zero();
  int commands = 0;
};

// Succeeds after `ticks_needed` ticks per waypoint (or fails at tick `fail_at`), logging events.
class FakeController : public SegmentController {
 public:
  FakeController(std::string name, Representation r, std::vector<std::string>* log)
      : name_(std::move(name)), representation_(r), log_(log) {}
  const char* Name() const override { return name_.c_str(); }
  Representation Handles() const override { return representation_; }
  ControllerResult Accept(const Segment& segment, const RobotState&) override {
    log_->push_back(name_ + ":accept:" + std::to_string(segment.size()));
    if (refuse) return ControllerResult::Failed(reason::kWaypointUnreachable, "too far");
    remaining_waypoints_ = static_cast<int>(segment.size());
    ticks_ = 0;
    return ControllerResult::Running();
  }
  ControllerResult Append(const Segment& more) override {
    log_->push_back(name_ + ":append:" + std::to_string(more.size()));
    remaining_waypoints_ += static_cast<int>(more.size());
    return ControllerResult::Running();
  }
  ControllerResult Tick(RobotInterface& robot) override {
    robot.CommandJointPositions(JointVector::Constant(static_cast<double>(representation_)));
    ++ticks_;
    ++total_ticks;
    if (fail_at > 0 && ticks_ >= fail_at) {
      log_->push_back(name_ + ":fail");
      return ControllerResult::Failed(reason::kFell, "fell over");
    }
    if (ticks_ % ticks_needed == 0) --remaining_waypoints_;
    if (remaining_waypoints_ <= 0) {
      log_->push_back(name_ + ":done");
      return ControllerResult::Succeeded();
    }
    return ControllerResult::Running();
  }

  void SetLastSegment(bool last) override { told_last.push_back(last); }

  int ticks_needed = 2;
  int fail_at = 0;
  bool refuse = false;
  int total_ticks = 0;
  std::vector<bool> told_last;  // every SetLastSegment, in order

 private:
  std::string name_;
  Representation representation_;
  std::vector<std::string>* log_;
  int remaining_waypoints_ = 0;
  int ticks_ = 0;
};

struct Fixture {
  Fixture() {
    walk = std::make_shared<FakeController>("walk", Representation::kBiped, &log);
    crawl = std::make_shared<FakeController>("crawl", Representation::kCrawl, &log);
    ladder = std::make_shared<FakeController>("ladder", Representation::kLadder, &log);
    joints = std::make_shared<FakeController>("joints", Representation::kFullBody, &log);
    for (auto c : {walk, crawl, ladder, joints}) meta.Register(c);
  }
  // Ticks until the meta-controller stops (bounded).
  ControllerResult Run(int max_ticks = 1000) {
    ControllerResult r;
    for (int i = 0; i < max_ticks; ++i) {
      r = meta.Tick(robot);
      robot.Advance();
      if (r.status != ControllerStatus::kRunning) break;
    }
    return r;
  }
  std::vector<std::string> log;
  std::shared_ptr<FakeController> walk, crawl, ladder, joints;
  MetaController meta;
  FakeRobot robot;
};

Segment Crawl(int n) { return Segment(std::vector<CrawlPose>(n), true); }
Segment Fullbody(int n) { return Segment(std::vector<FullBodyWaypoint>(n), true); }
Segment Walk(int n) { return Segment(std::vector<FootstepWaypoint>(n), true); }
Segment Ladder(int n) { return Segment(std::vector<LadderGrasp>(n), true); }

HybridPath PathOf(std::vector<Segment> segments) {
  HybridPath p;
  p.segments = std::move(segments);
  return p;
}

TEST(MetaControllerTest, DispatchesSegmentsInOrderToTheirControllers) {
  Fixture f;
  ASSERT_EQ(f.meta.Start(PathOf({Walk(2), Fullbody(1), Crawl(3), Fullbody(2), Ladder(1)})).status,
            ControllerStatus::kRunning);
  const ControllerResult r = f.Run();
  EXPECT_EQ(r.status, ControllerStatus::kSucceeded);
  EXPECT_EQ(f.meta.status(), MetaStatus::kSucceeded);
  const std::vector<std::string> expected = {
      "walk:accept:2", "walk:done",       "joints:accept:1", "joints:done",     "crawl:accept:3",
      "crawl:done",    "joints:accept:2", "joints:done",     "ladder:accept:1", "ladder:done"};
  EXPECT_EQ(f.log, expected);
  ASSERT_EQ(f.meta.reports().size(), 5u);
  const std::vector<std::string> modes = {"biped", "fullbody", "crawl", "fullbody", "ladder"};
  for (int i = 0; i < 5; ++i) {
    const SegmentReport& s = f.meta.reports()[i];
    EXPECT_EQ(s.index, i);
    EXPECT_EQ(s.representation, modes[i]);
    EXPECT_EQ(s.status, ControllerStatus::kSucceeded);
    EXPECT_LE(s.start_time, s.end_time);
    if (i > 0) {
      EXPECT_GE(s.start_time, f.meta.reports()[i - 1].end_time);
    }
  }
  EXPECT_EQ(f.meta.reports()[0].controller, "walk");
}

TEST(MetaControllerTest, AdjacentSegmentsOfOneTypeMerge) {
  Fixture f;
  f.meta.Start(PathOf({Crawl(2), Crawl(3)}));
  EXPECT_EQ(f.meta.queued_segments(), 1);
  EXPECT_EQ(f.Run().status, ControllerStatus::kSucceeded);
  EXPECT_EQ(f.log.front(), "crawl:accept:5");
}

TEST(MetaControllerTest, StopsAtTheFirstFailureAndReportsIt) {
  Fixture f;
  f.crawl->fail_at = 3;
  f.meta.Start(PathOf({Fullbody(1), Crawl(4), Fullbody(1)}));
  const ControllerResult r = f.Run();
  EXPECT_EQ(r.status, ControllerStatus::kFailed);
  EXPECT_EQ(r.reason, reason::kFell);
  EXPECT_NE(r.message.find("segment 1 (crawl, crawl) failed"), std::string::npos) << r.message;
  EXPECT_EQ(f.meta.status(), MetaStatus::kFailed);
  ASSERT_EQ(f.meta.reports().size(), 2u);
  EXPECT_EQ(f.meta.reports()[1].status, ControllerStatus::kFailed);
  EXPECT_EQ(f.meta.reports()[1].reason, reason::kFell);
  // The last full-body segment never ran, and later ticks keep reporting the failure.
  EXPECT_EQ(f.log.back(), "crawl:fail");
  const int ticks = f.joints->total_ticks;
  EXPECT_EQ(f.meta.Tick(f.robot).reason, reason::kFell);
  EXPECT_EQ(f.joints->total_ticks, ticks);
  EXPECT_EQ(f.meta.Append(Fullbody(1)).status, ControllerStatus::kFailed);
}

TEST(MetaControllerTest, ControllerRefusalStopsTheRun) {
  Fixture f;
  f.ladder->refuse = true;
  f.meta.Start(PathOf({Fullbody(1), Ladder(2)}));
  const ControllerResult r = f.Run();
  EXPECT_EQ(r.status, ControllerStatus::kFailed);
  EXPECT_EQ(r.reason, reason::kWaypointUnreachable);
  EXPECT_NE(r.message.find("refused"), std::string::npos);
  EXPECT_EQ(f.ladder->total_ticks, 0);
}

TEST(MetaControllerTest, AppendedWaypointsAreExecuted) {
  Fixture f;
  f.meta.Start(PathOf({Crawl(2)}));
  f.meta.Tick(f.robot);  // crawl running
  f.robot.Advance();
  ASSERT_EQ(f.meta.Append(Crawl(2)).status, ControllerStatus::kRunning);  // joins the running one
  ASSERT_EQ(f.meta.Append(Fullbody(1)).status, ControllerStatus::kRunning);
  ASSERT_EQ(f.meta.Append(Fullbody(2)).status, ControllerStatus::kRunning);  // merges in the queue
  EXPECT_EQ(f.Run().status, ControllerStatus::kSucceeded);
  const std::vector<std::string> expected = {"crawl:accept:2", "crawl:append:2", "crawl:done",
                                             "joints:accept:3", "joints:done"};
  EXPECT_EQ(f.log, expected);
  EXPECT_EQ(f.meta.reports()[0].waypoints, 4);
  // Appending after the queue ran out resumes the run.
  ASSERT_EQ(f.meta.Append(Ladder(1)).status, ControllerStatus::kRunning);
  EXPECT_EQ(f.meta.status(), MetaStatus::kRunning);
  EXPECT_EQ(f.Run().status, ControllerStatus::kSucceeded);
  EXPECT_EQ(f.log.back(), "ladder:done");
  EXPECT_EQ(f.meta.reports().size(), 3u);
}

// The running controller hears whether anything follows its segment: the path's last segment
// is, unless an interleaved planner may still append, and an append makes it not the last.
TEST(MetaControllerTest, TellsTheRunningControllerWhetherItsSegmentIsTheLast) {
  Fixture f;
  f.meta.Start(PathOf({Walk(1), Fullbody(1)}));
  f.meta.Tick(f.robot);
  EXPECT_EQ(f.walk->told_last, std::vector<bool>{false});  // the full-body segment follows
  EXPECT_EQ(f.Run().status, ControllerStatus::kSucceeded);
  EXPECT_EQ(f.joints->told_last, std::vector<bool>{true});

  Fixture g;  // interleaved: more may come, then it does, then the planner is done
  g.meta.SetMoreComing(true);
  g.meta.Start(PathOf({Crawl(3)}));
  g.meta.Tick(g.robot);
  EXPECT_EQ(g.crawl->told_last, std::vector<bool>{false});
  g.meta.SetMoreComing(false);
  EXPECT_EQ(g.crawl->told_last, (std::vector<bool>{false, true}));
  ASSERT_EQ(g.meta.Append(Fullbody(1)).status, ControllerStatus::kRunning);
  EXPECT_EQ(g.crawl->told_last, (std::vector<bool>{false, true, false}));
  EXPECT_EQ(g.Run().status, ControllerStatus::kSucceeded);
  EXPECT_EQ(g.joints->told_last, std::vector<bool>{true});
}

TEST(MetaControllerTest, HoldKeepsTickingTheLastControllerAfterThePathSucceeded) {
  Fixture f;
  f.meta.Hold(f.robot);  // nothing started: nothing to hold with
  EXPECT_EQ(f.robot.commands, 0);
  f.meta.Start(PathOf({Walk(1), Crawl(1)}));
  ASSERT_EQ(f.Run().status, ControllerStatus::kSucceeded);
  const int walk_ticks = f.walk->total_ticks, crawl_ticks = f.crawl->total_ticks;
  const int commands = f.robot.commands;
  for (int i = 0; i < 5; ++i) f.meta.Hold(f.robot);
  // The crawl controller (the last segment's) keeps commanding; the walk's is done with.
  EXPECT_EQ(f.crawl->total_ticks, crawl_ticks + 5);
  EXPECT_EQ(f.walk->total_ticks, walk_ticks);
  EXPECT_EQ(f.robot.commands, commands + 5);
  EXPECT_EQ(f.meta.status(), MetaStatus::kSucceeded);

  Fixture g;  // a failed run holds nothing: the judge has already stopped it
  g.crawl->fail_at = 1;
  g.meta.Start(PathOf({Crawl(2)}));
  ASSERT_EQ(g.Run().status, ControllerStatus::kFailed);
  const int failed_ticks = g.crawl->total_ticks;
  g.meta.Hold(g.robot);
  EXPECT_EQ(g.crawl->total_ticks, failed_ticks);
}

TEST(MetaControllerTest, EmptyPathIsRejectedBeforeAnythingMoves) {
  Fixture f;
  const ControllerResult r = f.meta.Start(HybridPath{});
  EXPECT_EQ(r.status, ControllerStatus::kFailed);
  EXPECT_NE(r.message.find("empty path"), std::string::npos);
  EXPECT_EQ(f.Run().status, ControllerStatus::kFailed);
  EXPECT_EQ(f.robot.commands, 0);
  EXPECT_TRUE(f.log.empty());
}

TEST(MetaControllerTest, UnhandledNonExecutableOrInvalidSegmentsAreRejectedBeforeAnythingMoves) {
  {
    Fixture f;
    MetaController only_joints;
    only_joints.Register(f.joints);
    const ControllerResult r = only_joints.Start(PathOf({Fullbody(1), Ladder(1)}));
    EXPECT_EQ(r.status, ControllerStatus::kFailed);
    EXPECT_NE(r.message.find("segments[1]: no controller registered for ladder"), std::string::npos)
        << r.message;
    EXPECT_EQ(only_joints.Tick(f.robot).status, ControllerStatus::kFailed);
    EXPECT_EQ(f.robot.commands, 0);
  }
  {
    Fixture f;
    HybridPath p = PathOf({Fullbody(1), Walk(2)});
    p.segments[1].executable = false;
    const ControllerResult r = f.meta.Start(p);
    EXPECT_EQ(r.status, ControllerStatus::kFailed);
    EXPECT_NE(r.message.find("not executable"), std::string::npos) << r.message;
    f.Run();
    EXPECT_EQ(f.robot.commands, 0);
  }
  {
    Fixture f;
    HybridPath p = PathOf({Crawl(1), Fullbody(2)});
    p.segments[1].As<FullBodyWaypoint>()[1].joints[3] = std::nan("");
    const ControllerResult r = f.meta.Start(p);
    EXPECT_EQ(r.status, ControllerStatus::kFailed);
    EXPECT_NE(r.message.find("segments[1].waypoints[1]"), std::string::npos) << r.message;
    f.Run();
    EXPECT_EQ(f.robot.commands, 0);
  }
}

TEST(MetaControllerTest, ValidatorsRunBeforeAnythingMoves) {
  Fixture f;
  f.meta.RegisterValidator(Representation::kFullBody, [](const Segment& s) {
    return s.size() > 2 ? ControllerResult::Failed(reason::kWaypointUnreachable, "step too long")
                        : ControllerResult::Succeeded();
  });
  const ControllerResult r = f.meta.Start(PathOf({Crawl(1), Fullbody(3)}));
  EXPECT_EQ(r.status, ControllerStatus::kFailed);
  EXPECT_EQ(r.reason, reason::kWaypointUnreachable);
  EXPECT_NE(r.message.find("segments[1]: step too long"), std::string::npos) << r.message;
  f.Run();
  EXPECT_EQ(f.robot.commands, 0);
  // A refused append leaves a running path untouched.
  Fixture g;
  g.meta.RegisterValidator(Representation::kFullBody, [](const Segment& s) {
    return s.size() > 2 ? ControllerResult::Failed(reason::kWaypointUnreachable, "step too long")
                        : ControllerResult::Succeeded();
  });
  g.meta.Start(PathOf({Crawl(1)}));
  EXPECT_EQ(g.meta.Append(Fullbody(3)).status, ControllerStatus::kFailed);
  EXPECT_EQ(g.Run().status, ControllerStatus::kSucceeded);
  EXPECT_EQ(g.joints->total_ticks, 0);
}

}  // namespace
}  // namespace hmp::controllers
