#include "planner/egraph/experience_graph.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace hmp::planner {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

// A sole bears load where it rests flat on a support face: this close above it (m), its normal
// this close to vertical (cos 10 degrees). The tracked and fixture motions put soles exactly on
// their faces by IK; a lifted sole is centimetres off.
constexpr double kOnFace = 0.006;
constexpr double kFlat = 0.985;

// Consecutive demonstrated states this close are one discrete state (half the lattice: 1 cm,
// 5 degrees).
constexpr double kSamePosition = 0.005;
constexpr double kSameAngle = 2.5 * M_PI / 180.0;

// m: a free sole this close to a node's is there (as the representation's targets).
constexpr double kAtNode = 0.005;

LimbContacts InferContacts(const std::array<Isometry3d, kNumLimbs>& soles,
                           const WorldModel& world) {
  LimbContacts c;
  for (int l = 0; l < kNumLimbs; ++l) {
    const Vector3d p = soles[l].translation();
    const auto face = world.SupportHeightAt(p.x(), p.y(), 0.0, p.z() + kOnFace);
    c.sole[l] = face && std::abs(p.z() - *face) <= kOnFace && soles[l].linear().col(2).z() >= kFlat;
  }
  return c;
}

bool SameState(const ExperienceNode& a, const ExperienceNode& b) {
  if (a.contacts != b.contacts) return false;
  if ((a.pose.root.translation() - b.pose.root.translation()).norm() > kSamePosition) return false;
  if (Eigen::AngleAxisd(a.pose.root.linear().transpose() * b.pose.root.linear()).angle() >
      kSameAngle) {
    return false;
  }
  return (a.pose.q - b.pose.q).cwiseAbs().maxCoeff() <= kSameAngle;
}

}  // namespace

Isometry3d PlacementFrame(const Isometry3d& sole) {
  Isometry3d f = Isometry3d::Identity();
  f.translation() = sole.translation();
  f.linear() = Eigen::AngleAxisd(HeadingOf(sole.linear()), Vector3d::UnitZ()).toRotationMatrix();
  return f;
}

namespace {

// One discrete state of a demonstration, in the world, with where it came from.
struct DemonstratedState {
  ExperienceNode node;
  std::array<Isometry3d, kNumLimbs> soles;
  std::size_t waypoint = 0;  // the first waypoint it stands for
};

// The waypoints as discrete states (consecutive ones in one cell merged, their times added),
// each with the contacts inferred in `world`.
std::vector<DemonstratedState> Collapse(const std::vector<FullBodyWaypoint>& waypoints,
                                        const WorldModel& world, WholeBody& body) {
  const JointVector head = StandKeyframe().q;
  std::vector<DemonstratedState> states;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    DemonstratedState d;
    d.node.pose.root = ToIsometry(waypoints[i].root);
    d.node.pose.q = JointsOf(waypoints[i], head);
    d.soles = body.Soles(d.node.pose.root, d.node.pose.q);
    d.node.contacts = InferContacts(d.soles, world);
    d.node.duration = i == 0 ? 0.0 : waypoints[i].duration.value_or(0.0);
    d.waypoint = i;
    if (!states.empty() && SameState(states.back().node, d.node)) {
      states.back().node.duration += d.node.duration;
      continue;
    }
    states.push_back(d);
  }
  return states;
}

// The limbs loaded in `now` and not in `before`.
std::vector<int> Placed(const LimbContacts& before, const LimbContacts& now) {
  std::vector<int> placed;
  for (int l = 0; l < kNumLimbs; ++l) {
    if (now.InContact(l) && !before.InContact(l)) placed.push_back(l);
  }
  return placed;
}

}  // namespace

int ExperienceGraph::AddDemonstration(const HybridPath& demo, const WorldModel& world,
                                      const RobotModel& robot, const std::string& source) {
  WholeBody body(robot);
  int added = 0;
  for (std::size_t s = 0; s < demo.segments.size(); ++s) {
    if (demo.segments[s].representation() != Representation::kFullBody) continue;
    const std::vector<DemonstratedState> states =
        Collapse(demo.segments[s].As<FullBodyWaypoint>(), world, body);
    // Cut at every placement of exactly one limb (two at once: no chunk ends there).
    std::size_t start = 0;
    for (std::size_t i = 1; i < states.size(); ++i) {
      const std::vector<int> placed = Placed(states[i - 1].node.contacts, states[i].node.contacts);
      if (placed.empty()) continue;
      if (placed.size() == 1) {
        ExperienceChunk c;
        c.placed = static_cast<Limb>(placed[0]);
        const Isometry3d to_frame = PlacementFrame(states[i].soles[placed[0]]).inverse();
        for (std::size_t k = start; k <= i; ++k) {
          ExperienceNode n = states[k].node;
          n.pose.root = to_frame * n.pose.root;
          if (k == start) n.duration = 0.0;
          c.nodes.push_back(n);
        }
        std::ostringstream where;
        where << source << ", segments[" << s << "].waypoints " << states[start].waypoint << "-"
              << states[i].waypoint;
        c.source = where.str();
        chunks_.push_back(std::move(c));
        ++added;
      }
      start = i;
    }
  }
  return added;
}

int ExperienceGraph::NumNodes() const {
  int n = 0;
  for (const ExperienceChunk& c : chunks_) n += static_cast<int>(c.nodes.size());
  return n;
}

