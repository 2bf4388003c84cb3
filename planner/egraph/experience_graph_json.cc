// The experience graph's file format, "hmp.experience_graph" version 1 (docs/planner.md,
// "Experience graphs"): chunks of full-body nodes, each node's root relative to its chunk's
// placement frame. Kept apart from the graph's construction and use so that the reader is
// fuzzed on its own (tests/fuzz/fuzz_experience_graph.cc).

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "planner/egraph/experience_graph.h"
#include "planner/fullbody/whole_body_motion.h"

namespace hmp::planner {
namespace {

using Eigen::Vector3d;
using nlohmann::json;

constexpr const char* kFormatName = "hmp.experience_graph";
constexpr int kFormatVersion = 1;

// JSON field access with the field's path in every error.
[[noreturn]] void Bad(const std::string& source, const std::string& field, const std::string& why) {
  throw ExperienceGraphError(source + ": " + field + ": " + why);
}
const json& Field(const json& j, const char* key, const std::string& source,
                  const std::string& at) {
  if (!j.is_object() || !j.contains(key)) Bad(source, at + key, "missing required field");
  return j.at(key);
}
// A finite number within [lo, hi] (the range named in the error).
double Number(const json& j, const std::string& source, const std::string& field, double lo,
              double hi) {
  if (!j.is_number()) Bad(source, field, "not a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) Bad(source, field, "not a finite number");
  if (v < lo || v > hi) {
    std::ostringstream why;
    why << v << " is outside [" << lo << ", " << hi << "]";
    Bad(source, field, why.str());
  }
  return v;
}

// The sensible ranges of a node: its root within 10 m of the sole its chunk places (a chunk is
// one limb placement: its root stays within a body length), angles within a turn either way,
// and a demonstrated edge shorter than a minute.
constexpr double kMaxRootOffset = 10.0;   // m
constexpr double kMaxAngle = 2.0 * M_PI;  // rad
constexpr double kMaxDuration = 60.0;     // s

int LimbNamed(const json& j, const std::string& source, const std::string& field) {
  if (j.is_string()) {
    for (int l = 0; l < kNumLimbs; ++l) {
      if (j.get<std::string>() == kLimbNames[l]) return l;
    }
  }
  Bad(source, field, "not a limb name (left_leg, right_leg, left_arm, right_arm)");
}

json LimbList(const std::array<bool, kNumLimbs>& on) {
  json list = json::array();
  for (int l = 0; l < kNumLimbs; ++l) {
    if (on[l]) list.push_back(kLimbNames[l]);
  }
  return list;
}
std::array<bool, kNumLimbs> LimbsFrom(const json& j, const std::string& source,
                                      const std::string& field) {
  if (!j.is_array()) Bad(source, field, "not a list of limb names");
  std::array<bool, kNumLimbs> on{};
  for (std::size_t i = 0; i < j.size(); ++i) {
    on[LimbNamed(j[i], source, field + "[" + std::to_string(i) + "]")] = true;
  }
  return on;
}

}  // namespace

json ExperienceGraph::ToJson() const {
  json chunks = json::array();
  for (const ExperienceChunk& c : chunks_) {
    json nodes = json::array();
    for (const ExperienceNode& n : c.nodes) {
      const RootPose r = ToRootPose(n.pose.root);
      json joints = json::array();
      for (int i = 0; i < kNumLimbJoints; ++i) joints.push_back(n.pose.q[i]);
      nodes.push_back({{"root", {r.x, r.y, r.z, r.roll, r.pitch, r.yaw}},
                       {"joints", joints},
                       {"soles", LimbList(n.contacts.sole)},
                       {"hooks", LimbList(n.contacts.hook)},
                       {"duration", n.duration}});
    }
    chunks.push_back(
        {{"placed", kLimbNames[LimbIndex(c.placed)]}, {"source", c.source}, {"nodes", nodes}});
  }
  return {{"format", kFormatName}, {"version", kFormatVersion}, {"chunks", chunks}};
}

ExperienceGraph ExperienceGraph::FromJson(const json& j, const std::string& source) {
  const json& format = Field(j, "format", source, "");
  if (format != kFormatName) Bad(source, "format", std::string("not \"") + kFormatName + "\"");
  if (Field(j, "version", source, "") != kFormatVersion) {
    Bad(source, "version", "not " + std::to_string(kFormatVersion));
  }
  const json& chunks = Field(j, "chunks", source, "");
  if (!chunks.is_array()) Bad(source, "chunks", "not a list");
  ExperienceGraph g;
  const JointVector head = StandKeyframe().q;
  for (std::size_t ci = 0; ci < chunks.size(); ++ci) {
    const std::string at = "chunks[" + std::to_string(ci) + "].";
    ExperienceChunk c;
    c.placed = static_cast<Limb>(
        LimbNamed(Field(chunks[ci], "placed", source, at), source, at + "placed"));
    if (chunks[ci].contains("source") && chunks[ci]["source"].is_string()) {
      c.source = chunks[ci]["source"].get<std::string>();
    }
    const json& nodes = Field(chunks[ci], "nodes", source, at);
    if (!nodes.is_array() || nodes.size() < 2) Bad(source, at + "nodes", "not a list of 2 or more");
    for (std::size_t ni = 0; ni < nodes.size(); ++ni) {
      const std::string nat = at + "nodes[" + std::to_string(ni) + "].";
      ExperienceNode n;
      const json& root = Field(nodes[ni], "root", source, nat);
      if (!root.is_array() || root.size() != 6) Bad(source, nat + "root", "not 6 numbers");
      double r[6];
      for (int k = 0; k < 6; ++k) {
        const double limit = k < 3 ? kMaxRootOffset : kMaxAngle;
        r[k] = Number(root[k], source, nat + "root[" + std::to_string(k) + "]", -limit, limit);
      }
      n.pose.root = PoseFromRpy(Vector3d(r[0], r[1], r[2]), r[3], r[4], r[5]);
      const json& joints = Field(nodes[ni], "joints", source, nat);
      if (!joints.is_array() || joints.size() != kNumLimbJoints) {
        Bad(source, nat + "joints", "not " + std::to_string(kNumLimbJoints) + " numbers");
      }
      n.pose.q = head;
      for (int k = 0; k < kNumLimbJoints; ++k) {
        n.pose.q[k] = Number(joints[k], source, nat + "joints[" + std::to_string(k) + "]",
                             -kMaxAngle, kMaxAngle);
      }
      n.contacts.sole = LimbsFrom(Field(nodes[ni], "soles", source, nat), source, nat + "soles");
      n.contacts.hook = LimbsFrom(Field(nodes[ni], "hooks", source, nat), source, nat + "hooks");
      n.duration = Number(Field(nodes[ni], "duration", source, nat), source, nat + "duration", 0.0,
                          kMaxDuration);
      c.nodes.push_back(n);
    }
    if (!c.nodes.back().contacts.InContact(LimbIndex(c.placed)) ||
        c.nodes[c.nodes.size() - 2].contacts.InContact(LimbIndex(c.placed))) {
      Bad(source, at + "placed", "the limb is not placed by the chunk's last node");
    }
    g.chunks_.push_back(std::move(c));
  }
  return g;
}

ExperienceGraph ExperienceGraph::Load(const std::string& filename) {
  std::ifstream in(filename);
  if (!in) throw ExperienceGraphError(filename + ": cannot open");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw ExperienceGraphError(filename + ": not JSON: " + e.what());
  }
  return FromJson(j, filename);
}

void ExperienceGraph::Save(const std::string& filename) const {
  std::ofstream out(filename);
  if (!out) throw ExperienceGraphError(filename + ": cannot write");
  out << ToJson().dump(1) << "\n";
}

}  // namespace hmp::planner
