#include "planner/search/search_core.h"

namespace hmp::planner::internal {

SearchResult SearchCore::Finish(Termination termination, double seconds) {
  stats_.seconds += seconds;
  StateId end = termination.end;
  if (end == kInvalidStateId) end = best_.id != kInvalidStateId ? best_.id : start_;
  SearchResult result;
  result.status = termination.status;
  result.message = std::move(termination.message);
  nodes_.ExtractPath(end, &result);
  if (result.status == SearchStatus::kSuccess) {
    stats_.solution_cost = result.cost;
    stats_.suboptimality_bound = termination.bound;
    stats_.terminating_queue = termination.queue;
  }
  result.stats = stats_;
  if (!IsResumable(result.status)) final_result_ = result;
  return result;
}

}  // namespace hmp::planner::internal
