#include "controllers/walking_controller.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "controllers/config_schema.h"
#include "controllers/quasi_static_gait.h"

namespace hmp::controllers {
namespace {

using gait::Blend;
using gait::HeadingOf;
using gait::Rot2;
using gait::Where;
using gait::WrapAngle;
using planner::FootPose;
using planner::FootstepWaypoint;

constexpr int kHipRoll = 1, kHipPitch = 2, kAnklePitch = 4, kAnkleRoll = 5;
constexpr std::array<Limb, 2> kLegs = {Limb::kLeftLeg, Limb::kRightLeg};
constexpr double kGravity = 9.81;
constexpr double kMaxHeightCorrection = 0.04;  // m, clamp of the torso height PI

bool Finite(const FootPose& f) {
  return std::isfinite(f.x) && std::isfinite(f.y) && std::isfinite(f.z) && std::isfinite(f.yaw);
}

}  // namespace

WalkingConfig WalkingConfig::FromYamlFile(const std::string& path) {
  return LoadConfigFile(path).walking;
}

WalkingController::WalkingController(WalkingConfig config, const planner::RobotModel& model)
    : config_(config), model_(model), kin_(model) {}

Eigen::Vector2d WalkingController::GoalFeetMidpoint() const {
  return {0.5 * (last_.left.x + last_.right.x), 0.5 * (last_.left.y + last_.right.y)};
}

bool WalkingController::CheckWaypoint(const FootstepWaypoint& w, const Foot& left,
                                      const Foot& right, int index,
                                      ControllerResult* failure) const {
  if (!Finite(w.left) || !Finite(w.right)) {
    *failure =
        ControllerResult::Failed(reason::kInvalidSegment, Where(index) + ": non-finite foot pose");
    return false;
  }
  const bool pivot_left = w.pivot == planner::Foot::kLeft;
  const FootPose& pivot = pivot_left ? w.left : w.right;
  const FootPose& active = pivot_left ? w.right : w.left;
  const Foot& pivot_before = pivot_left ? left : right;
  const Foot& active_before = pivot_left ? right : left;
  auto unreachable = [&](const std::string& why) {
    *failure = ControllerResult::Failed(reason::kWaypointUnreachable, Where(index) + ": " + why);
    return false;
  };
  const double pivot_moved = std::hypot(pivot.x - pivot_before.p.x(), pivot.y - pivot_before.p.y());
  if (pivot_moved > config_.pivot_tolerance ||
      std::abs(WrapAngle(pivot.yaw - pivot_before.yaw)) > config_.pivot_yaw_tolerance) {
    return unreachable("the pivot foot must stay put but is " + std::to_string(pivot_moved) +
                       " m from where that foot is (one foot moves per waypoint)");
  }
  const double side = pivot_left ? -1.0 : 1.0;  // active foot's side of the pivot
  const Eigen::Vector2d d =
      Rot2(-pivot.yaw) * Eigen::Vector2d(active.x - pivot.x, active.y - pivot.y);
  const double lateral = side * d.y();
  const double step = (d - Eigen::Vector2d(0.0, side * config_.nominal_width)).norm();
  if (step > config_.max_step_length) {
    return unreachable("step of " + std::to_string(step) + " m from the nominal stance exceeds " +
                       std::to_string(config_.max_step_length) + " m");
  }
  if (lateral < config_.min_foot_separation || lateral > config_.max_foot_separation) {
    return unreachable("feet " + std::to_string(lateral) + " m apart sideways, allowed [" +
                       std::to_string(config_.min_foot_separation) + ", " +
                       std::to_string(config_.max_foot_separation) + "]");
  }
  const double relative_yaw = std::abs(WrapAngle(active.yaw - pivot.yaw));
  if (relative_yaw > config_.max_relative_yaw + 1e-9) {
    return unreachable("feet headings differ by " + std::to_string(relative_yaw) +
                       " rad, allowed " + std::to_string(config_.max_relative_yaw));
  }
  const double swing_yaw = std::abs(WrapAngle(active.yaw - active_before.yaw));
  if (swing_yaw > config_.max_swing_yaw + 1e-9) {
    return unreachable("swing foot turns " + std::to_string(swing_yaw) + " rad, allowed " +
                       std::to_string(config_.max_swing_yaw));
  }
  if (std::abs(active.z - pivot.z) > config_.max_step_height ||
      std::abs(pivot.z - pivot_before.p.z()) > config_.max_step_height) {
    return unreachable("height change beyond " + std::to_string(config_.max_step_height) +
                       " m: the walking controller is for even terrain");
  }
  return true;
}

bool WalkingController::Reanchor(const std::vector<FootstepWaypoint>& planned,
                                 const std::array<Foot, 2>& feet,
                                 std::vector<FootstepWaypoint>* list,
                                 ControllerResult* failure) const {
  const FootstepWaypoint& first = planned.front();
  if (!Finite(first.left) || !Finite(first.right)) {
    *failure =
        ControllerResult::Failed(reason::kInvalidSegment, Where(0) + ": non-finite foot pose");
    return false;
  }
  // Anchored on the pivot sole alone: it is the one foot waypoint 0 says is standing (a fixture's
  // waypoint 0 may already be a step of the other foot), and a rigid start offset moves both.
  const int pivot = first.pivot == planner::Foot::kLeft ? 0 : 1;
  const FootPose& p = pivot == 0 ? first.left : first.right;
  const gait::PlanarAnchor anchor = gait::PlanarAnchor::Between(
      Eigen::Vector2d(p.x, p.y), p.yaw, feet[pivot].p.head<2>(), feet[pivot].yaw);
  std::string why;
  if (!anchor.Within(config_.max_reanchor_shift, config_.max_reanchor_yaw, &why)) {
    *failure = ControllerResult::Failed(
        reason::kWaypointUnreachable,
        Where(0) + ": the " + (pivot == 0 ? "left" : "right") + " (pivot) sole stands " + why +
            "; the robot is not where the path starts, plan from where it stands");
    return false;
  }
  // Each foot keeps the anchor fraction of the waypoint that last moved it, so that a pivot foot
  // stays exactly where the previous waypoint put it (the fraction only changes on a swing).
  std::array<double, 2> fraction = {1.0, 1.0};
  const int count = static_cast<int>(planned.size());
  list->clear();
  list->reserve(planned.size());
  for (int i = 0; i < count; ++i) {
    FootstepWaypoint w = planned[i];
    const int active = w.pivot == planner::Foot::kLeft ? 1 : 0;
    fraction[active] = gait::AnchorFade(i, count, config_.reanchor_fade_waypoints);
    for (int f = 0; f < 2; ++f) {
      FootPose& foot = f == 0 ? w.left : w.right;
      const Eigen::Vector2d q = anchor.Apply(Eigen::Vector2d(foot.x, foot.y), fraction[f]);
      foot.x = q.x();
      foot.y = q.y();
      foot.yaw = anchor.ApplyYaw(foot.yaw, fraction[f]);
    }
    list->push_back(w);
  }
  return true;
}

bool WalkingController::CheckWaypoints(const std::vector<FootstepWaypoint>& list, Foot* left,
                                       Foot* right, ControllerResult* failure) const {
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!CheckWaypoint(list[i], *left, *right, static_cast<int>(i), failure)) return false;
    *left = {Eigen::Vector3d(list[i].left.x, list[i].left.y, list[i].left.z), list[i].left.yaw};
    *right = {Eigen::Vector3d(list[i].right.x, list[i].right.y, list[i].right.z),
              list[i].right.yaw};
  }
  return true;
}

