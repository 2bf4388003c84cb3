#include "planner/egraph/snap_motions.h"

#include <algorithm>
#include <string>

namespace hmp::planner {
namespace {

std::string NodeName(const PlacedExperience::Node& n) {
  return "chunk " + std::to_string(n.chunk) + " node " + std::to_string(n.index);
}

}  // namespace

SnapMotions::SnapMotions(PlacedExperience& placed, FullBodyRepresentation& rep)
    : placed_(placed), rep_(rep) {
  // A search state in a node's lattice cell is on it (the E-graph's own membership test).
  for (int i = 0; i < static_cast<int>(placed_.nodes().size()); ++i) {
    on_.emplace(rep_.KeyOf(placed_.nodes()[i].state), i);
  }
}

FullBodyState SnapMotions::NodeState(const FullBodyState& s, int node) const {
  FullBodyState to = placed_.nodes()[node].state;
  // The head is not planned: it stays as it is.
  to.pose.q.tail(to.pose.q.size() - kNumLimbJoints) =
      s.pose.q.tail(s.pose.q.size() - kNumLimbJoints);
  return to;
}

void SnapMotions::Offer(const FullBodyState& from, FullBodyState to, int node, FullBodyPrimitive p,
                        double cost, std::string label, std::vector<FullBodyMove>* out,
                        std::vector<BodyPose> via, std::vector<double> durations) {
  std::optional<FullBodyMove> m =
      rep_.Reach(from, std::move(to), p, cost, std::move(label), nullptr, std::move(via));
  if (!m) return;
  m->durations = std::move(durations);
  on_[rep_.KeyOf(m->to)] = node;
  out->push_back(std::move(*m));
}

void SnapMotions::Along(const FullBodyState& s, int node, std::vector<FullBodyMove>* out) {
  const auto& nodes = placed_.nodes();
  const int next = node + 1;
  if (next >= static_cast<int>(nodes.size()) || !nodes[next].linked) return;
  Offer(s, NodeState(s, next), next, FullBodyPrimitive::kExperience, nodes[next].duration,
        "egraph edge to " + NodeName(nodes[next]), out);
  // The shortcut: on to the last node before the contacts change.
  int last = next;
  while (last + 1 < static_cast<int>(nodes.size()) && nodes[last + 1].linked &&
         nodes[last + 1].state.contacts == s.contacts) {
    ++last;
  }
  if (last <= next || nodes[next].state.contacts != s.contacts) return;
  std::vector<BodyPose> via;
  std::vector<double> durations;
  for (int k = next; k < last; ++k) {
    FullBodyState v = NodeState(s, k);
    if (!rep_.HoldShared(s, &v)) return;
    via.push_back(v.pose);
    durations.push_back(nodes[k].duration);
  }
  durations.push_back(nodes[last].duration);
  double cost = 0.0;
  for (double d : durations) cost += d;
  Offer(s, NodeState(s, last), last, FullBodyPrimitive::kExperience, cost,
        "egraph shortcut to " + NodeName(nodes[last]), out, std::move(via), std::move(durations));
}

void SnapMotions::Snaps(const FullBodyState& s, int on, std::vector<FullBodyMove>* out) {
  const auto& nodes = placed_.nodes();
  const PlacedExperience::From from = placed_.FromState(s);
  const double eps = placed_.options().epsilon;
  std::vector<std::pair<double, int>> candidates;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i) {
    if (i == on || nodes[i].state.contacts != s.contacts) continue;
    const double reach =
        (nodes[i].state.pose.root.translation() - s.pose.root.translation()).norm();
    if (reach > placed_.options().snap_reach) continue;
    candidates.push_back({eps * placed_.Estimate(from, nodes[i]) + nodes[i].to_goal, i});
  }
  const std::size_t n = std::min<std::size_t>(candidates.size(), placed_.options().snaps_per_state);
  std::partial_sort(candidates.begin(), candidates.begin() + n, candidates.end());
  for (std::size_t k = 0; k < n; ++k) {
    const int i = candidates[k].second;
    FullBodyState to = NodeState(s, i);
    if (!rep_.HoldShared(s, &to)) continue;  // the cost is that of the held pose
    ++snaps_tried_;
    const double cost = rep_.MoveTime(s.pose, to.pose);
    Offer(s, std::move(to), i, FullBodyPrimitive::kSnap, cost, "snap to " + NodeName(nodes[i]),
          out);
  }
}

void SnapMotions::Moves(const FullBodyState& s, std::vector<FullBodyMove>* out) {
  const auto it = on_.find(rep_.KeyOf(s));
  const int on = it == on_.end() ? -1 : it->second;
  if (on >= 0) Along(s, on, out);
  if (placed_.options().snap_motions) Snaps(s, on, out);
}

}  // namespace hmp::planner
