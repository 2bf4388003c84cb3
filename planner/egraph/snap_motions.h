#pragma once
// The full-body search's moves that use a placed experience graph (paper, Sections "Experience
// Graphs" and "Snap Motions"; Phillips et al. 2012, and the snap motions of the paper's
// multi-representation E-graphs):
//   - edges: from a state on a node, to the next node of its chunk;
//   - shortcuts: from a state on a node, straight to the last node of its chunk before the
//     contacts change (the nodes between as waypoints), one expansion instead of many;
//   - snap motions: adaptive motion primitives from any state to a node with the same contacts
//     (the most promising few by h_G + d_E, within reach): the node's root and free limbs, the
//     limbs in contact kept on this state's footholds by IK.
// A state is "on" a node when an edge, shortcut or snap reached it. Every move keeps the search
// state's own contacts where both ends share them (the demonstration's footholds are only where
// it stood), is checked like every other move (collision along the way, stability, the tunnel)
// and costs real time: the demonstration's for edges and shortcuts, the slowest part of the body
// at the representation's speeds for snaps.
//
// Not thread-safe (shares the representation's scratch).

#include <unordered_map>
#include <vector>

#include "planner/egraph/experience_graph.h"

namespace hmp::planner {

class SnapMotions {
 public:
  SnapMotions(PlacedExperience& placed, FullBodyRepresentation& rep);

  // Appends the graph's moves from `s` to `out`.
  void Moves(const FullBodyState& s, std::vector<FullBodyMove>* out);

  int snaps_tried() const { return snaps_tried_; }

 private:
  // The node's state with `s`'s head (the moves hold `s`'s shared contacts by IK on top).
  FullBodyState NodeState(const FullBodyState& s, int node) const;
  void Along(const FullBodyState& s, int node, std::vector<FullBodyMove>* out);
  void Snaps(const FullBodyState& s, int on, std::vector<FullBodyMove>* out);
  // Offers the move and remembers that its end is on `node`.
  void Offer(const FullBodyState& from, FullBodyState to, int node, FullBodyPrimitive p,
             double cost, std::string label, std::vector<FullBodyMove>* out,
             std::vector<BodyPose> via = {}, std::vector<double> durations = {});

  PlacedExperience& placed_;
  FullBodyRepresentation& rep_;
  std::unordered_map<FullBodyRepresentation::Key, int, FullBodyRepresentation::KeyHash> on_;
  int snaps_tried_ = 0;
};

}  // namespace hmp::planner