ControllerResult WalkingController::Accept(const planner::Segment& segment,
                                           const RobotState& state) {
  const ControllerResult refused = gait::CheckSegment<FootstepWaypoint>(
      segment, state, "walking controller takes biped segments, got ",
      "biped segment is not executable (needs full-body motion)");
  if (refused.status != ControllerStatus::kRunning) return refused;
  Measure(state);
  std::array<Foot, 2> feet;
  for (int i = 0; i < 2; ++i) {
    feet[i].p = sole_measured_[i].translation();
    feet[i].yaw = HeadingOf(sole_measured_[i].linear());
  }
  std::vector<FootstepWaypoint> list;
  ControllerResult failure;
  if (!Reanchor(segment.As<FootstepWaypoint>(), feet, &list, &failure)) return failure;
  Foot left = feet[0], right = feet[1];
  if (!CheckWaypoints(list, &left, &right, &failure)) return failure;
  // Accepted: nothing has moved yet; set up from the measured state.
  queue_.assign(list.begin(), list.end());
  last_ = list.back();
  last_left_ = left;
  last_right_ = right;
  has_waypoints_ = true;
  final_corrections_ = 0;
  last_segment_ = false;  // until the meta-controller tells
  landing_error_ = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  feet_ = feet;
  nominal_ = state.q;
  swing_ = -1;
  landed_ = -1;
  const double yaw = HeadingOf(state.torso_orientation.toRotationMatrix());
  const Eigen::Vector2d com_xy = com_measured_.head<2>();
  com_offset_ = Rot2(-yaw) * (com_xy - state.torso_position.head<2>());
  com_from_ = com_to_ = com_desired_ = com_xy;
  com_integral_.setZero();
  yaw_from_ = yaw_to_ = yaw;
  const double ground = 0.5 * (feet[0].p.z() + feet[1].p.z());
  height_from_ = state.torso_position.z() - ground;
  height_to_ = config_.torso_height;
  phase_ = Phase::kLower;
  clock_ = {};
  com_velocity_.setZero();
  com_velocity_valid_ = false;
  aborted_before_ = false;
  recovering_ = aborted_ = false;
  recoveries_ = 0;
  allowed_time_ = config_.timeout_factor * PlannedTime() + config_.timeout_margin;
  return ControllerResult::Running();
}

