#include "controllers/meta_controller.h"

#include <utility>

namespace hmp::controllers {

using planner::Representation;
using planner::Segment;

const char* ToString(MetaStatus status) {
  switch (status) {
    case MetaStatus::kIdle:
      return "idle";
    case MetaStatus::kRunning:
      return "running";
    case MetaStatus::kSucceeded:
      return "succeeded";
    case MetaStatus::kFailed:
      return "failed";
  }
  return "?";
}

const char* ToString(ControllerStatus status) {
  switch (status) {
    case ControllerStatus::kRunning:
      return "running";
    case ControllerStatus::kSucceeded:
      return "succeeded";
    case ControllerStatus::kFailed:
      return "failed";
  }
  return "?";
}

void MetaController::Register(std::shared_ptr<SegmentController> controller) {
  const Representation r = controller->Handles();
  controllers_[r] = std::move(controller);
}

void MetaController::RegisterValidator(Representation representation, SegmentValidator validator) {
  validators_[representation] = std::move(validator);
}

bool MetaController::Handles(Representation representation) const {
  return controllers_.count(representation) > 0;
}

ControllerResult MetaController::CheckSegment(const Segment& segment,
                                              const std::string& where) const {
  const char* mode = planner::ToString(segment.representation());
  if (segment.empty()) {
    return ControllerResult::Failed(reason::kInvalidSegment, where + ": empty " + mode +
                                                                 " segment (give it waypoints or "
                                                                 "leave it out)");
  }
  if (!segment.executable) {
    return ControllerResult::Failed(
        reason::kInvalidSegment,
        where + ": " + mode +
            " segment is not executable (a planner-internal step: phase 2 must replace it by "
            "full-body motion)");
  }
  if (!Handles(segment.representation())) {
    return ControllerResult::Failed(reason::kInvalidSegment,
                                    where + ": no controller registered for " + mode + " segments");
  }
  auto v = validators_.find(segment.representation());
  if (v != validators_.end()) {
    ControllerResult r = v->second(segment);
    if (r.status == ControllerStatus::kFailed) {
      r.message = where + ": " + r.message;
      return r;
    }
  }
  return ControllerResult::Succeeded();
}

ControllerResult MetaController::Fail(ControllerResult result) {
  status_ = MetaStatus::kFailed;
  final_ = result;
  running_ = false;
  queue_.clear();
  return result;
}

void MetaController::Enqueue(const Segment& segment) {
  if (!queue_.empty() && queue_.back().representation() == segment.representation()) {
    planner::HybridPath merge;
    merge.segments.push_back(std::move(queue_.back()));
    merge.AppendSegment(segment);
    queue_.back() = std::move(merge.segments.front());
    return;
  }
  queue_.push_back(segment);
}

ControllerResult MetaController::Start(const planner::HybridPath& path) {
  queue_.clear();
  reports_.clear();
  running_ = false;
  final_ = {};
  if (path.segments.empty()) {
    return Fail(
        ControllerResult::Failed(reason::kInvalidSegment, "empty path: no segments to execute"));
  }
  const planner::PathStatus valid = planner::ValidatePath(path);
  if (!valid.ok()) {
    return Fail(ControllerResult::Failed(reason::kInvalidSegment, valid.message()));
  }
  for (size_t i = 0; i < path.segments.size(); ++i) {
    const std::string where = "segments[" + std::to_string(i) + "]";
    ControllerResult r = CheckSegment(path.segments[i], where);
    if (r.status != ControllerStatus::kFailed && i > 0 && hand_over_) {
      r = hand_over_(path.segments[i - 1], path.segments[i]);
      if (r.status == ControllerStatus::kFailed) r.message = where + ": " + r.message;
    }
    if (r.status == ControllerStatus::kFailed) return Fail(std::move(r));
  }
  for (const Segment& s : path.segments) Enqueue(s);
  last_queued_ = path.segments.back();
  status_ = MetaStatus::kRunning;
  return ControllerResult::Running();
}

ControllerResult MetaController::Append(const Segment& segment) {
  if (status_ == MetaStatus::kFailed) {
    return ControllerResult::Failed(
        reason::kInvalidSegment, "append refused: the run already stopped (" + final_.reason + ")");
  }
  planner::HybridPath one;
  one.segments.push_back(segment);
  const std::string where = "appended[" + std::to_string(appended_segments_) + "]";
  const planner::PathStatus valid = planner::ValidatePath(one);
  if (!valid.ok()) {
    return ControllerResult::Failed(reason::kInvalidSegment, where + ": " + valid.message());
  }
  ControllerResult check = CheckSegment(segment, where);
  if (check.status != ControllerStatus::kFailed && last_queued_ && hand_over_) {
    check = hand_over_(*last_queued_, segment);
    if (check.status == ControllerStatus::kFailed) check.message = where + ": " + check.message;
  }
  if (check.status == ControllerStatus::kFailed) return check;
  last_queued_ = segment;
  ++appended_segments_;
  if (queue_.empty() && running_ && running_representation_ == segment.representation()) {
    // Extends the segment that is being executed: its controller must take the waypoints.
    ControllerResult r = controllers_.at(segment.representation())->Append(segment);
    if (r.status == ControllerStatus::kFailed) {
      r.message = where + ": " + r.message;
      return r;
    }
    reports_.back().waypoints += static_cast<int>(segment.size());
  } else {
    Enqueue(segment);
    TellWhetherLast();
  }
  if (status_ != MetaStatus::kRunning) status_ = MetaStatus::kRunning;
  return ControllerResult::Running();
}

void MetaController::SetMoreComing(bool more_coming) {
  if (more_coming == more_coming_) return;
  more_coming_ = more_coming;
  TellWhetherLast();
}

void MetaController::TellWhetherLast() {
  if (!running_) return;
  controllers_.at(running_representation_)->SetLastSegment(queue_.empty() && !more_coming_);
}

ControllerResult MetaController::AppendPath(const planner::HybridPath& path) {
  for (const Segment& s : path.segments) {
    ControllerResult r = Append(s);
    if (r.status == ControllerStatus::kFailed) return r;
  }
  return ControllerResult::Running();
}

ControllerResult MetaController::Tick(RobotInterface& robot) {
  if (status_ == MetaStatus::kFailed) return final_;
  if (status_ == MetaStatus::kSucceeded || status_ == MetaStatus::kIdle) {
    return status_ == MetaStatus::kSucceeded
               ? ControllerResult::Succeeded()
               : ControllerResult::Failed(reason::kInvalidSegment, "no path started");
  }
  const RobotState& state = robot.State();
  if (!running_) {
    if (queue_.empty()) {
      status_ = MetaStatus::kSucceeded;
      return ControllerResult::Succeeded();
    }
    Segment segment = std::move(queue_.front());
    queue_.pop_front();
    SegmentController& controller = *controllers_.at(segment.representation());
    SegmentReport report;
    report.index = static_cast<int>(reports_.size());
    report.representation = planner::ToString(segment.representation());
    report.controller = controller.Name();
    report.waypoints = static_cast<int>(segment.size());
    report.start_time = state.time;
    reports_.push_back(report);
    running_ = true;
    running_representation_ = segment.representation();
    ControllerResult accepted = controller.Accept(segment, state);
    if (accepted.status == ControllerStatus::kFailed) {
      SegmentReport& r = reports_.back();
      r.status = ControllerStatus::kFailed;
      r.reason = accepted.reason;
      r.message = accepted.message;
      r.end_time = state.time;
      accepted.message = "segment " + std::to_string(r.index) + " (" + r.representation + ", " +
                         r.controller + ") refused: " + accepted.message;
      return Fail(std::move(accepted));
    }
    TellWhetherLast();
  }
  SegmentController& controller = *controllers_.at(running_representation_);
  ControllerResult result = controller.Tick(robot);
  if (result.status == ControllerStatus::kRunning) return result;
  SegmentReport& r = reports_.back();
  r.status = result.status;
  r.reason = result.reason;
  r.message = result.message;
  r.end_time = robot.State().time;
  running_ = false;
  if (result.status == ControllerStatus::kFailed) {
    result.message = "segment " + std::to_string(r.index) + " (" + r.representation + ", " +
                     r.controller + ") failed: " + result.message;
    return Fail(std::move(result));
  }
  if (queue_.empty()) {
    status_ = MetaStatus::kSucceeded;
    return ControllerResult::Succeeded();
  }
  return ControllerResult::Running();
}

void MetaController::Hold(RobotInterface& robot) {
  if (status_ != MetaStatus::kSucceeded || reports_.empty()) return;
  controllers_.at(running_representation_)->Tick(robot);
}

}  // namespace hmp::controllers
