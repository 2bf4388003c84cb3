#include "planner/path/path_json.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>

namespace hmp::planner {
namespace {

using nlohmann::json;

std::string Child(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string Element(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

// ---------------------------------------------------------------------------------------------
// Writing. The path is validated first, so every number written here is finite. Templated on
// the JSON type: ordered_json keeps fields in the order written (format and version first, x y z
// before yaw) for the text form; PathToJson returns the library's default json.

template <typename Json>
Json FootToJson(const FootPose& foot) {
  return {{"x", foot.x}, {"y", foot.y}, {"z", foot.z}, {"yaw", foot.yaw}};
}

template <typename Json>
Json WaypointToJson(const FootstepWaypoint& waypoint) {
  return {{"left", FootToJson<Json>(waypoint.left)},
          {"right", FootToJson<Json>(waypoint.right)},
          {"pivot", ToString(waypoint.pivot)}};
}

template <typename Json>
Json RootToJson(const RootPose& root) {
  return {{"x", root.x},       {"y", root.y},         {"z", root.z},
          {"roll", root.roll}, {"pitch", root.pitch}, {"yaw", root.yaw}};
}

template <typename Json>
Json WaypointToJson(const CrawlPose& pose) {
  return {{"x", pose.x}, {"y", pose.y}, {"z", pose.z}, {"yaw", pose.yaw}};
}

template <typename Json>
Json WaypointToJson(const LadderGrasp& grasp) {
  Json out = Json::object();
  for (int limb = 0; limb < kNumLimbs; ++limb) {
    const EndEffectorTarget& target = grasp.targets[limb];
    out[kLimbNames[limb]] = {
        {"position",
         {{"x", target.position.x()}, {"y", target.position.y()}, {"z", target.position.z()}}},
        {"orientation",
         {{"w", target.orientation.w()},
          {"x", target.orientation.x()},
          {"y", target.orientation.y()},
          {"z", target.orientation.z()}}},
        {"hooked", grasp.hooked[limb]}};
  }
  if (grasp.torso) out["torso"] = RootToJson<Json>(*grasp.torso);
  return out;
}

template <typename Json>
Json WaypointToJson(const FullBodyWaypoint& waypoint) {
  Json out = {{"root", RootToJson<Json>(waypoint.root)}, {"joints", waypoint.joints}};
  if (waypoint.duration) out["duration"] = *waypoint.duration;
  return out;
}

template <typename Json>
Json SegmentToJson(const Segment& segment) {
  Json waypoints = Json::array();
  std::visit(
      [&](const auto& list) {
        for (const auto& waypoint : list) waypoints.push_back(WaypointToJson<Json>(waypoint));
      },
      segment.waypoints);
  return {{"representation", ToString(segment.representation())},
          {"executable", segment.executable},
          {"waypoints", std::move(waypoints)}};
}

template <typename Json>
Json ToJsonChecked(const HybridPath& path, const std::string& source) {
  const PathStatus status = ValidatePath(path);
  if (!status.ok()) {
    throw PathFormatError(source, status.field(),
                          "refusing to write an invalid path: " + status.problem());
  }
  Json segments = Json::array();
  for (const Segment& segment : path.segments) segments.push_back(SegmentToJson<Json>(segment));
  return {{"format", kPathFormatName},
          {"version", kPathFormatVersion},
          {"world", path.metadata.world_file},
          {"goal", path.metadata.goal_name},
          {"planner", Json(path.metadata.planner_info)},
          {"segments", std::move(segments)}};
}

// ---------------------------------------------------------------------------------------------
// Reading. Each helper gets the JSON path of the value it looks at, so errors can name it.

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  HybridPath ReadDocument(const json& document) {
    ExpectObject(document, "", {"format", "version", "world", "goal", "planner", "segments"});
    ReadHeader(document);
    HybridPath path;
    path.metadata.world_file = OptionalString(document, "", "world");
    path.metadata.goal_name = OptionalString(document, "", "goal");
    if (document.contains("planner")) {
      const json& planner = document.at("planner");
      if (!planner.is_object()) Fail("planner", "expected an object, got " + TypeOf(planner));
      path.metadata.planner_info = planner;
    }
    const json& segments = Require(document, "", "segments", json::value_t::array);
    for (std::size_t i = 0; i < segments.size(); ++i) {
      path.segments.push_back(ReadSegment(segments[i], Element("segments", i)));
    }
    const PathStatus status = ValidatePath(path);
    if (!status.ok()) Fail(status.field(), status.problem());
    return path;
  }

 private:
  [[noreturn]] void Fail(const std::string& field, const std::string& problem) const {
    throw PathFormatError(source_, field, problem);
  }

  static std::string TypeOf(const json& value) {
    if (value.is_null()) {
      return "null (JSON has no NaN or infinity; was the writer's value finite?)";
    }
    return value.type_name();
  }

  static const char* TypeName(json::value_t type) {
    switch (type) {
      case json::value_t::object:
        return "an object";
      case json::value_t::array:
        return "an array";
      case json::value_t::string:
        return "a string";
      case json::value_t::boolean:
        return "a boolean";
      default:
        return "a number";
    }
  }

  static bool HasType(const json& value, json::value_t type) {
    if (type == json::value_t::number_float) return value.is_number();
    return value.type() == type;
  }

  // Rejecting unknown keys turns a misspelt optional field (say "durration") into an error instead
  // of a silently ignored value.
  void ExpectObject(const json& value, const std::string& where,
                    std::initializer_list<const char*> allowed_keys) const {
    if (!value.is_object()) {
      Fail(where.empty() ? "(document)" : where, "expected an object, got " + TypeOf(value));
    }
    for (const auto& item : value.items()) {
      bool known = false;
      for (const char* key : allowed_keys) known = known || item.key() == key;
      if (!known) {
        std::string expected;
        for (const char* key : allowed_keys) {
          expected += (expected.empty() ? "" : ", ") + std::string(key);
        }
        Fail(Child(where, item.key()), "unknown field; expected one of: " + expected);
      }
    }
  }

  const json& Require(const json& object, const std::string& where, const char* key,
                      json::value_t type) const {
    const std::string field = Child(where, key);
    const auto it = object.find(key);
    if (it == object.end()) {
      Fail(field, std::string("missing required field (") + TypeName(type) + ")");
    }
    if (!HasType(*it, type)) {
      Fail(field, std::string("expected ") + TypeName(type) + ", got " + TypeOf(*it));
    }
    return *it;
  }

  double Number(const json& value, const std::string& field) const {
    if (!value.is_number()) Fail(field, "expected a number, got " + TypeOf(value));
    const double number = value.get<double>();
    // Defence in depth: the parser rejects overflowing literals, but a document built in memory
    // can hold infinity.
    if (!std::isfinite(number)) Fail(field, "number is not finite; every number must be finite");
    return number;
  }

  double Number(const json& object, const std::string& where, const char* key) const {
    return Number(Require(object, where, key, json::value_t::number_float), Child(where, key));
  }

  std::string OptionalString(const json& object, const std::string& where, const char* key) const {
    if (!object.contains(key)) return {};
    return Require(object, where, key, json::value_t::string).get<std::string>();
  }

  void ReadHeader(const json& document) const {
    const std::string format =
        Require(document, "", "format", json::value_t::string).get<std::string>();
    if (format != kPathFormatName) {
      Fail("format", "is \"" + format + "\", expected \"" + kPathFormatName + "\"");
    }
    const json& version = Require(document, "", "version", json::value_t::number_float);
    if (!version.is_number_integer() || version.get<long long>() != kPathFormatVersion) {
      Fail("version", "is " + version.dump() + "; this reader understands version " +
                          std::to_string(kPathFormatVersion));
    }
  }

  Segment ReadSegment(const json& value, const std::string& where) const {
    ExpectObject(value, where, {"representation", "executable", "waypoints"});
    const std::string name =
        Require(value, where, "representation", json::value_t::string).get<std::string>();
    const std::optional<Representation> representation = ParseRepresentation(name);
    if (!representation) {
      Fail(Child(where, "representation"),
           "unknown representation \"" + name + "\"; expected biped, crawl, ladder or fullbody");
    }
    const bool executable = Require(value, where, "executable", json::value_t::boolean).get<bool>();
    const json& waypoints = Require(value, where, "waypoints", json::value_t::array);
    const std::string list_where = Child(where, "waypoints");
    switch (*representation) {
      case Representation::kBiped:
        return Segment(ReadList<FootstepWaypoint>(waypoints, list_where), executable);
      case Representation::kCrawl:
        return Segment(ReadList<CrawlPose>(waypoints, list_where), executable);
      case Representation::kLadder:
        return Segment(ReadList<LadderGrasp>(waypoints, list_where), executable);
      case Representation::kFullBody:
        return Segment(ReadList<FullBodyWaypoint>(waypoints, list_where), executable);
    }
    Fail(where, "unreachable");
  }

  template <typename W>
  std::vector<W> ReadList(const json& list, const std::string& where) const {
    std::vector<W> out;
    out.reserve(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      W waypoint;
      Read(list[i], Element(where, i), &waypoint);
      out.push_back(std::move(waypoint));
    }
    return out;
  }

  void ReadFoot(const json& object, const std::string& where, const char* key,
                FootPose* foot) const {
    const json& value = Require(object, where, key, json::value_t::object);
    const std::string here = Child(where, key);
    ExpectObject(value, here, {"x", "y", "z", "yaw"});
    foot->x = Number(value, here, "x");
    foot->y = Number(value, here, "y");
    foot->z = Number(value, here, "z");
    foot->yaw = Number(value, here, "yaw");
  }

  void Read(const json& value, const std::string& where, FootstepWaypoint* waypoint) const {
    ExpectObject(value, where, {"left", "right", "pivot"});
    ReadFoot(value, where, "left", &waypoint->left);
    ReadFoot(value, where, "right", &waypoint->right);
    const std::string pivot =
        Require(value, where, "pivot", json::value_t::string).get<std::string>();
    const std::optional<Foot> foot = ParseFoot(pivot);
    if (!foot) Fail(Child(where, "pivot"), "is \"" + pivot + "\", expected \"left\" or \"right\"");
    waypoint->pivot = *foot;
  }

  void Read(const json& value, const std::string& where, CrawlPose* pose) const {
    ExpectObject(value, where, {"x", "y", "z", "yaw"});
    pose->x = Number(value, where, "x");
    pose->y = Number(value, where, "y");
    pose->z = Number(value, where, "z");
    pose->yaw = Number(value, where, "yaw");
  }

  // A torso pose {x, y, z, roll, pitch, yaw}: the object `key` of `value`.
  RootPose ReadRoot(const json& value, const std::string& where, const char* key) const {
    const json& object = Require(value, where, key, json::value_t::object);
    const std::string at = Child(where, key);
    ExpectObject(object, at, {"x", "y", "z", "roll", "pitch", "yaw"});
    RootPose root;
    root.x = Number(object, at, "x");
    root.y = Number(object, at, "y");
    root.z = Number(object, at, "z");
    root.roll = Number(object, at, "roll");
    root.pitch = Number(object, at, "pitch");
    root.yaw = Number(object, at, "yaw");
    return root;
  }

  void Read(const json& value, const std::string& where, LadderGrasp* grasp) const {
    ExpectObject(value, where,
                 {kLimbNames[0], kLimbNames[1], kLimbNames[2], kLimbNames[3], "torso"});
    if (value.contains("torso")) grasp->torso = ReadRoot(value, where, "torso");
    for (int limb = 0; limb < kNumLimbs; ++limb) {
      const json& target = Require(value, where, kLimbNames[limb], json::value_t::object);
      const std::string here = Child(where, kLimbNames[limb]);
      ExpectObject(target, here, {"position", "orientation", "hooked"});

      const json& position = Require(target, here, "position", json::value_t::object);
      const std::string at_position = Child(here, "position");
      ExpectObject(position, at_position, {"x", "y", "z"});
      grasp->targets[limb].position = {Number(position, at_position, "x"),
                                       Number(position, at_position, "y"),
                                       Number(position, at_position, "z")};

      const json& orientation = Require(target, here, "orientation", json::value_t::object);
      const std::string at_orientation = Child(here, "orientation");
      ExpectObject(orientation, at_orientation, {"w", "x", "y", "z"});
      // Eigen's constructor takes (w, x, y, z); its storage order is x, y, z, w.
      grasp->targets[limb].orientation = Eigen::Quaterniond(
          Number(orientation, at_orientation, "w"), Number(orientation, at_orientation, "x"),
          Number(orientation, at_orientation, "y"), Number(orientation, at_orientation, "z"));

      grasp->hooked[limb] = Require(target, here, "hooked", json::value_t::boolean).get<bool>();
    }
  }

  void Read(const json& value, const std::string& where, FullBodyWaypoint* waypoint) const {
    ExpectObject(value, where, {"root", "joints", "duration"});
    waypoint->root = ReadRoot(value, where, "root");

    const json& joints = Require(value, where, "joints", json::value_t::array);
    const std::string at_joints = Child(where, "joints");
    if (joints.size() != static_cast<std::size_t>(kNumLimbJoints)) {
      Fail(at_joints, "has " + std::to_string(joints.size()) + " values, expected " +
                          std::to_string(kNumLimbJoints) +
                          " (4 limbs x 7 joints, order of LimbJointName in robot_layout.h)");
    }
    for (int i = 0; i < kNumLimbJoints; ++i) {
      waypoint->joints[i] = Number(joints[i], Element(at_joints, i));
    }
    if (value.contains("duration")) waypoint->duration = Number(value, where, "duration");
  }

  std::string source_;
};

std::string StripExceptionId(const std::string& what) {
  // nlohmann prefixes "[json.exception.parse_error.101] "; the rest carries line and column.
  const std::size_t end = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? what.substr(end + 2)
                                                                            : what;
}

}  // namespace

PathFormatError::PathFormatError(std::string source, std::string field, std::string problem)
    : std::runtime_error(source + ": " + (field.empty() ? "" : field + ": ") + problem),
      source_(std::move(source)),
      field_(std::move(field)),
      problem_(std::move(problem)) {}

json PathToJson(const HybridPath& path) { return ToJsonChecked<json>(path, "<path>"); }

HybridPath PathFromJson(const json& document, const std::string& source) {
  return Reader(source).ReadDocument(document);
}

std::string PathToString(const HybridPath& path) {
  return ToJsonChecked<nlohmann::ordered_json>(path, "<path>").dump(2) + "\n";
}

HybridPath PathFromString(const std::string& text, const std::string& source) {
  json document;
  try {
    document = json::parse(text);
  } catch (const json::exception& error) {
    // parse_error carries line and column; out_of_range (number overflow, e.g. 1e999) names the
    // literal instead.
    throw PathFormatError(source, "", "invalid JSON: " + StripExceptionId(error.what()));
  }
  return PathFromJson(document, source);
}

HybridPath LoadPathFile(const std::string& filename) {
  std::error_code ignored;
  if (std::filesystem::is_directory(filename, ignored)) {
    throw PathFormatError(filename, "", "cannot read: is a directory, expected a JSON file");
  }
  std::ifstream in(filename, std::ios::binary);
  if (!in) {
    throw PathFormatError(filename, "",
                          std::string("cannot open for reading: ") + std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw PathFormatError(filename, "", "read error");
  return PathFromString(text.str(), filename);
}

void SavePathFile(const std::string& filename, const HybridPath& path) {
  // Serialise before opening so an invalid path leaves no half-written file behind.
  const std::string text = ToJsonChecked<nlohmann::ordered_json>(path, filename).dump(2) + "\n";
  std::ofstream out(filename, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw PathFormatError(filename, "",
                          std::string("cannot open for writing: ") + std::strerror(errno));
  }
  out << text;
  out.flush();
  if (!out) throw PathFormatError(filename, "", "write error (disk full?)");
}

}  // namespace hmp::planner