ControllerResult WalkingController::Append(const planner::Segment& more) {
  if (!has_waypoints_) {
    return ControllerResult::Failed(reason::kInvalidSegment, "Append before Accept");
  }
  if (!more.Holds<FootstepWaypoint>() || !more.executable) {
    return ControllerResult::Failed(reason::kInvalidSegment,
                                    "appended waypoints must be executable biped footsteps");
  }
  const auto& list = more.As<FootstepWaypoint>();
  Foot left = last_left_, right = last_right_;
  ControllerResult failure;
  if (!CheckWaypoints(list, &left, &right, &failure)) return failure;
  if (list.empty()) return ControllerResult::Running();
  queue_.insert(queue_.end(), list.begin(), list.end());
  last_ = list.back();
  last_left_ = left;
  last_right_ = right;
  final_corrections_ = 0;
  allowed_time_ +=
      config_.timeout_factor * static_cast<double>(list.size()) *
      (config_.shift_time + config_.hold_time + config_.swing_time + config_.land_time);
  if (phase_ == Phase::kDone) phase_ = Phase::kFinalHold;  // resumes stepping on the next tick
  return ControllerResult::Running();
}

void WalkingController::SetLastSegment(bool last) {
  last_segment_ = last;
  // Something follows after all, and the walk already waits on its last stance: correct it now.
  const bool waiting =
      phase_ == Phase::kFinal || phase_ == Phase::kFinalHold || phase_ == Phase::kDone;
  if (!last && waiting && queue_.empty() && QueueFinalCorrection() && phase_ == Phase::kDone) {
    phase_ = Phase::kFinalHold;
  }
}

bool WalkingController::QueueFinalCorrection() {
  if (last_segment_ || !has_waypoints_ || final_corrections_ >= config_.max_final_corrections) {
    return false;
  }
  // Measured: landing errors and a stance sole that turned with the body during turns in place
  // left both feet 4 cm and 4 degrees off the last stance (facility goal_top, at a ladder's foot).
  std::array<double, 2> off = {0.0, 0.0};
  for (int f = 0; f < 2; ++f) {
    const FootPose& plan = f == 0 ? last_.left : last_.right;
    const Eigen::Vector3d p = sole_measured_[f].translation();
    const double distance = std::hypot(p.x() - plan.x, p.y() - plan.y);
    const double yaw = std::abs(WrapAngle(HeadingOf(sole_measured_[f].linear()) - plan.yaw));
    if (distance > config_.final_correction_distance || yaw > config_.final_correction_yaw) {
      off[f] = distance / config_.final_correction_distance + yaw / config_.final_correction_yaw;
    }
  }
  if (off[0] == 0.0 && off[1] == 0.0) return false;
  ++final_corrections_;
  const int first = off[0] >= off[1] ? 0 : 1;
  for (int f : {first, 1 - first}) {
    if (off[f] == 0.0) continue;
    FootstepWaypoint w = last_;
    w.pivot = f == 0 ? planner::Foot::kRight : planner::Foot::kLeft;  // the other foot stays
    FootPose& aim = f == 0 ? w.left : w.right;
    const Eigen::Vector3d& e = landing_error_[f];
    aim.x -= gait::ClampAbs(e.x(), 2.0 * config_.final_correction_distance);
    aim.y -= gait::ClampAbs(e.y(), 2.0 * config_.final_correction_distance);
    aim.yaw -= gait::ClampAbs(e.z(), 2.0 * config_.final_correction_yaw);
    queue_.push_back(w);
    allowed_time_ +=
        config_.shift_time + config_.hold_time + config_.swing_time + config_.land_time;
  }
  return true;
}

