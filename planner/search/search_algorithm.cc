#include "planner/search/search_algorithm.h"

#include <sstream>

namespace hmp::planner {

const char* ToString(SearchStatus status) {
  switch (status) {
    case SearchStatus::kSuccess:
      return "success";
    case SearchStatus::kNoPathExists:
      return "no path exists";
    case SearchStatus::kExpansionLimit:
      return "expansion limit";
    case SearchStatus::kTimeLimit:
      return "time limit";
    case SearchStatus::kStopped:
      return "stopped";
  }
  return "unknown";
}

std::ostream& operator<<(std::ostream& out, SearchStatus status) { return out << ToString(status); }

namespace internal {

BudgetMonitor::BudgetMonitor(const SearchBudget& budget, std::int64_t expansions_at_start)
    : budget_(budget),
      expansions_at_start_(expansions_at_start),
      start_(std::chrono::steady_clock::now()) {}

std::string BudgetMonitor::Describe(SearchStatus status, std::int64_t expansions) const {
  std::ostringstream out;
  out << ToString(status) << " after " << (expansions - expansions_at_start_)
      << " expansions in this call (" << expansions << " in total)";
  if (status == SearchStatus::kExpansionLimit) {
    out << ", max_expansions = " << *budget_.max_expansions;
  } else if (status == SearchStatus::kTimeLimit) {
    out << ", max_seconds = " << *budget_.max_seconds;
  } else if (status == SearchStatus::kStopped) {
    out << ", stop flag set";
  }
  out << "; call Solve() again to continue";
  return out.str();
}

}  // namespace internal
}  // namespace hmp::planner