PlacedExperience::PlacedExperience(const ExperienceGraph& graph, FullBodyRepresentation& rep,
                                   const FullBodyState& start, ExperienceOptions options)
    : rep_(rep), options_(options) {
  const From footholds = FromState(start);
  // Whether the node holds every loaded limb but `placed` where the start does.
  auto on_footholds = [&](const Node& n, Limb placed) {
    for (int l = 0; l < kNumLimbs; ++l) {
      if (l == LimbIndex(placed) || !n.state.contacts.InContact(l)) continue;
      if (!start.contacts.InContact(l)) return false;
      if ((n.soles[l] - footholds.soles[l]).norm() > options_.foothold_tolerance) return false;
    }
    return true;
  };
  for (const SoleTarget& t : rep.targets()) {
    const Isometry3d frame = PlacementFrame(t.sole);
    for (std::size_t c = 0; c < graph.chunks().size(); ++c) {
      const ExperienceChunk& chunk = graph.chunks()[c];
      if (chunk.placed != t.limb) continue;
      bool previous_kept = false;
      for (std::size_t i = 0; i < chunk.nodes.size(); ++i) {
        Node n;
        n.state.pose.root = frame * chunk.nodes[i].pose.root;
        n.state.pose.q = chunk.nodes[i].pose.q;
        n.state.contacts = chunk.nodes[i].contacts;
        const auto soles = rep.body().Soles(n.state.pose.root, n.state.pose.q);
        for (int l = 0; l < kNumLimbs; ++l) n.soles[l] = soles[l].translation();
        if (!on_footholds(n, chunk.placed)) {
          ++off_footholds_;
          previous_kept = false;
          continue;
        }
        if (const ValidityReport v = rep.Check(n.state); !v.ok) {  // re-validated in this world
          spdlog::trace("E-graph chunk {} node {} is invalid here: {}", c, i, v.message);
          ++rejected_;
          previous_kept = false;
          continue;
        }
        n.chunk = static_cast<int>(c);
        n.index = static_cast<int>(i);
        n.duration = chunk.nodes[i].duration;
        n.linked = previous_kept;
        nodes_.push_back(n);
        previous_kept = true;
      }
    }
  }
  ComputeDistances();
}

PlacedExperience::From PlacedExperience::FromState(const FullBodyState& s) {
  From f;
  const auto soles = rep_.body().Soles(s.pose.root, s.pose.q);
  for (int l = 0; l < kNumLimbs; ++l) {
    f.soles[l] = soles[l].translation();
    if (s.contacts.InContact(l)) f.lift_shortfall[l] = rep_.LiftShortfall(s, l);
  }
  f.contacts = s.contacts;
  f.root = s.pose.root;
  return f;
}

double PlacedExperience::Estimate(const From& a, const Node& b) const {
  // As FullBodyRepresentation::Heuristic, with b's soles as the targets; at least the time the
  // root needs to get to b's.
  const FullBodyOptions& o = rep_.options();
  double t = 0.0;
  for (int l = 0; l < kNumLimbs; ++l) {
    const bool a_in = a.contacts.InContact(l), b_in = b.state.contacts.InContact(l);
    const double off = (a.soles[l] - b.soles[l]).norm();
    if (a_in && b_in && off <= options_.foothold_tolerance) continue;  // held where it is
    if (!a_in && !b_in && off <= kAtNode) continue;
    t += off / o.effector_speed;
    if (b_in) t += o.contact_time;
    if (a_in) t += o.contact_time + a.lift_shortfall[l] / o.root_speed;
  }
  const double travel =
      (a.root.translation() - b.state.pose.root.translation()).norm() / o.root_speed;
  const double turn =
      std::abs(std::remainder(HeadingOf(a.root.linear()) - HeadingOf(b.state.pose.root.linear()),
                              2.0 * M_PI)) /
      o.turn_speed;
  return std::max({t, travel, turn});
}

void PlacedExperience::ComputeDistances() {
  // Dijkstra from the goal over the placed nodes (dense: every pair joined by eps_E h_G).
  const std::size_t n = nodes_.size();
  std::vector<bool> done(n, false);
  std::vector<From> from;
  for (Node& node : nodes_) {
    node.to_goal = options_.epsilon * rep_.Heuristic(node.state);
    from.push_back(FromState(node.state));
  }
  for (std::size_t round = 0; round < n; ++round) {
    std::size_t b = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (!done[i] && (b == n || nodes_[i].to_goal < nodes_[b].to_goal)) b = i;
    }
    done[b] = true;
    for (std::size_t a = 0; a < n; ++a) {
      if (done[a]) continue;
      double cost = options_.epsilon * Estimate(from[a], nodes_[b]);
      const bool edge = nodes_[b].linked && b == a + 1 && nodes_[b].chunk == nodes_[a].chunk;
      if (edge) cost = std::min(cost, nodes_[b].duration);
      nodes_[a].to_goal = std::min(nodes_[a].to_goal, cost + nodes_[b].to_goal);
    }
  }
}

double PlacedExperience::Heuristic(const FullBodyState& s) {
  double h = options_.epsilon * rep_.Heuristic(s);
  if (nodes_.empty()) return h;
  const From from = FromState(s);
  for (const Node& node : nodes_) {
    h = std::min(h, options_.epsilon * Estimate(from, node) + node.to_goal);
  }
  return h;
}

}  // namespace hmp::planner