double WalkingController::PlannedTime() const {
  return config_.lower_time + config_.final_time + config_.final_hold_time +
         static_cast<double>(queue_.size()) *
             (config_.shift_time + config_.hold_time + config_.swing_time + config_.land_time);
}

double WalkingController::PhaseDuration(Phase phase) const {
  switch (phase) {
    case Phase::kLower:
      return config_.lower_time;
    case Phase::kShift:
      return config_.shift_time;
    case Phase::kHold:
      return config_.hold_time;
    case Phase::kSwing:
      return config_.swing_time;
    case Phase::kLand:
      return config_.land_time;
    case Phase::kFinal:
      return config_.final_time;
    case Phase::kFinalHold:
      return config_.final_hold_time;
    default:
      return 0.0;
  }
}

void WalkingController::StartPhase(Phase phase, double now) {
  phase_ = phase;
  phase_start_ = now;
}

void WalkingController::AdvancePhases(double now) {
  for (int guard = 0; guard < 8; ++guard) {
    const bool waiting =
        phase_ == Phase::kFinal || phase_ == Phase::kFinalHold || phase_ == Phase::kDone;
    if (waiting && !queue_.empty()) {
      // Appended waypoints: step on from wherever the COM is.
    } else if (now - phase_start_ < PhaseDuration(phase_) || phase_ == Phase::kFinalHold ||
               phase_ == Phase::kDone) {
      return;
    }
    const double end = waiting ? now : phase_start_ + PhaseDuration(phase_);
    switch (phase_) {
      case Phase::kShift:
        StartPhase(Phase::kHold, end);
        break;
      case Phase::kHold: {
        const FootstepWaypoint& w = queue_.front();
        const bool pivot_left = w.pivot == planner::Foot::kLeft;
        swing_ = pivot_left ? 1 : 0;
        const FootPose& target = pivot_left ? w.right : w.left;
        swing_from_ = feet_[swing_];
        swing_to_ = {Eigen::Vector3d(target.x, target.y, target.z), target.yaw};
        yaw_from_ = yaw_to_;
        // The torso turns to the mean heading of the feet by the shortest way: headings are
        // angles (measured ones in (-pi, pi], planned ones in [0, 2 pi)), so near +-pi their
        // plain difference is off by 2 pi and the torso would spin a full turn over the stance
        // sole, crossing the legs. yaw_to_ stays continuous; only differences are wrapped.
        const double pivot_yaw = feet_[1 - swing_].yaw;
        const double mean = pivot_yaw + 0.5 * WrapAngle(swing_to_.yaw - pivot_yaw);
        yaw_to_ = yaw_from_ + WrapAngle(mean - yaw_from_);
        swinging_ = w;
        queue_.pop_front();
        recovering_ = aborted_ = false;
        StartPhase(Phase::kSwing, end);
        break;
      }
      case Phase::kFinal:
        StartPhase(Phase::kFinalHold, end);
        break;
      case Phase::kSwing:
        feet_[swing_] = swing_to_;  // down where planned; re-anchored to the measure below
        if (aborted_) queue_.push_front(swinging_);  // put back down: the step again, anew
        aborted_before_ = aborted_;
        recovering_ = aborted_ = false;
        landed_ = swing_;
        swing_ = -1;
        StartPhase(Phase::kLand, end);
        break;
      default: {  // kLower, kLand, or waiting with new waypoints: plan the next weight shift
        if (landed_ >= 0) {
          // Re-anchor the landed foot where it really is, so both stance feet are consistent.
          const Foot sent = feet_[landed_];
          feet_[landed_].p = sole_measured_[landed_].translation();
          feet_[landed_].yaw = HeadingOf(sole_measured_[landed_].linear());
          landing_error_[landed_] << (feet_[landed_].p - sent.p).head<2>(),
              WrapAngle(feet_[landed_].yaw - sent.yaw);
          landed_ = -1;
        }
        com_from_ = com_desired_;
        com_integral_ *= 0.5;  // what held the last stance is only partly right for the next
        if (queue_.empty()) QueueFinalCorrection();
        if (!queue_.empty()) {
          const FootstepWaypoint& w = queue_.front();
          const int pivot = w.pivot == planner::Foot::kLeft ? 0 : 1;
          const Foot& f = feet_[pivot];
          const double inward = (pivot == 0 ? -1.0 : 1.0) * config_.com_inward_offset;
          com_to_ = f.p.head<2>() + Rot2(f.yaw) * Eigen::Vector2d(0.0, inward);
          StartPhase(Phase::kShift, end);
        } else {
          const Eigen::Vector2d mid = 0.5 * (feet_[0].p.head<2>() + feet_[1].p.head<2>());
          com_to_ = mid + Rot2(yaw_to_) * com_offset_;
          StartPhase(Phase::kFinal, end);
        }
        break;
      }
    }
  }
}

