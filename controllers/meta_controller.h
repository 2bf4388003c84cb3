#pragma once
// The meta-controller of the paper's "Controller Framework": splits a hybrid path into segments of
// one waypoint type, dispatches them in order to the registered mode controllers (walking, crawl,
// ladder, joint trajectory), waits for each one's success or failure, accepts waypoints appended
// while it runs (interleaved planning) and reports why it stopped.
//
// Everything that can be checked without moving is checked in Start() (and Append()): the path is
// valid (ValidatePath), every segment is executable, a controller handles its representation, and
// the optional per-representation validators accept it (e.g. joint limits and step lengths of
// full-body waypoints). Only then does the first Tick() command the robot. A segment's own
// Accept() runs when it is dispatched, against the state the robot is in at that time.

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/segment_controller.h"

namespace hmp::controllers {

// What happened to one dispatched segment (or one refused before dispatch).
struct SegmentReport {
  int index = 0;               // position in the dispatch order (after merging), from 0
  std::string representation;  // "biped", "crawl", "ladder", "fullbody"
  std::string controller;      // Name() of the controller that ran it; empty if none
  int waypoints = 0;           // including any appended while it ran
  ControllerStatus status = ControllerStatus::kRunning;
  std::string reason;        // reason::k* on failure
  std::string message;       // detail on failure
  double start_time = -1.0;  // s, robot time of dispatch; -1 if never dispatched
  double end_time = -1.0;    // s, robot time of success or failure; -1 while running
};

enum class MetaStatus { kIdle, kRunning, kSucceeded, kFailed };
const char* ToString(MetaStatus status);
const char* ToString(ControllerStatus status);

// Static (state-independent) check of a segment before anything moves; returns Succeeded() or
// Failed(reason, message).
using SegmentValidator = std::function<ControllerResult(const planner::Segment&)>;
// Check that `after` may follow `before` (controllers/segment_contract.h).
using HandOverCheck =
    std::function<ControllerResult(const planner::Segment& before, const planner::Segment& after)>;

class MetaController {
 public:
  // Controllers are shared with the caller (the harness keeps them for their stats); one per
  // representation, a second registration for the same representation replaces the first.
  void Register(std::shared_ptr<SegmentController> controller);
  void RegisterValidator(planner::Representation representation, SegmentValidator validator);
  bool Handles(planner::Representation representation) const;
  // Checked between consecutive segments in Start() and against the last queued segment in
  // Append(); none by default.
  void SetHandOverCheck(HandOverCheck check) { hand_over_ = std::move(check); }

  // Validates the whole path and queues its segments (adjacent segments of the same
  // representation merge, as HybridPath::AppendSegment does). On a refusal nothing is queued,
  // the status becomes kFailed and the result says why; the robot has not been commanded.
  ControllerResult Start(const planner::HybridPath& path);

  // Interleaved planning: adds a segment (same checks as Start). Waypoints of the representation
  // of the last queued segment join it; if that segment is running, its controller's Append()
  // must accept them. Appending after the queue ran out resumes the run. A refused append changes
  // nothing and does not stop the run. Refused when the run already failed.
  ControllerResult Append(const planner::Segment& segment);
  ControllerResult AppendPath(const planner::HybridPath& path);
  // Whether an interleaved planner may still append (false by default: Start's path is all).
  // The running controller hears whether its segment is the last (SegmentController::
  // SetLastSegment).
  void SetMoreComing(bool more_coming);

  // One control tick: dispatches the next segment when needed and ticks its controller.
  // Returns Running while segments remain, Succeeded when all are done, Failed at the first
  // failure (which is final: later segments are not run).
  ControllerResult Tick(RobotInterface& robot);

  // After the whole path has succeeded: ticks the last segment's controller once more, so that
  // the robot stays balanced where the path ended while the execution judge waits for it to hold
  // still (a robot does not switch its controller off at the goal; frozen servo commands let a
  // push in that window sway the body unchecked). The controller's verdict is not taken again:
  // the judge decides from the physics. No-op unless status() is kSucceeded.
  void Hold(RobotInterface& robot);

  MetaStatus status() const { return status_; }
  // Every dispatched segment so far, in order (plus a refused one on failure).
  const std::vector<SegmentReport>& reports() const { return reports_; }
  // Why the run stopped (empty reason while running or after success).
  const ControllerResult& final_result() const { return final_; }
  int queued_segments() const { return static_cast<int>(queue_.size()); }
  // Current segment's index in reports(), or -1 when none is running.
  int current_index() const { return running_ ? static_cast<int>(reports_.size()) - 1 : -1; }

 private:
  ControllerResult CheckSegment(const planner::Segment& segment, const std::string& where) const;
  ControllerResult Fail(ControllerResult result);
  void Enqueue(const planner::Segment& segment);
  // Tells the running controller whether its segment is the last one.
  void TellWhetherLast();

  std::map<planner::Representation, std::shared_ptr<SegmentController>> controllers_;
  std::map<planner::Representation, SegmentValidator> validators_;
  HandOverCheck hand_over_;
  std::optional<planner::Segment> last_queued_;  // the last segment Start/Append took
  std::deque<planner::Segment> queue_;  // not yet dispatched
  bool running_ = false;                // reports_.back() is the running segment
  bool more_coming_ = false;            // SetMoreComing
  planner::Representation running_representation_ = planner::Representation::kFullBody;
  MetaStatus status_ = MetaStatus::kIdle;
  std::vector<SegmentReport> reports_;
  ControllerResult final_;
  int appended_segments_ = 0;
};

}  // namespace hmp::controllers
