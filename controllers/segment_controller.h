#pragma once
// The contract between the meta-controller and the four mode controllers (walking, crawling,
// ladder, joint trajectory). Each accepts segments of exactly one waypoint type.
//
// Life cycle: Accept() validates a whole segment against the robot's current state and refuses
// it with a reason before anything moves; then Tick() runs once per control period until it
// reports success or failure. Append() adds waypoints of the same type while running
// (interleaved planning feeds the meta-controller this way).

#include <string>

#include "controllers/robot_interface.h"
#include "planner/path/hybrid_path.h"

namespace hmp::controllers {

enum class ControllerStatus { kRunning, kSucceeded, kFailed };

// Failure reasons, shared by all controllers and reported in `hmp execute` metrics.
namespace reason {
inline constexpr const char* kFell = "fell";
inline constexpr const char* kTimeout = "timeout";
inline constexpr const char* kLatchFailed = "latch_failed";
inline constexpr const char* kDiverged = "diverged";
inline constexpr const char* kWaypointUnreachable = "waypoint_unreachable";
inline constexpr const char* kInvalidSegment = "invalid_segment";
inline constexpr const char* kTrackingError = "tracking_error";
}  // namespace reason

struct ControllerResult {
  ControllerStatus status = ControllerStatus::kRunning;
  std::string reason;   // one of reason::k*, empty while running or on success
  std::string message;  // human-readable detail naming the waypoint
  static ControllerResult Running() { return {}; }
  static ControllerResult Succeeded() { return {ControllerStatus::kSucceeded, "", ""}; }
  static ControllerResult Failed(std::string why, std::string detail) {
    return {ControllerStatus::kFailed, std::move(why), std::move(detail)};
  }
};

class SegmentController {
 public:
  virtual ~SegmentController() = default;

  virtual const char* Name() const = 0;
  virtual planner::Representation Handles() const = 0;

  // Checks every waypoint (type, finiteness, reachability from the previous one) and starts
  // executing from `state`. A refused segment returns Failed(kInvalidSegment or
  // kWaypointUnreachable, ...) and leaves the robot untouched.
  virtual ControllerResult Accept(const planner::Segment& segment, const RobotState& state) = 0;

  // Same checks for waypoints appended to the running segment.
  virtual ControllerResult Append(const planner::Segment& more) = 0;

  // Told by the meta-controller after Accept and whenever it changes: true when nothing will
  // follow the running segment (the path's last, and no more coming from an interleaved
  // planner). Until told, a controller assumes that something follows.
  virtual void SetLastSegment(bool last) { (void)last; }

  virtual ControllerResult Tick(RobotInterface& robot) = 0;
};

}  // namespace hmp::controllers