void WalkingController::MaybeAdjustStep(const RobotState& s) {
  if (!config_.push_recovery || phase_ != Phase::kSwing || swing_ < 0 || recovering_) return;
  const double u = (s.time - phase_start_) / config_.swing_time;
  if (u >= 0.8) return;  // landing anyway
  const int stance = 1 - swing_;
  const Eigen::Vector2d ps = sole_measured_[stance].translation().head<2>();
  const double stance_yaw = HeadingOf(sole_measured_[stance].linear());
  const Eigen::Vector2d d = Rot2(-stance_yaw) * (capture_point_ - ps);
  const double side = stance == 0 ? 1.0 : -1.0;  // outward of the stance sole, its frame's y
  const double m = config_.recovery_cp_margin;
  const bool inward = -side * d.y() > config_.sole_half_width - m;
  const bool ahead = d.x() > config_.sole_half_length - m;
  const bool behind = d.x() < -(config_.sole_half_length - m);
  if (!inward && !ahead && !behind) return;
  // Where the swing sole is sent now (the nominal profile at u).
  const gait::SwingProfile profile = gait::SwingAt(u);
  Foot now;
  now.p = swing_from_.p + profile.travel * (swing_to_.p - swing_from_.p);
  now.p.z() += config_.lift_height * profile.lift;
  now.yaw = swing_from_.yaw + profile.travel * WrapAngle(swing_to_.yaw - swing_from_.yaw);
  const Eigen::Vector2d planned = Rot2(-stance_yaw) * (swing_to_.p.head<2>() - ps);
  const Eigen::Vector2d from = Rot2(-stance_yaw) * (swing_from_.p.head<2>() - ps);
  Eigen::Vector2d target = planned;
  // Not yet on its way and nothing ahead to catch: put the sole back where it lifted.
  // Once per step: a step put back down is taken again anew, and a second push on it lands.
  aborted_ = !aborted_before_ && profile.travel < 0.2 && !ahead &&
             (behind ? d.x() >= from.x() - 0.05 : true);
  if (aborted_) {
    target = from;
  } else {
    if (ahead) target.x() = std::max(target.x(), d.x());
    if (behind) target.x() = std::min(target.x(), d.x());
    if (inward && -side * d.y() > -side * target.y()) target.y() = d.y();
    Eigen::Vector2d change = target - planned;
    if (change.norm() > config_.max_step_adjustment) {
      change *= config_.max_step_adjustment / change.norm();
    }
    target = planned + change;
    // Within the step limits of CheckWaypoint, relative to the stance sole.
    const double lateral =
        std::clamp(-side * target.y(), config_.min_foot_separation, config_.max_foot_separation);
    target.y() = -side * lateral;
    const Eigen::Vector2d nominal(0.0, -side * config_.nominal_width);
    const Eigen::Vector2d step = target - nominal;
    if (step.norm() > config_.max_step_length) {
      target = nominal + step * (config_.max_step_length / step.norm());
    }
  }
  const Foot sent = swing_to_;
  swing_to_.p.head<2>() = ps + Rot2(stance_yaw) * target;
  if (aborted_) swing_to_.yaw = swing_from_.yaw;
  recovery_from_ = now;
  recovery_yaw_from_ = yaw_from_ + Blend(u) * WrapAngle(yaw_to_ - yaw_from_);
  if (aborted_) yaw_to_ = yaw_from_;
  recovering_ = true;
  recovery_start_ = s.time;
  const double left = config_.swing_time * (1.0 - u);
  recovery_duration_ = std::max(0.05, std::min(left, config_.recovery_swing_time));
  phase_start_ = s.time + recovery_duration_ - config_.swing_time;  // the swing ends then
  ++recoveries_;
  const char* where = inward
                          ? (ahead ? "inward and ahead" : (behind ? "inward and behind" : "inward"))
                          : (ahead ? "ahead" : "behind");
  if (aborted_) {
    spdlog::info(
        "walking t={:.2f}: push recovery: capture point ({:.3f} {:.3f}) {} of the stance sole; "
        "the {} sole goes back down where it lifted in {:.2f} s, the step is taken again",
        s.time, capture_point_.x(), capture_point_.y(), where, swing_ == 0 ? "left" : "right",
        recovery_duration_);
  } else {
    spdlog::info(
        "walking t={:.2f}: push recovery: capture point ({:.3f} {:.3f}) {} of the stance sole; "
        "the {} sole lands in {:.2f} s at ({:.3f} {:.3f}), {:.3f} m from its planned footprint",
        s.time, capture_point_.x(), capture_point_.y(), where, swing_ == 0 ? "left" : "right",
        recovery_duration_, swing_to_.p.x(), swing_to_.p.y(),
        (swing_to_.p - sent.p).head<2>().norm());
  }
}

