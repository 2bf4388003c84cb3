#pragma once

// What every search in planner/search shares: budgets, status, result, statistics, and the
// resumable Initialize()/Solve() interface that the adaptive planner (plan/track iterations) and
// interleaved planning (lookahead-bounded tracking) drive.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "planner/search/graph.h"

namespace hmp::planner {

// Limits for one Solve() call; unset members do not limit. Budgets count from the start of the
// call, so a resumed search gets a fresh budget each call.
struct SearchBudget {
  std::optional<std::int64_t> max_expansions;
  std::optional<double> max_seconds;  // wall clock
  // Polled once per expansion; the search stops when it reads true. Not owned.
  const std::atomic<bool>* stop_flag = nullptr;
};

enum class SearchStatus {
  kSuccess,         // path to a goal state found; `path` is the solution
  kNoPathExists,    // open lists exhausted without reaching a goal
  kExpansionLimit,  // budget.max_expansions reached; Solve() again to continue
  kTimeLimit,       // budget.max_seconds reached; Solve() again to continue
  kStopped,         // budget.stop_flag was set; Solve() again to continue
};

const char* ToString(SearchStatus status);
std::ostream& operator<<(std::ostream& out, SearchStatus status);

// True for statuses after which Solve() can continue the same search.
inline bool IsResumable(SearchStatus status) {
  return status == SearchStatus::kExpansionLimit || status == SearchStatus::kTimeLimit ||
         status == SearchStatus::kStopped;
}

// Cumulative since the last Initialize(). Queue 0 is the anchor (the only queue of weighted A*);
// queue i >= 1 is the i-th inadmissible heuristic.
struct SearchStats {
  std::int64_t expansions = 0;
  std::vector<std::int64_t> expansions_per_representation;
  std::vector<std::int64_t> expansions_per_queue;
  // [queue][representation]: insertions plus key updates of states of that representation into
  // that queue. MR-MHA* promises zeros wherever the queue's heuristic is disabled for the
  // representation.
  std::vector<std::vector<std::int64_t>> queue_insertions;
  std::int64_t generated = 0;  // distinct states seen, the start included
  double seconds = 0.0;        // wall time spent inside Solve()
  double solution_cost = std::numeric_limits<double>::infinity();
  // Factor by which solution_cost may exceed the optimum, valid with a consistent anchor
  // heuristic; +infinity until a solution is found.
  double suboptimality_bound = std::numeric_limits<double>::infinity();
  int terminating_queue = -1;  // queue whose termination test returned the solution
};

struct SearchResult {
  SearchStatus status = SearchStatus::kNoPathExists;
  std::string message;
  // On kSuccess the solution from the start to a goal state. Otherwise the partial path to the
  // best state so far: the expanded state with the lowest anchor heuristic, ties broken by lower
  // g (the start if nothing was expanded). Interleaved planning executes this.
  std::vector<StateId> path;
  std::vector<int> actions;  // action_id of each edge, path.size() - 1 entries
  double cost = std::numeric_limits<double>::infinity();  // sum of edge costs along `path`
  SearchStats stats;

  bool ok() const { return status == SearchStatus::kSuccess; }
};

class SearchAlgorithm {
 public:
  SearchAlgorithm() = default;
  // Searches hold pointers into their own storage; copying them would alias it.
  SearchAlgorithm(const SearchAlgorithm&) = delete;
  SearchAlgorithm& operator=(const SearchAlgorithm&) = delete;
  virtual ~SearchAlgorithm() = default;

  // Forgets any previous search (states, queues, statistics) and starts a new one from `start`.
  // Also the way to restart after the graph or the heuristics changed.
  virtual void Initialize(StateId start) = 0;

  // Searches until a solution, exhaustion or the budget. After a resumable status a further
  // call continues exactly where the last one stopped, so budgeted calls in sequence expand the
  // same states as one unbudgeted call. After kSuccess or kNoPathExists it returns that result
  // again. Throws std::logic_error without a prior Initialize().
  virtual SearchResult Solve(const SearchBudget& budget) = 0;

  virtual const SearchStats& stats() const = 0;
};

namespace internal {

// Checks a SearchBudget during one Solve() call.
class BudgetMonitor {
 public:
  BudgetMonitor(const SearchBudget& budget, std::int64_t expansions_at_start);

  // nullopt while within budget, else the status to stop with. `expansions` is the search's
  // cumulative count.
  std::optional<SearchStatus> Check(std::int64_t expansions) const {
    if (budget_.stop_flag != nullptr && budget_.stop_flag->load(std::memory_order_relaxed)) {
      return SearchStatus::kStopped;
    }
    if (budget_.max_expansions && expansions - expansions_at_start_ >= *budget_.max_expansions) {
      return SearchStatus::kExpansionLimit;
    }
    if (budget_.max_seconds && ElapsedSeconds() >= *budget_.max_seconds) {
      return SearchStatus::kTimeLimit;
    }
    return std::nullopt;
  }

  double ElapsedSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  // Message for a budget stop, e.g. "expansion limit: 100 expansions in this call".
  std::string Describe(SearchStatus status, std::int64_t expansions) const;

 private:
  SearchBudget budget_;
  std::int64_t expansions_at_start_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace internal
}  // namespace hmp::planner
