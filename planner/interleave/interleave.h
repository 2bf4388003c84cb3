#pragma once
// Interleaved planning and execution (paper, Section "Interleaved Planning and Execution"): the
// planner runs in a thread of its own and hands executable prefixes of the path to the executor
// while the robot already moves.
//
// What is built here, exactly: phase 1 (MR-MHA*, planner/adaptive) runs to the end first, as in
// the paper, which interleaves only the tracking phase. Tracking then resumes segment by segment
// (IncrementalTracker, planner/adaptive/tracking.h): after each phase-1 segment is tracked, once
// at least `lookahead` seconds of tracking have passed since the last handover, the executable
// waypoints tracked since then are handed over. The resumption point is a phase-1 segment
// boundary, not an arbitrary state inside the tracking search (tracking here generates motions
// per segment, so the segment is its natural unit of work).
//
// Thread-safety: the planner thread touches only the planner's immutable world and robot models
// and its own scratch; everything it shares with the executor goes through PathHandover (a mutex
// and a condition variable). Nothing here sees MuJoCo.
//
// Determinism: the path handed over (its pieces and their order) depends only on the query and
// options when `lookahead` is 0 (one piece per tracked segment) or when the planner's budgets are
// by expansions; with lookahead > 0 the grouping of pieces depends on wall-clock time, and the
// time at which a piece reaches the executor always does.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "planner/adaptive/adaptive_planner.h"
#include "planner/path/hybrid_path.h"

namespace hmp::planner {

// The planner -> executor channel: executable path pieces in order, then the end of the plan.
// Every method may be called from any thread.
class PathHandover {
 public:
  // One handover: the pieces (executable segments; a piece of the representation of the previous
  // one continues it) and, with the first, the path's metadata (goal, start keyframe).
  struct Delivery {
    std::vector<Segment> pieces;
    std::optional<PathMetadata> metadata;
  };

  void Give(std::vector<Segment> pieces, std::optional<PathMetadata> metadata = std::nullopt);
  // No more pieces will come: status kSuccess when the whole path was handed over.
  void Finish(PlanStatus status, std::string message);

  // Everything given since the last Take (never blocks); empty when nothing is new.
  Delivery Take();
  // Blocks until something was given or the plan finished, at most `timeout` s; true if so.
  bool Wait(double timeout);

  bool finished() const;
  PlanStatus status() const;  // meaningful once finished()
  std::string message() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  Delivery pending_;
  bool finished_ = false;
  PlanStatus status_ = PlanStatus::kSuccess;
  std::string message_;
};

struct InterleaveOptions {
  PlannerOptions planner;  // phase-1 budgets and weights; planner.tracking for phase 2
  // s of tracking before a handover; a handover always waits for the phase-1 segment being
  // tracked to finish. 0: hand over after every tracked segment.
  double lookahead = 0.0;
};

// What the planner thread did, read after Join().
struct InterleaveStats {
  PlanResult phase1;  // phase 1's result (its path is the phase-1 path)
  PlanStatus status = PlanStatus::kSuccess;
  std::string message;
  HybridPath path;                     // everything handed over, merged
  double phase1_time = 0.0;            // s, wall clock in the planner thread
  double tracking_time = 0.0;          // s, wall clock in the planner thread
  double planner_time = 0.0;           // s, phase 1 + tracking
  std::vector<double> handover_times;  // s since Start(), one per handover
  int tracked_segments = 0;
  bool ok() const { return status == PlanStatus::kSuccess; }
};

class InterleavedPlanner {
 public:
  // The planner, world and robot must outlive this object.
  InterleavedPlanner(const AdaptivePlanner& planner, const RobotModel& robot,
                     const WorldModel& world, InterleaveOptions options);
  ~InterleavedPlanner();  // stops and joins the thread
  InterleavedPlanner(const InterleavedPlanner&) = delete;
  InterleavedPlanner& operator=(const InterleavedPlanner&) = delete;

  // Starts planning `query` in the planner thread (once).
  void Start(const PlanQuery& query);
  PathHandover& handover() { return handover_; }
  // Asks the planner to stop (phase 1's stop flag, tracking between segments) and joins.
  // Idempotent; the handover is finished afterwards in every case.
  void Join();
  const InterleaveStats& stats() const { return stats_; }  // after Join()

 private:
  void Run(PlanQuery query);

  const AdaptivePlanner& planner_;
  const RobotModel& robot_;
  const WorldModel& world_;
  InterleaveOptions options_;
  PathHandover handover_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::chrono::steady_clock::time_point start_;
  InterleaveStats stats_;
};

// The waypoints of `path` after those already handed over: `*segment` and `*waypoints` say how
// far (the last segment handed, and how many of its waypoints), and are advanced to the end.
// The path may have grown at its last segment (AppendSegment merges) and after it.
std::vector<Segment> PiecesSince(const HybridPath& path, std::size_t* segment,
                                 std::size_t* waypoints);

}  // namespace hmp::planner
