#include "planner/interleave/interleave.h"

#include <utility>

namespace hmp::planner {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

void PathHandover::Give(std::vector<Segment> pieces, std::optional<PathMetadata> metadata) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (Segment& s : pieces) pending_.pieces.push_back(std::move(s));
    if (metadata) pending_.metadata = std::move(metadata);
  }
  changed_.notify_all();
}

void PathHandover::Finish(PlanStatus status, std::string message) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished_) return;  // the first end stands (Join() finishes too, as a fallback)
    finished_ = true;
    status_ = status;
    message_ = std::move(message);
  }
  changed_.notify_all();
}

PathHandover::Delivery PathHandover::Take() {
  std::lock_guard<std::mutex> lock(mutex_);
  Delivery out = std::move(pending_);
  pending_ = {};
  return out;
}

bool PathHandover::Wait(double timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, std::chrono::duration<double>(timeout), [&] {
    return finished_ || !pending_.pieces.empty() || pending_.metadata.has_value();
  });
}

bool PathHandover::finished() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return finished_;
}

PlanStatus PathHandover::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

std::string PathHandover::message() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return message_;
}

std::vector<Segment> PiecesSince(const HybridPath& path, std::size_t* segment,
                                 std::size_t* waypoints) {
  std::vector<Segment> out;
  for (std::size_t s = *segment; s < path.segments.size(); ++s) {
    const Segment& from = path.segments[s];
    const std::size_t skip = s == *segment ? *waypoints : 0;
    if (from.size() > skip) {
      Segment piece;
      piece.executable = from.executable;
      std::visit(
          [&](const auto& list) {
            using List = std::decay_t<decltype(list)>;
            piece.waypoints = List(list.begin() + static_cast<std::ptrdiff_t>(skip), list.end());
          },
          from.waypoints);
      out.push_back(std::move(piece));
    }
  }
  if (!path.segments.empty()) {
    *segment = path.segments.size() - 1;
    *waypoints = path.segments.back().size();
  }
  return out;
}

InterleavedPlanner::InterleavedPlanner(const AdaptivePlanner& planner, const RobotModel& robot,
                                       const WorldModel& world, InterleaveOptions options)
    : planner_(planner), robot_(robot), world_(world), options_(std::move(options)) {
  options_.planner.stop_flag = &stop_;
}

InterleavedPlanner::~InterleavedPlanner() { Join(); }

void InterleavedPlanner::Start(const PlanQuery& query) {
  if (thread_.joinable()) return;
  start_ = std::chrono::steady_clock::now();
  thread_ = std::thread(&InterleavedPlanner::Run, this, query);
}

void InterleavedPlanner::Join() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  handover_.Finish(PlanStatus::kTimeLimit, "stopped before the plan was complete");
}

void InterleavedPlanner::Run(PlanQuery query) {
  InterleaveStats& st = stats_;
  auto finish = [&](PlanStatus status, const std::string& message) {
    st.status = status;
    st.message = message;
    st.planner_time = SecondsSince(start_);
    handover_.Finish(status, message);
  };
  try {
    PlannerOptions low = options_.planner;
    low.phase = PlanPhase::kLow;
    st.phase1 = planner_.Plan(query, low);
    st.phase1_time = SecondsSince(start_);
    if (!st.phase1.ok()) return finish(st.phase1.status, st.phase1.message);

    const auto track_start = std::chrono::steady_clock::now();
    IncrementalTracker tracker(st.phase1.path, world_, robot_, options_.planner.tracking);
    std::size_t segment = 0, waypoints = 0;
    bool first = true;
    auto last_handover = track_start;
    while (!tracker.done()) {
      if (stop_) return finish(PlanStatus::kTimeLimit, "stopped while tracking");
      tracker.TrackNext();
      ++st.tracked_segments;
      const TrackingResult& r = tracker.result();
      const bool failed = tracker.done() && !r.ok();
      // Hand over at the lookahead (and whatever was tracked before a failure: it is executable
      // and the executor decides whether to run it).
      if (tracker.done() || SecondsSince(last_handover) >= options_.lookahead) {
        std::vector<Segment> pieces = PiecesSince(r.path, &segment, &waypoints);
        if (!pieces.empty() || first) {
          std::optional<PathMetadata> metadata;
          if (first) {
            metadata = r.path.metadata;
            metadata->planner_info["planner"] = "mr_mha_star phase 1 + interleaved tracking";
          }
          handover_.Give(std::move(pieces), std::move(metadata));
          st.handover_times.push_back(SecondsSince(start_));
          first = false;
          last_handover = std::chrono::steady_clock::now();
        }
      }
      if (failed) {
        st.path = r.path;
        st.tracking_time = SecondsSince(track_start);
        return finish(PlanStatus::kTrackingFailed,
                      std::string("tracking ") + ToString(r.status) + ": " + r.message);
      }
    }
    st.path = tracker.result().path;
    st.path.metadata.planner_info["planner"] = "mr_mha_star phase 1 + interleaved tracking";
    st.tracking_time = SecondsSince(track_start);
    finish(PlanStatus::kSuccess, st.phase1.message);
  } catch (const std::exception& e) {
    // Never let an exception escape the thread (std::terminate); the executor reads it as a
    // failed plan.
    finish(PlanStatus::kInvalidWorld, std::string("planner thread: ") + e.what());
  }
}

}  // namespace hmp::planner
