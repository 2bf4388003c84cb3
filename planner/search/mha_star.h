#pragma once

// Shared Multi-Heuristic A* (SMHA*, Aine et al., "Multi-Heuristic A*", IJRR 2016): one anchor
// search with a consistent heuristic h0 and n inadmissible searches that share g values and
// back pointers. Every queue orders by key(s, i) = g(s) + w1 * h_i(s); the inadmissible queues
// are served round robin while their minimum key is within w2 of the anchor's, otherwise the
// anchor expands. A state is expanded at most once by the anchor and at most once by all
// inadmissible searches together. The solution costs at most w1 * w2 times the optimum (w1 when
// the anchor's termination test fired), which is the bound reported in the statistics.
//
// The paper calls this variant simply MHA*. MrMhaStar generalizes it to several
// representations, each with its own subset of the inadmissible heuristics; MR-MHA* with every
// heuristic enabled for every representation is SMHA*, and that is how this class runs.

#include <vector>

#include "planner/search/graph.h"
#include "planner/search/heuristic.h"
#include "planner/search/mr_mha_star.h"
#include "planner/search/search_algorithm.h"

namespace hmp::planner {

struct MhaStarConfig {
  double w1 = 2.0;  // >= 1, inflates every heuristic in the keys
  double w2 = 2.0;  // >= 1, how far an inadmissible queue may run ahead of the anchor
};

class MhaStar final : public SearchAlgorithm {
 public:
  // Pointers are not owned and must outlive the search; `anchor` must be consistent for the
  // bound to hold. `inadmissible` may be empty (then this is weighted A* with w1). Throws
  // std::invalid_argument for null pointers or weights below 1.
  MhaStar(Graph* graph, Heuristic* anchor, std::vector<Heuristic*> inadmissible,
          MhaStarConfig config = {});

  void Initialize(StateId start) override;
  SearchResult Solve(const SearchBudget& budget) override;
  const SearchStats& stats() const override { return search_.stats(); }

  int num_queues() const { return search_.num_queues(); }

 private:
  MrMhaStar search_;  // every inadmissible heuristic enabled for every representation
  bool initialized_ = false;
};

}  // namespace hmp::planner
