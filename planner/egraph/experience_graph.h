#pragma once
// Experience graphs (paper, Section "Experience Graphs"; Phillips et al., "E-Graphs:
// Bootstrapping Planning with Experience Graphs", RSS 2012) for the full-body search of tracking.
//
// A demonstration is a full-body path in the hybrid path format (a fixture, or a tracked path that
// executed in physics: `hmp execute --save-demo`). It is collapsed to discrete full-body states
// (one per 1 cm / 5 degree lattice cell, consecutive repeats merged) and cut into chunks, one per
// limb placement: from where the last limb was set down to where the next one is (the stair
// steps, a hand put down in a kneel). Each chunk is stored relative to its placement, the landed
// sole's frame (position and heading, z up), so that a step demonstrated on one stair is reused
// on another at any position and heading. Which limbs bear load is inferred from the
// demonstration's world: a sole resting flat on a support face. Hooks are not inferred (no
// ladder demonstrations yet).
//
// At query time (PlacedExperience) the chunks whose placed limb is one of the search's targets
// are put onto those targets, each node checked against the query's footholds (the limbs it holds
// loaded other than the placed one where the search's start has them) and re-validated against
// the query's world (collision, stability, the tunnel), and the E-graph heuristic h^E computed
// over what survives:
//   h^E(s) = min( eps_E h(s), min_e [ eps_E h_G(s, e) + d_E(e) ] ),
//   d_E(e) = min( eps_E h(e), c_E(e, e') + d_E(e'), eps_E h_G(e, e'') + d_E(e'') )
// (Dijkstra over the placed nodes): the cheapest way to the goal mixing demonstrated edges at
// their cost with ordinary moves at eps_E times the underlying heuristic h (the
// representation's, to the targets) or the same heuristic from state to node (h_G). Above
// eps_E = 1 the search is drawn to where the graph is cheaper than eps_E times h. The moves that
// use the graph (its edges, shortcuts, snap motions) are planner/egraph/snap_motions.h's.

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/fullbody/fullbody_representation.h"

namespace hmp::planner {

class ExperienceGraphError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One state of a demonstration, relative to its chunk's placement frame.
struct ExperienceNode {
  BodyPose pose;  // root relative to the placement frame; joints as demonstrated
  LimbContacts contacts;
  double duration = 0.0;  // s, the demonstration's time from the previous node (0 for the first)
};

// From the state after one limb placement to the next placement (inclusive), in the frame of
// that next placement.
struct ExperienceChunk {
  Limb placed = Limb::kLeftLeg;  // loaded at the last node, free before
  std::vector<ExperienceNode> nodes;
  std::string source;  // e.g. "tests/data/paths/stairs_up.json, waypoints 12-19"
};

class ExperienceGraph {
 public:
  // Adds a demonstration's full-body segments (other segments are skipped: they are executed by
  // their own controllers and need no search). Contacts are inferred in `world`, the world the
  // demonstration ran in. Returns the number of chunks added.
  int AddDemonstration(const HybridPath& demo, const WorldModel& world, const RobotModel& robot,
                       const std::string& source);

  const std::vector<ExperienceChunk>& chunks() const { return chunks_; }
  int NumNodes() const;
  bool empty() const { return chunks_.empty(); }

  // "format": "hmp.experience_graph", "version": 1. FromJson throws ExperienceGraphError naming
  // the field ("chunks[2].nodes[4].joints: ...") on malformed input.
  nlohmann::json ToJson() const;
  static ExperienceGraph FromJson(const nlohmann::json& j, const std::string& source = "<json>");
  static ExperienceGraph Load(const std::string& filename);
  void Save(const std::string& filename) const;

 private:
  std::vector<ExperienceChunk> chunks_;
};

struct ExperienceOptions {
  double epsilon = 5.0;  // eps_E: the inflation of moves off the graph in h^E (>= 1)
  bool snap_motions = true;
  int snaps_per_state = 3;   // snap motions offered from one state, to the most promising nodes
  double snap_reach = 0.25;  // m, a snap moves the root at most this far
  // m: a node is kept only where each limb it holds loaded (but the one its chunk places) is
  // loaded in the search's start this close to where the node has it. A step demonstrated from
  // other footholds than the query's is no way to go: its body leans over soles that are not
  // there.
  double foothold_tolerance = 0.05;
};

// The graph put onto one search's targets (world frame), re-validated, with d_E.
class PlacedExperience {
 public:
  struct Node {
    FullBodyState state;  // world frame
    std::array<Eigen::Vector3d, kNumLimbs> soles;
    int chunk = 0, index = 0;  // in ExperienceGraph::chunks()
    double duration = 0.0;     // s, the demonstrated edge from the previous node of its chunk
    bool linked = false;       // that edge exists here (the previous node also survived)
    double to_goal = 0.0;      // d_E
  };
  // What h_G needs of the state it starts from.
  struct From {
    std::array<Eigen::Vector3d, kNumLimbs> soles;
    LimbContacts contacts;
    Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
    std::array<double, kNumLimbs> lift_shortfall{};  // m, LiftShortfall of each loaded limb
  };
  From FromState(const FullBodyState& s);

  // Placed on rep.targets(), for a search from `start`.
  PlacedExperience(const ExperienceGraph& graph, FullBodyRepresentation& rep,
                   const FullBodyState& start, ExperienceOptions options = {});

  const std::vector<Node>& nodes() const { return nodes_; }
  const ExperienceOptions& options() const { return options_; }
  int rejected() const { return rejected_; }            // nodes invalid in this world
  int off_footholds() const { return off_footholds_; }  // nodes on other footholds than start's

  // h^E(s) (seconds, before the search's own weight).
  double Heuristic(const FullBodyState& s);
  // h_G from a to node b: the representation's heuristic with b's soles as the targets (a limb
  // loaded at both ends, within the foothold tolerance, is held where it is: the moves reach b's
  // partial state), so that h_G to the node that stands on the targets is h; and at least the
  // time the root needs to get to b's.
  double Estimate(const From& a, const Node& b) const;

 private:
  void ComputeDistances();

  FullBodyRepresentation& rep_;
  ExperienceOptions options_;
  std::vector<Node> nodes_;
  int rejected_ = 0;
  int off_footholds_ = 0;
};

// The frame a chunk is stored in: at the sole's position, turned by its heading, z up.
Eigen::Isometry3d PlacementFrame(const Eigen::Isometry3d& sole);

}  // namespace hmp::planner
