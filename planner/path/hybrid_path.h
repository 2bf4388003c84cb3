#pragma once
// The hybrid path: the planner's output and the meta-controller's input. A path is a sequence of
// segments; each segment holds waypoints of exactly one representation (footsteps, crawl poses,
// ladder grasps or full-body joint waypoints) and says whether a controller can execute it as is.
//
// Units and frames everywhere: metres and radians, world frame, z up. Angles are not wrapped.
// docs/hybrid_path.md describes the JSON form (planner/path/path_json.h).

#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "planner/path/robot_layout.h"

namespace hmp::planner {

// The four state spaces of the paper, Section "Low-Dimensional Representations".
enum class Representation { kBiped = 0, kCrawl = 1, kLadder = 2, kFullBody = 3 };
inline constexpr int kNumRepresentations = 4;

// "biped", "crawl", "ladder", "fullbody".
const char* ToString(Representation representation);
// Inverse of ToString; nullopt for anything else (exact, case-sensitive match).
std::optional<Representation> ParseRepresentation(std::string_view name);

enum class Foot { kLeft = 0, kRight = 1 };
const char* ToString(Foot foot);  // "left", "right"
std::optional<Foot> ParseFoot(std::string_view name);

// Pose of one sole: the `<leg>_sole` site position in the world and its heading about world z.
struct FootPose {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double yaw = 0.0;
};

// Biped state (x_l, y_l, z_l, yaw_l, x_r, y_r, z_r, yaw_r, pivot). The pivot foot stays put; the
// other foot is the one that moved to reach this waypoint (left-right alternating gait).
struct FootstepWaypoint {
  FootPose left;
  FootPose right;
  Foot pivot = Foot::kLeft;
};

// Crawl state: centre of mass position in the world and the body heading about world z.
struct CrawlPose {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double yaw = 0.0;
};

// Target of one end effector: the `<limb>_hook` site position in the world and the site frame's
// orientation in the world as a unit quaternion (JSON: w, x, y, z). Defaults to the identity.
struct EndEffectorTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// Pose of the root body (torso, free joint "root") in the world. Orientation as roll, pitch, yaw
// with R = Rz(yaw) * Ry(pitch) * Rx(roll) (intrinsic z-y'-x'').
struct RootPose {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double roll = 0.0;
  double pitch = 0.0;
  double yaw = 0.0;

  Eigen::Vector3d Position() const { return {x, y, z}; }
  // R = Rz(yaw) Ry(pitch) Rx(roll).
  Eigen::Quaterniond Orientation() const {
    return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  }
};

// Ladder state: one target per limb plus which hooks hold (are latched on a rung or rail) once the
// waypoint is reached. Both arrays are indexed by LimbIndex(): left_leg, right_leg, left_arm,
// right_arm (planner/path/robot_layout.h).
struct LadderGrasp {
  std::array<EndEffectorTarget, kNumLimbs> targets;
  std::array<bool, kNumLimbs> hooked = {false, false, false, false};
  // Optional: the torso pose to keep while the grasp is executed (e.g. over the feet when the
  // robot steps off the ladder); absent, the ladder controller derives it from the targets.
  std::optional<RootPose> torso;

  const EndEffectorTarget& target(Limb limb) const { return targets[LimbIndex(limb)]; }
  bool is_hooked(Limb limb) const { return hooked[LimbIndex(limb)]; }
};

// Full-body state: the paper's 34 planned dimensions. joints[i] is the angle of LimbJointName(i)
// (limb-major, chain order within a limb). duration, when set, is the time in seconds to move from
// the previous waypoint (or, for a segment's first waypoint, from the robot's current state) to
// this one; unset lets the controller choose. Relative durations keep meaning when segments merge.
struct FullBodyWaypoint {
  RootPose root;
  std::array<double, kNumLimbJoints> joints{};
  std::optional<double> duration;
};

bool operator==(const FootPose& a, const FootPose& b);
bool operator==(const FootstepWaypoint& a, const FootstepWaypoint& b);
bool operator==(const CrawlPose& a, const CrawlPose& b);
bool operator==(const EndEffectorTarget& a, const EndEffectorTarget& b);
bool operator==(const LadderGrasp& a, const LadderGrasp& b);
bool operator==(const RootPose& a, const RootPose& b);
bool operator==(const FullBodyWaypoint& a, const FullBodyWaypoint& b);

// Maps a waypoint type to its representation at compile time.
template <typename W>
struct WaypointTraits;
template <>
struct WaypointTraits<FootstepWaypoint> {
  static constexpr Representation kRepresentation = Representation::kBiped;
};
template <>
struct WaypointTraits<CrawlPose> {
  static constexpr Representation kRepresentation = Representation::kCrawl;
};
template <>
struct WaypointTraits<LadderGrasp> {
  static constexpr Representation kRepresentation = Representation::kLadder;
};
template <>
struct WaypointTraits<FullBodyWaypoint> {
  static constexpr Representation kRepresentation = Representation::kFullBody;
};

// Alternative i holds the waypoints of Representation i, so the representation of a segment is
// its variant index and can never disagree with what it holds.
using WaypointList = std::variant<std::vector<FootstepWaypoint>, std::vector<CrawlPose>,
                                  std::vector<LadderGrasp>, std::vector<FullBodyWaypoint>>;

struct Segment {
  Segment() = default;
  template <typename W>
  Segment(std::vector<W> list, bool is_executable)
      : waypoints(std::move(list)), executable(is_executable) {}