void WalkingController::Measure(const RobotState& s) {
  gait::MeasureBody(model_, s, &kin_);
  com_measured_ = kin_.com;
  sole_measured_[0] = kin_.SolePose(Limb::kLeftLeg);
  sole_measured_[1] = kin_.SolePose(Limb::kRightLeg);
}

JointVector WalkingController::ComputeCommand(const RobotState& s, double dt) {
  const double elapsed = s.time - phase_start_;
  const double duration = std::max(1e-6, PhaseDuration(phase_));
  const double u = std::clamp(elapsed / duration, 0.0, 1.0);
  const double blend = Blend(u);

  // Planned COM, heading and height.
  const Eigen::Vector2d com_before = com_desired_;
  if (phase_ == Phase::kShift || phase_ == Phase::kFinal) {
    com_desired_ = com_from_ + blend * (com_to_ - com_from_);
  } else {
    com_desired_ = com_to_;
  }
  double yaw =
      phase_ == Phase::kSwing ? yaw_from_ + blend * WrapAngle(yaw_to_ - yaw_from_) : yaw_to_;
  if (phase_ == Phase::kSwing && recovering_) {
    const double r = std::clamp((s.time - recovery_start_) / recovery_duration_, 0.0, 1.0);
    yaw = recovery_yaw_from_ + Blend(r) * WrapAngle(yaw_to_ - recovery_yaw_from_);
  }
  const double height =
      phase_ == Phase::kLower ? height_from_ + blend * (height_to_ - height_from_) : height_to_;

  // Sole targets: stance feet hold; the swing foot lifts, travels, turns and lands flat.
  std::array<Foot, 2> feet = feet_;
  if (phase_ == Phase::kSwing && swing_ >= 0 && recovering_) {
    // Early landing: from where the sole was sent when the recovery started straight to its new
    // target, clearing the floor by what is left of the lift height on the way.
    const double r = std::clamp((s.time - recovery_start_) / recovery_duration_, 0.0, 1.0);
    const double b = Blend(r);
    Foot& f = feet[swing_];
    f.p = recovery_from_.p + b * (swing_to_.p - recovery_from_.p);
    const double lifted = recovery_from_.p.z() - swing_to_.p.z();
    f.p.z() += 4.0 * r * (1.0 - r) * std::max(0.0, 0.5 * config_.lift_height - lifted);
    f.yaw = recovery_from_.yaw + b * WrapAngle(swing_to_.yaw - recovery_from_.yaw);
  } else if (phase_ == Phase::kSwing && swing_ >= 0) {
    const gait::SwingProfile swing = gait::SwingAt(u);
    Foot& f = feet[swing_];
    f.p = swing_from_.p + swing.travel * (swing_to_.p - swing_from_.p);
    f.p.z() += config_.lift_height * swing.lift;
    f.yaw = swing_from_.yaw + swing.travel * WrapAngle(swing_to_.yaw - swing_from_.yaw);
  }

  // COM feedback: PI on the measured COM moves the commanded torso.
  // The D term damps the body's sway on the compliant servos (torso velocity ~ COM velocity).
  const Eigen::Vector2d error = com_desired_ - com_measured_.head<2>();
  const Eigen::Vector2d velocity_error =
      (com_desired_ - com_before) / std::max(dt, 1e-4) - s.torso_linear_velocity.head<2>();
  // Anti-windup: a push leaves centimetres of COM error for a second; integrated, it keeps
  // pushing the body after the sway has turned (measured: the rebound rolled it over the other
  // sole). The integral is for the servo sag's small static error, so it integrates only that.
  const bool integrate = !config_.push_recovery || error.norm() < config_.com_integral_band;
  const Eigen::Vector2d correction = gait::ClampedPi<Eigen::Vector2d>(
      error, config_.com_kd * velocity_error, config_.com_kp, integrate ? config_.com_ki : 0.0, dt,
      config_.max_com_correction, &com_integral_);
  const Eigen::Vector2d torso_xy = com_desired_ - Rot2(yaw) * com_offset_ + correction;
  // Height: the same PI on the measured torso height above the stance soles, so that the
  // servo sag (and its feedforward's modelling error) does not move the swing foot's ground.
  double ground = 0.5 * (feet_[0].p.z() + feet_[1].p.z());
  if (swing_ >= 0) ground = feet_[1 - swing_].p.z();
  const double height_error = ground + height - s.torso_position.z();
  const double height_correction =
      gait::ClampedPi<double>(height_error, 0.0, config_.com_kp, config_.com_ki, dt,
                              kMaxHeightCorrection, &height_integral_);
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
  torso.translation() << torso_xy.x(), torso_xy.y(), ground + height + height_correction;
  torso.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();

  JointVector command = nominal_;
  const Eigen::Isometry3d torso_inv = torso.inverse();
  for (int i = 0; i < 2; ++i) {
    gait::CommandLimbPose(model_, kLegs[i], torso_inv * gait::FlatPose(feet[i].p, feet[i].yaw),
                          &nominal_, &command);
  }

  // Tilt feedback on the legs that carry weight (ankles) and at the hips.
  double pitch = 0.0, roll = 0.0;
  gait::TorsoLean(s.torso_orientation, &pitch, &roll);
  const double c = config_.max_tilt_correction;
  auto clamp = [c](double v) { return std::clamp(v, -c, c); };
  const double pitch_rate = s.torso_angular_velocity.y(), roll_rate = s.torso_angular_velocity.x();
  double ankle_lean_pitch = pitch, ankle_lean_roll = roll;
  if (config_.ankle_com_damping != 0.0 && swing_ >= 0) {
    // The COM's velocity error (measured minus planned) in the heading frame.
    const Eigen::Vector2d moving = Rot2(-yaw) * -velocity_error;
    const double com_height = std::max(0.3, com_measured_.z() - ground);
    ankle_lean_pitch += config_.ankle_com_damping * moving.x() / com_height;
    ankle_lean_roll -= config_.ankle_com_damping * moving.y() / com_height;
  }
  const double ankle_pitch =
      clamp(config_.ankle_kp * ankle_lean_pitch + config_.ankle_kd * pitch_rate);
  const double ankle_roll =
      clamp(config_.ankle_kp * ankle_lean_roll + config_.ankle_kd * roll_rate);
  const double hip_pitch = clamp(config_.hip_kp * pitch + config_.hip_kd * pitch_rate);
  const double hip_roll = clamp(config_.hip_kp * roll + config_.hip_kd * roll_rate);
  for (int i = 0; i < 2; ++i) {
    if (i == swing_) continue;
    const int base = LimbIndex(kLegs[i]) * kJointsPerLimb;
    command[base + kAnklePitch] += ankle_pitch;
    command[base + kAnkleRoll] += ankle_roll;
    command[base + kHipPitch] += hip_pitch;
    command[base + kHipRoll] += hip_roll;
  }

  // Servo sag feedforward: a position servo needs an offset of tau/kp to hold a static load;
  // tau = -J^T F with F the share of the robot's weight that the sole carries (from the planned
  // COM between the soles: all of it on the stance sole in single support). A model-based load,
  // not the measured contact force: that one rings with the sole impacts and would feed back.
  if (config_.sag_feedforward) {
    std::array<double, 2> share = {0.5, 0.5};
    if (swing_ >= 0) {
      share[swing_] = 0.0;
      share[1 - swing_] = 1.0;
    } else {
      const Eigen::Vector2d a = feet[1].p.head<2>(), b = feet[0].p.head<2>();
      const double len2 = std::max(1e-6, (b - a).squaredNorm());
      share[0] = std::clamp((com_desired_ - a).dot(b - a) / len2, 0.0, 1.0);
      share[1] = 1.0 - share[0];
    }
    // The swing leg hangs from its own hip: the stance sole carries the rest.
    const double weight = (model_.total_mass() - (swing_ >= 0 ? kLimbMass : 0.0)) * kGravity;
    const gait::ServoSag servo{config_.servo_kp, config_.max_feedforward,
                               config_.feedforward_scale};
    for (int i = 0; i < 2; ++i) {
      if (share[i] <= 0.0) continue;
      // Where the load acts: in single support the centre of pressure lies under the COM (that
      // is what loads the ankle), in double support take the sole centre.
      const Eigen::Vector3d cop =
          torso_inv * Eigen::Vector3d(com_desired_.x(), com_desired_.y(), feet[i].p.z());
      gait::AddSagFeedforward(model_, kLegs[i], torso.linear(), share[i] * weight,
                              swing_ >= 0 ? &cop : nullptr, servo, &command);
    }
  }
  // Extra joint damping through the position servos (tau = -kp * joint_damping_time * qd): the
  // model's own joint damping leaves the 150 kg body's sway on stiff servos lightly damped.
  for (Limb leg : kLegs) {
    const int base = LimbIndex(leg) * kJointsPerLimb;
    command.segment<kJointsPerLimb>(base) -=
        config_.joint_damping_time * s.qd.segment<kJointsPerLimb>(base);
  }
  return command;
}

