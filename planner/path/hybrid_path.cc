#include "planner/path/hybrid_path.h"

#include <cmath>
#include <functional>
#include <sstream>

namespace hmp::planner {
namespace {

constexpr std::array<const char*, kNumRepresentations> kRepresentationNames = {
    "biped", "crawl", "ladder", "fullbody"};

static_assert(std::variant_size_v<WaypointList> == kNumRepresentations);
static_assert(std::is_same_v<
              std::variant_alternative_t<static_cast<int>(Representation::kBiped), WaypointList>,
              std::vector<FootstepWaypoint>>);
static_assert(std::is_same_v<
              std::variant_alternative_t<static_cast<int>(Representation::kCrawl), WaypointList>,
              std::vector<CrawlPose>>);
static_assert(std::is_same_v<
              std::variant_alternative_t<static_cast<int>(Representation::kLadder), WaypointList>,
              std::vector<LadderGrasp>>);
static_assert(std::is_same_v<
              std::variant_alternative_t<static_cast<int>(Representation::kFullBody), WaypointList>,
              std::vector<FullBodyWaypoint>>);

using NumberVisitor = std::function<void(const std::string& field, double value)>;

// Field names below match the JSON format (path_json.cc), so a validation message points straight
// at the offending value in the file.
void VisitFoot(const std::string& prefix, const FootPose& foot, const NumberVisitor& visit) {
  visit(prefix + ".x", foot.x);
  visit(prefix + ".y", foot.y);
  visit(prefix + ".z", foot.z);
  visit(prefix + ".yaw", foot.yaw);
}

void VisitRoot(const std::string& prefix, const RootPose& root, const NumberVisitor& visit) {
  visit(prefix + ".x", root.x);
  visit(prefix + ".y", root.y);
  visit(prefix + ".z", root.z);
  visit(prefix + ".roll", root.roll);
  visit(prefix + ".pitch", root.pitch);
  visit(prefix + ".yaw", root.yaw);
}

void ForEachNumber(const FootstepWaypoint& waypoint, const NumberVisitor& visit) {
  VisitFoot("left", waypoint.left, visit);
  VisitFoot("right", waypoint.right, visit);
}

void ForEachNumber(const CrawlPose& waypoint, const NumberVisitor& visit) {
  visit("x", waypoint.x);
  visit("y", waypoint.y);
  visit("z", waypoint.z);
  visit("yaw", waypoint.yaw);
}

void ForEachNumber(const LadderGrasp& waypoint, const NumberVisitor& visit) {
  for (int limb = 0; limb < kNumLimbs; ++limb) {
    const std::string name = kLimbNames[limb];
    const EndEffectorTarget& target = waypoint.targets[limb];
    visit(name + ".position.x", target.position.x());
    visit(name + ".position.y", target.position.y());
    visit(name + ".position.z", target.position.z());
    visit(name + ".orientation.w", target.orientation.w());
    visit(name + ".orientation.x", target.orientation.x());
    visit(name + ".orientation.y", target.orientation.y());
    visit(name + ".orientation.z", target.orientation.z());
  }
  if (waypoint.torso) VisitRoot("torso", *waypoint.torso, visit);
}

void ForEachNumber(const FullBodyWaypoint& waypoint, const NumberVisitor& visit) {
  VisitRoot("root", waypoint.root, visit);
  for (int i = 0; i < kNumLimbJoints; ++i) {
    visit("joints[" + std::to_string(i) + "]", waypoint.joints[i]);
  }
  if (waypoint.duration) visit("duration", *waypoint.duration);
}

// Checks beyond finiteness; empty string when fine, else the relative field and the problem.
std::pair<std::string, std::string> CheckSemantics(const FootstepWaypoint&) { return {}; }
std::pair<std::string, std::string> CheckSemantics(const CrawlPose&) { return {}; }

std::pair<std::string, std::string> CheckSemantics(const LadderGrasp& waypoint) {
  for (int limb = 0; limb < kNumLimbs; ++limb) {
    const double norm = waypoint.targets[limb].orientation.norm();
    if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
      std::ostringstream problem;
      problem << "quaternion norm is " << norm << ", must be 1 (within " << kQuaternionNormTolerance
              << "); normalise (w, x, y, z)";
      return {std::string(kLimbNames[limb]) + ".orientation", problem.str()};
    }
  }
  return {};
}

std::pair<std::string, std::string> CheckSemantics(const FullBodyWaypoint& waypoint) {
  if (waypoint.duration && *waypoint.duration < 0.0) {
    return {"duration", "is " + std::to_string(*waypoint.duration) + " s, must be >= 0"};
  }
  return {};
}

std::string WaypointField(std::size_t segment, std::size_t waypoint, const std::string& field) {
  return "segments[" + std::to_string(segment) + "].waypoints[" + std::to_string(waypoint) + "]." +
         field;
}

template <typename W>
PathStatus ValidateWaypoints(std::size_t segment_index, const std::vector<W>& waypoints) {
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    std::string bad_field;
    double bad_value = 0.0;
    ForEachNumber(waypoints[i], [&](const std::string& field, double value) {
      if (bad_field.empty() && !std::isfinite(value)) {
        bad_field = field;
        bad_value = value;
      }
    });
    if (!bad_field.empty()) {
      const std::string field = WaypointField(segment_index, i, bad_field);
      std::ostringstream problem;
      problem << "is " << bad_value << "; every number must be finite";
      return PathStatus::Error(field, problem.str());
    }
    auto [relative_field, problem] = CheckSemantics(waypoints[i]);
    if (!relative_field.empty()) {
      const std::string field = WaypointField(segment_index, i, relative_field);
      return PathStatus::Error(field, problem);
    }
  }
  return PathStatus::Ok();
}