  Representation representation() const { return static_cast<Representation>(waypoints.index()); }
  std::size_t size() const;
  bool empty() const { return size() == 0; }

  template <typename W>
  bool Holds() const {
    return std::holds_alternative<std::vector<W>>(waypoints);
  }
  // Throws std::bad_variant_access when the segment holds another waypoint type.
  template <typename W>
  const std::vector<W>& As() const {
    return std::get<std::vector<W>>(waypoints);
  }
  template <typename W>
  std::vector<W>& As() {
    return std::get<std::vector<W>>(waypoints);
  }

  WaypointList waypoints;
  // True when a controller (walking, crawling, ladder, joint trajectory) can execute the segment
  // directly; false for planner-internal steps such as biped footsteps on stairs, which phase 2
  // replaces by full-body motion.
  bool executable = false;
};

bool operator==(const Segment& a, const Segment& b);

// Where the path came from; informational, no behaviour depends on it.
struct PathMetadata {
  std::string world_file;  // e.g. "worlds/ladder.xml"; empty if unknown
  std::string goal_name;   // goal site name, e.g. "goal_top"; empty if unknown
  nlohmann::json planner_info = nlohmann::json::object();  // free-form: planner, budgets, stats
};

bool operator==(const PathMetadata& a, const PathMetadata& b);

struct HybridPath {
  std::vector<Segment> segments;
  PathMetadata metadata;

  std::size_t TotalWaypointCount() const;
  // Representation names of the segments, in order, e.g. {"biped", "fullbody", "ladder"}.
  std::vector<std::string> Modes() const;
  // True when every segment can go straight to a controller.
  bool AllExecutable() const;

  // Appends a segment. When the last segment has the same representation and executability, the
  // waypoints join it instead (the meta-controller extends the running segment this way during
  // interleaved planning). An empty segment changes nothing.
  void AppendSegment(Segment segment);
  template <typename W>
  void AppendWaypoints(std::vector<W> waypoints, bool executable) {
    AppendSegment(Segment(std::move(waypoints), executable));
  }
  // AppendSegment for each of other's segments in order; other's metadata is ignored.
  void AppendPath(const HybridPath& other);
};

bool operator==(const HybridPath& a, const HybridPath& b);

// Outcome of ValidatePath. On failure, field names the offending value as a JSON path into the
// file format (e.g. "segments[2].waypoints[5].left.yaw"), problem says what is wrong and how to
// fix it, and message() joins the two: "<field>: <problem>".
class PathStatus {
 public:
  static PathStatus Ok() { return PathStatus(); }
  static PathStatus Error(std::string field, std::string problem) {
    PathStatus status;
    status.ok_ = false;
    status.field_ = std::move(field);
    status.problem_ = std::move(problem);
    return status;
  }

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }
  std::string message() const { return ok_ ? "ok" : field_ + ": " + problem_; }

 private:
  bool ok_ = true;
  std::string field_;
  std::string problem_;
};

// Allowed deviation of a quaternion's norm from 1: loose enough for hand-written files with four
// decimals, tight enough to catch a non-normalised or zero quaternion.
inline constexpr double kQuaternionNormTolerance = 1e-4;

// Checks what every consumer relies on: at least one segment, no empty segment, every number finite
// (positions, angles, quaternion coefficients, joints, durations), quaternions of unit length
// within kQuaternionNormTolerance, durations >= 0. Stops at the first problem. Joint limits and
// reachability are the kinematics module's business, not checked here.
PathStatus ValidatePath(const HybridPath& path);

}  // namespace hmp::planner
