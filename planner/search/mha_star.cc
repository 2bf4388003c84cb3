#include "planner/search/mha_star.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace hmp::planner {
namespace {

// Checks the arguments with MhaStar's messages, then enables every heuristic for every
// representation (an empty list).
std::vector<InadmissibleHeuristic> EnabledEverywhere(const Graph* graph, const Heuristic* anchor,
                                                     std::vector<Heuristic*> inadmissible,
                                                     const MhaStarConfig& config) {
  if (graph == nullptr || anchor == nullptr) {
    throw std::invalid_argument("MhaStar: graph and anchor heuristic must not be null");
  }
  if (!(config.w1 >= 1.0) || !(config.w2 >= 1.0)) {
    throw std::invalid_argument("MhaStar: w1 and w2 must be >= 1, got w1 = " +
                                std::to_string(config.w1) + ", w2 = " + std::to_string(config.w2));
  }
  std::vector<InadmissibleHeuristic> list;
  for (std::size_t i = 0; i < inadmissible.size(); ++i) {
    if (inadmissible[i] == nullptr) {
      throw std::invalid_argument("MhaStar: inadmissible heuristic " + std::to_string(i) +
                                  " is null");
    }
    list.push_back({inadmissible[i], {}});
  }
  return list;
}

}  // namespace

MhaStar::MhaStar(Graph* graph, Heuristic* anchor, std::vector<Heuristic*> inadmissible,
                 MhaStarConfig config)
    : search_(graph, anchor, EnabledEverywhere(graph, anchor, std::move(inadmissible), config),
              MrMhaStarConfig{config.w1, config.w2}) {}

void MhaStar::Initialize(StateId start) {
  search_.Initialize(start);
  initialized_ = true;
}

SearchResult MhaStar::Solve(const SearchBudget& budget) {
  if (!initialized_) throw std::logic_error("MhaStar::Solve: call Initialize(start) first");
  return search_.Solve(budget);
}

}  // namespace hmp::planner