bool Equal(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.coeffs() == b.coeffs();
}

}  // namespace

const char* ToString(Representation representation) {
  return kRepresentationNames[static_cast<int>(representation)];
}

std::optional<Representation> ParseRepresentation(std::string_view name) {
  for (int i = 0; i < kNumRepresentations; ++i) {
    if (name == kRepresentationNames[i]) return static_cast<Representation>(i);
  }
  return std::nullopt;
}

const char* ToString(Foot foot) { return foot == Foot::kLeft ? "left" : "right"; }

std::optional<Foot> ParseFoot(std::string_view name) {
  if (name == "left") return Foot::kLeft;
  if (name == "right") return Foot::kRight;
  return std::nullopt;
}

bool operator==(const FootPose& a, const FootPose& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.yaw == b.yaw;
}
bool operator==(const FootstepWaypoint& a, const FootstepWaypoint& b) {
  return a.left == b.left && a.right == b.right && a.pivot == b.pivot;
}
bool operator==(const CrawlPose& a, const CrawlPose& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.yaw == b.yaw;
}
bool operator==(const EndEffectorTarget& a, const EndEffectorTarget& b) {
  return a.position == b.position && Equal(a.orientation, b.orientation);
}
bool operator==(const LadderGrasp& a, const LadderGrasp& b) {
  return a.targets == b.targets && a.hooked == b.hooked && a.torso == b.torso;
}
bool operator==(const RootPose& a, const RootPose& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.roll == b.roll && a.pitch == b.pitch &&
         a.yaw == b.yaw;
}
bool operator==(const FullBodyWaypoint& a, const FullBodyWaypoint& b) {
  return a.root == b.root && a.joints == b.joints && a.duration == b.duration;
}
bool operator==(const Segment& a, const Segment& b) {
  return a.executable == b.executable && a.waypoints == b.waypoints;
}
bool operator==(const PathMetadata& a, const PathMetadata& b) {
  return a.world_file == b.world_file && a.goal_name == b.goal_name &&
         a.planner_info == b.planner_info;
}
bool operator==(const HybridPath& a, const HybridPath& b) {
  return a.segments == b.segments && a.metadata == b.metadata;
}

std::size_t Segment::size() const {
  return std::visit([](const auto& list) { return list.size(); }, waypoints);
}

std::size_t HybridPath::TotalWaypointCount() const {
  std::size_t count = 0;
  for (const Segment& segment : segments) count += segment.size();
  return count;
}

std::vector<std::string> HybridPath::Modes() const {
  std::vector<std::string> modes;
  modes.reserve(segments.size());
  for (const Segment& segment : segments) modes.emplace_back(ToString(segment.representation()));
  return modes;
}

bool HybridPath::AllExecutable() const {
  for (const Segment& segment : segments) {
    if (!segment.executable) return false;
  }
  return true;
}

void HybridPath::AppendSegment(Segment segment) {
  if (segment.empty()) return;
  if (segments.empty() || segments.back().representation() != segment.representation() ||
      segments.back().executable != segment.executable) {
    segments.push_back(std::move(segment));
    return;
  }
  std::visit(
      [&](auto& tail) {
        using List = std::decay_t<decltype(tail)>;
        auto& extra = std::get<List>(segment.waypoints);
        tail.insert(tail.end(), std::make_move_iterator(extra.begin()),
                    std::make_move_iterator(extra.end()));
      },
      segments.back().waypoints);
}

void HybridPath::AppendPath(const HybridPath& other) {
  for (const Segment& segment : other.segments) AppendSegment(segment);
}

PathStatus ValidatePath(const HybridPath& path) {
  if (path.segments.empty()) {
    return PathStatus::Error("segments", "is empty; a path needs at least one segment");
  }
  for (std::size_t s = 0; s < path.segments.size(); ++s) {
    const Segment& segment = path.segments[s];
    if (segment.empty()) {
      const std::string field = "segments[" + std::to_string(s) + "].waypoints";
      return PathStatus::Error(field, std::string("is empty (") +
                                          ToString(segment.representation()) +
                                          " segment); every segment needs at least one waypoint");
    }
    PathStatus status = std::visit(
        [s](const auto& waypoints) { return ValidateWaypoints(s, waypoints); }, segment.waypoints);
    if (!status.ok()) return status;
  }
  return PathStatus::Ok();
}

}  // namespace hmp::planner
