#pragma once
// Tracking, the paper's second phase (Section "Planning with Adaptive Dimensionality"): turns the
// adaptively-dimensional phase-1 path into one in which every segment is executable. The
// controllers' own low-dimensional actions (footsteps on level ground, crawl moves, rung moves)
// are kept as they are; full-body motion is generated only where it must be:
//   - biped footsteps that the walking controller cannot take (stairs) become quasi-static
//     full-body steps (planner/fullbody/quasi_static_stepping.h);
//   - biped -> crawl and crawl -> biped become kneeling down and standing up
//     (planner/fullbody/kneeling.h).
// Each generated motion is checked in the full-body space (joint limits, FCL collision of the real
// link geometry with the world and itself, static stability; planner/fullbody/fullbody_validity.h)
// pose by pose and along every move between poses. When the nominal motion is not valid, the
// tracker searches the motion's parameters (torso pitch and height at touch-down, swing clearance,
// lean) for one that is, cheapest first; when none is, tracking fails there and says why.
//
// Ladder segments get full-body mount, climb and dismount grasps from the world's rungs, stiles
// and handrails (planner/fullbody/ladder_mounting.h). Where no stepping parameter set is valid
// (or with the generator off), the full-body search in a tunnel around the phase-1 path makes the
// steps (planner/fullbody/fullbody_search.h), optionally through an experience graph
// (planner/egraph). Where tracking fails, `failed_segment` names the phase-1 segment, from which
// the adaptive planner makes a high-dimensional region and plans again (adaptive_planner.h). A
// mount from anything but standing at the ladder's foot fails with `ladder_not_tracked`, and
// `pass_ladders` keeps ladder segments as phase 1 made them.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "planner/egraph/experience_graph.h"
#include "planner/path/hybrid_path.h"
#include "planner/world/world_model.h"

namespace hmp::planner {

class RobotModel;

struct TrackingOptions {
  double time_limit = 180.0;  // s (the paper's tracking budget)
  // Keep ladder segments and their mount/dismount as phase 1 made them instead of failing.
  bool pass_ladders = false;
  // Where no stepping parameter set gives valid full-body steps, search them in the full-body
  // representation (planner/fullbody/fullbody_search.h), in a tunnel of this radius (m) around
  // the steps' feet midpoints, with at most fullbody_step_time (s) per footstep (and the
  // search's own expansion budget, FullBodySearchOptions: the one that decides on any machine
  // when the time is set high). Off by default (`hmp plan --fullbody-search`): the plain
  // search's steps have not executed in physics (docs/planner.md; through an experience graph
  // they do), and a path the planner calls valid must.
  bool fullbody_search = false;
  // Off, footsteps that need full-body motion go straight to the search (tests, comparisons).
  bool stepping_generator = true;
  double tunnel_radius = 0.3;
  double fullbody_step_time = 20.0;
  // An experience graph for the full-body search (planner/egraph; `hmp plan --egraph`).
  std::shared_ptr<const ExperienceGraph> experience;
  ExperienceOptions experience_options;
};

enum class TrackingStatus { kSuccess, kFailed, kTimeLimit, kLadderNotTracked };
const char* ToString(TrackingStatus status);  // "success", "failed", "time_limit", ...

struct TrackingResult {
  TrackingStatus status = TrackingStatus::kFailed;
  std::string message;  // where and why tracking failed
  // The phase-1 segment tracking failed at (into which it could make no executable motion, or
  // whose transition from the previous one it could not make); -1 on success or out of time.
  int failed_segment = -1;
  HybridPath path;      // executable segments (on success)
  double time = 0.0;    // s, wall clock
  int motions = 0;      // full-body motions generated (kneel, stand up, stair flights)
  int candidates_tried = 0;  // parameter sets tried over all motions
  int fullbody_waypoints = 0;
  int fullbody_searches = 0;            // full-body searches run (one per footstep searched)
  std::int64_t fullbody_expansions = 0;  // their expansions
  int experience_edges = 0;  // demonstrated edges in the searched steps
  int snaps_tried = 0, snaps_taken = 0;
  bool ok() const { return status == TrackingStatus::kSuccess; }
};

// What tracking did, as JSON: status, message, time and the counts above (hmp plan's output,
// the path's planner_info, bench records).
nlohmann::json TrackingStatsJson(const TrackingResult& r);

TrackingResult TrackPath(const HybridPath& phase1, const WorldModel& world, const RobotModel& robot,
                         const TrackingOptions& options = {});

// The same tracking, resumable at the boundaries of phase-1 segments (interleaved planning,
// planner/interleave): each TrackNext() tracks one more phase-1 segment and appends its executable
// motion to result().path, so a caller can hand that prefix on while tracking goes on. Running
// TrackNext() until done() gives exactly TrackPath()'s result. The time limit counts from
// construction. World and robot must outlive the tracker.
class IncrementalTracker {
 public:
  IncrementalTracker(HybridPath phase1, const WorldModel& world, const RobotModel& robot,
                     const TrackingOptions& options = {});
  ~IncrementalTracker();
  IncrementalTracker(const IncrementalTracker&) = delete;
  IncrementalTracker& operator=(const IncrementalTracker&) = delete;

  bool done() const;  // every segment tracked, or tracking failed (result().status says which)
  void TrackNext();   // no-op once done()
  int next_segment() const;  // index of the phase-1 segment TrackNext() tracks next
  int num_segments() const;
  // The path tracked so far; status kSuccess only once every segment is tracked.
  const TrackingResult& result() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hmp::planner