ControllerResult WalkingController::Tick(RobotInterface& robot) {
  const RobotState& s = robot.State();
  if (phase_ == Phase::kIdle) {
    return ControllerResult::Failed(reason::kInvalidSegment, "Tick before a segment was accepted");
  }
  if (clock_.Start(s.time)) StartPhase(Phase::kLower, s.time);
  const double dt = clock_.Dt(s.time, robot.ControlPeriod());
  Measure(s);

  // Falls are judged by the harness from the physics state (sim/fall_detector.h), not here.
  if (s.time - clock_.segment_start > allowed_time_) {
    return ControllerResult::Failed(reason::kTimeout,
                                    std::to_string(queue_.size()) + " waypoints left after " +
                                        std::to_string(s.time - clock_.segment_start) + " s");
  }
  // The measured COM's velocity (filtered difference, 20 ms) and capture point.
  if (com_velocity_valid_ && dt > 0.0) {
    const Eigen::Vector2d raw = (com_measured_.head<2>() - com_previous_) / dt;
    com_velocity_ += dt / (0.02 + dt) * (raw - com_velocity_);
  }
  com_velocity_valid_ = true;
  com_previous_ = com_measured_.head<2>();
  const double sole_z =
      0.5 * (sole_measured_[0].translation().z() + sole_measured_[1].translation().z());
  const double omega = std::sqrt(kGravity / std::max(0.3, com_measured_.z() - sole_z));
  capture_point_ = com_measured_.head<2>() + com_velocity_ / omega;
  AdvancePhases(s.time);
  MaybeAdjustStep(s);
  const JointVector command = ComputeCommand(s, dt);
  robot.CommandJointPositions(command);
  if (spdlog::should_log(spdlog::level::debug) &&
      std::fmod(s.time, 0.25) < robot.ControlPeriod()) {  // what a fall is read from
    const Eigen::Vector3d up = s.torso_orientation * Eigen::Vector3d::UnitZ();
    spdlog::debug(
        "walking t={:.2f} phase {} swing {} waypoints left {} corrections {} com ({:.3f} {:.3f}) "
        "desired ({:.3f} {:.3f}) torso up ({:.3f} {:.3f} {:.3f}) soles ({:.3f} {:.3f} {:.3f}) "
        "({:.3f} {:.3f} {:.3f}) contacts {} {} capture point ({:.3f} {:.3f})",
        s.time, static_cast<int>(phase_), swing_, queue_.size(), final_corrections_,
        com_measured_.x(), com_measured_.y(), com_desired_.x(), com_desired_.y(), up.x(), up.y(),
        up.z(), sole_measured_[0].translation().x(), sole_measured_[0].translation().y(),
        sole_measured_[0].translation().z(), sole_measured_[1].translation().x(),
        sole_measured_[1].translation().y(), sole_measured_[1].translation().z(),
        s.contacts[0].in_contact, s.contacts[1].in_contact, capture_point_.x(), capture_point_.y());
  }

  if (phase_ == Phase::kFinalHold || phase_ == Phase::kDone) {
    const ControllerResult judged = gait::JudgeFinalHold(
        phase_ == Phase::kDone, s.time - phase_start_,
        (com_measured_.head<2>() - GoalFeetMidpoint()).norm(), config_.final_hold_time,
        config_.goal_tolerance, "COM", "the last waypoint's mid-point");
    if (judged.status == ControllerStatus::kSucceeded) phase_ = Phase::kDone;
    return judged;
  }
  return ControllerResult::Running();
}

}  // namespace hmp::controllers
