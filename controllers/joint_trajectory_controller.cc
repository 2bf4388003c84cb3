#include "controllers/joint_trajectory_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "controllers/config_schema.h"
#include "controllers/quasi_static_gait.h"
#include "planner/kinematics/inverse_kinematics.h"
#include "spdlog/spdlog.h"

namespace hmp::controllers {
namespace {

using planner::FullBodyWaypoint;

// Peak-velocity factor of the minimum-jerk profile gait::Blend.
constexpr double kMinJerkPeak = 1.875;

JointVector ToJointVector(const FullBodyWaypoint& w, const JointVector& head_from) {
  JointVector q = head_from;
  for (int i = 0; i < kNumLimbJoints; ++i) q[i] = w.joints[i];
  return q;
}

double AngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

// Which legs touch the world (left, right), and whether the arms are free of it: the support
// the balance feedback, sag feedforward and swing placement act on.
std::array<bool, 2> LegsDown(const RobotState& s) {
  return {s.contacts[LimbIndex(Limb::kLeftLeg)].in_contact,
          s.contacts[LimbIndex(Limb::kRightLeg)].in_contact};
}
bool ArmsFree(const RobotState& s) {
  return !s.contacts[LimbIndex(Limb::kLeftArm)].in_contact &&
         !s.contacts[LimbIndex(Limb::kRightArm)].in_contact;
}

}  // namespace

JointTrajectoryConfig JointTrajectoryConfig::FromYamlFile(const std::string& path) {
  return LoadConfigFile(path).joint_trajectory;
}

double JointTrajectoryController::DurationFor(const JointVector& from, const JointVector& to,
                                              const std::optional<double>& given) const {
  double needed = 0.0;
  for (int i = 0; i < kNumLimbJoints; ++i) {
    const double v = config_.velocity_fraction * limits_.velocity[i];
    needed = std::max(needed, kMinJerkPeak * std::abs(to[i] - from[i]) / v);
  }
  if (given) return std::max(*given, 1e-3);
  return std::max(needed, config_.min_duration);
}

ControllerResult JointTrajectoryController::CheckWaypoint(const FullBodyWaypoint& w,
                                                          const std::string& where,
                                                          const FullBodyWaypoint* previous) const {
  const double r[] = {w.root.x, w.root.y, w.root.z, w.root.roll, w.root.pitch, w.root.yaw};
  for (double v : r) {
    if (!std::isfinite(v)) {
      return ControllerResult::Failed(reason::kInvalidSegment, where + ": root is not finite");
    }
  }
  for (int i = 0; i < kNumLimbJoints; ++i) {
    const double q = w.joints[i];
    if (!std::isfinite(q)) {
      return ControllerResult::Failed(reason::kInvalidSegment,
                                      where + ": joint " + LimbJointName(i) + " is not finite");
    }
    if (q < limits_.lower[i] - config_.limit_margin ||
        q > limits_.upper[i] + config_.limit_margin) {
      std::ostringstream m;
      m << where << ": joint " << LimbJointName(i) << " = " << q << " rad is outside its range ["
        << limits_.lower[i] << ", " << limits_.upper[i] << "]";
      return ControllerResult::Failed(reason::kWaypointUnreachable, m.str());
    }
  }
  if (w.duration && (!std::isfinite(*w.duration) || *w.duration < 0)) {
    return ControllerResult::Failed(reason::kInvalidSegment,
                                    where + ": duration must be a finite number >= 0");
  }
  if (previous != nullptr) {
    const double step = Eigen::Vector3d(w.root.x - previous->root.x, w.root.y - previous->root.y,
                                        w.root.z - previous->root.z)
                            .norm();
    if (step > config_.max_root_step) {
      std::ostringstream m;
      m << where << ": the root moves " << step << " m from the previous waypoint, more than the "
        << config_.max_root_step << " m one full-body step can reach (insert waypoints between)";
      return ControllerResult::Failed(reason::kWaypointUnreachable, m.str());
    }
    if (w.duration) {
      JointVector a = ToJointVector(*previous, JointVector::Zero());
      JointVector b = ToJointVector(w, JointVector::Zero());
      double fastest = 0.0;
      for (int i = 0; i < kNumLimbJoints; ++i) {
        fastest = std::max(fastest, kMinJerkPeak * std::abs(b[i] - a[i]) / limits_.velocity[i]);
      }
      if (*w.duration + 1e-9 < fastest) {
        std::ostringstream m;
        m << where << ": duration " << *w.duration << " s is too short: the joints need at least "
          << fastest << " s within their velocity limits";
        return ControllerResult::Failed(reason::kWaypointUnreachable, m.str());
      }
    }
  }
  return ControllerResult::Succeeded();
}

ControllerResult JointTrajectoryController::Validate(const planner::Segment& segment) const {
  if (!segment.Holds<FullBodyWaypoint>()) {
    return ControllerResult::Failed(reason::kInvalidSegment,
                                    std::string("joint trajectory controller got a ") +
                                        planner::ToString(segment.representation()) + " segment");
  }
  const auto& list = segment.As<FullBodyWaypoint>();
  if (list.empty()) {
    return ControllerResult::Failed(reason::kInvalidSegment, "empty full-body segment");
  }
  for (size_t i = 0; i < list.size(); ++i) {
    ControllerResult r = CheckWaypoint(list[i], "waypoints[" + std::to_string(i) + "]",
                                       i > 0 ? &list[i - 1] : nullptr);
    if (r.status == ControllerStatus::kFailed) return r;
  }
  return ControllerResult::Succeeded();
}

void JointTrajectoryController::AddWaypoints(const std::vector<FullBodyWaypoint>& waypoints) {
  for (const FullBodyWaypoint& w : waypoints) {
    Knot k;
    k.q = ToJointVector(w, knots_.back().q);
    k.root_position = w.root.Position();
    k.root_orientation = w.root.Orientation();
    const double duration = DurationFor(knots_.back().q, k.q, w.duration);
    knot_times_.push_back(knot_times_.back() + duration);
    knots_.push_back(k);
  }
}

void JointTrajectoryController::PlanSupports(size_t from) {
  if (model_ == nullptr) return;
  // A sole that moves less than this between two knots stands still in that interval.
  constexpr double kStill = 0.005;  // m
  knot_soles_.resize(knots_.size());
  for (size_t k = from; k < knots_.size(); ++k) {
    planner::ForwardKinematics(
        *model_, planner::MakePose(knots_[k].root_position, knots_[k].root_orientation),
        knots_[k].q, fk_.get());
    knot_soles_[k] = {fk_->SolePose(Limb::kLeftLeg).translation(),
                      fk_->SolePose(Limb::kRightLeg).translation()};
  }
  const auto still = [&](size_t k) {  // both soles still from knot k - 1 to knot k
    return (knot_soles_[k][0] - knot_soles_[k - 1][0]).norm() < kStill &&
           (knot_soles_[k][1] - knot_soles_[k - 1][1]).norm() < kStill;
  };
  knot_double_.assign(knots_.size(), false);
  knot_liftoff_.assign(knots_.size(), false);
  for (size_t k = 0; k < knots_.size(); ++k) {
    knot_double_[k] = (k > 0 && still(k)) || (k + 1 < knots_.size() && still(k + 1));
    knot_liftoff_[k] = knot_double_[k] && k + 1 < knots_.size() && !still(k + 1);
  }
}

ControllerResult JointTrajectoryController::Accept(const planner::Segment& segment,
                                                   const RobotState& state) {
  ControllerResult valid = Validate(segment);
  if (valid.status == ControllerStatus::kFailed) return valid;
  const auto& list = segment.As<FullBodyWaypoint>();
  const Eigen::Vector3d first(list[0].root.x, list[0].root.y, list[0].root.z);
  const double step = (first - state.torso_position).norm();
  if (step > config_.max_root_step) {
    std::ostringstream m;
    m << "waypoints[0]: the root is " << step << " m from the measured torso, more than the "
      << config_.max_root_step << " m one full-body step can reach";
    return ControllerResult::Failed(reason::kWaypointUnreachable, m.str());
  }
  knots_.clear();
  knot_times_.clear();
  knots_.push_back({state.q, state.torso_position, state.torso_orientation});
  knot_times_.push_back(0.0);
  AddWaypoints(list);
  PlanSupports(0);
  started_ = false;
  plan_time_ = 0.0;
  plan_offset_ = 0.0;
  end_reached_time_ = -1.0;
  clock_ = Clock::kRunning;
  capture_valid_ = false;
  recoveries_ = 0;
  swing_correction_.setZero();
  legs_only_weight_ = ArmsFree(state) ? 1.0 : 0.0;
  return ControllerResult::Running();
}

ControllerResult JointTrajectoryController::Append(const planner::Segment& more) {
  ControllerResult valid = Validate(more);
  if (valid.status == ControllerStatus::kFailed) return valid;
  if (knots_.empty()) {
    return ControllerResult::Failed(reason::kInvalidSegment, "append before any segment");
  }
  const size_t from = knots_.size();
  AddWaypoints(more.As<FullBodyWaypoint>());
  PlanSupports(from > 0 ? from - 1 : 0);
  return ControllerResult::Running();
}

JointVector JointTrajectoryController::ReferenceAt(double t) const {
  if (t <= 0.0 || knots_.size() == 1) return knots_.front().q;
  if (t >= knot_times_.back()) return knots_.back().q;
  const auto it = std::upper_bound(knot_times_.begin(), knot_times_.end(), t);
  const size_t k = static_cast<size_t>(it - knot_times_.begin());  // knot_times_[k-1] <= t < [k]
  const double u = (t - knot_times_[k - 1]) / (knot_times_[k] - knot_times_[k - 1]);
  const double s = gait::Blend(u);
  return knots_[k - 1].q + s * (knots_[k].q - knots_[k - 1].q);
}

Eigen::Vector3d JointTrajectoryController::RootPositionAt(double t) const {
  if (knots_.empty()) return Eigen::Vector3d::Zero();
  if (t <= 0.0 || knots_.size() == 1) return knots_.front().root_position;
  if (t >= knot_times_.back()) return knots_.back().root_position;
  const auto it = std::upper_bound(knot_times_.begin(), knot_times_.end(), t);
  const size_t k = static_cast<size_t>(it - knot_times_.begin());
  const double s = gait::Blend((t - knot_times_[k - 1]) / (knot_times_[k] - knot_times_[k - 1]));
  return knots_[k - 1].root_position + s * (knots_[k].root_position - knots_[k - 1].root_position);
}

Eigen::Quaterniond JointTrajectoryController::PlannedRootOrientation(double t) const {
  if (knots_.empty()) return Eigen::Quaterniond::Identity();
  if (t <= 0.0 || knots_.size() == 1) return knots_.front().root_orientation;
  if (t >= knot_times_.back()) return knots_.back().root_orientation;
  const auto it = std::upper_bound(knot_times_.begin(), knot_times_.end(), t);
  const size_t k = static_cast<size_t>(it - knot_times_.begin());
  const double s = gait::Blend((t - knot_times_[k - 1]) / (knot_times_[k] - knot_times_[k - 1]));
  return knots_[k - 1].root_orientation.slerp(s, knots_[k].root_orientation);
}

JointTrajectoryController::PlannedBody JointTrajectoryController::PlanBody(
    double t, const JointVector& q_ref) const {
  PlannedBody p;
  p.torso = planner::MakePose(RootPositionAt(t), PlannedRootOrientation(t));
  planner::ForwardKinematics(*model_, p.torso, q_ref, fk_.get());
  p.com = fk_->com;
  p.sole_pose = {fk_->SolePose(Limb::kLeftLeg), fk_->SolePose(Limb::kRightLeg)};
  return p;
}

JointVector JointTrajectoryController::SwingPlacement(const RobotState& s,
                                                      const PlannedBody* planned,
                                                      const JointVector& q_ref, double dt) {
  constexpr std::array<Limb, 2> kLegs = {Limb::kLeftLeg, Limb::kRightLeg};
  const std::array<bool, 2> down = LegsDown(s);
  if (planned != nullptr && down[0] != down[1]) {
    const int swing = down[0] ? 1 : 0;
    const Limb leg = kLegs[swing];
    const Eigen::Isometry3d measured_torso =
        planner::MakePose(s.torso_position, s.torso_orientation);
    const planner::IkResult ik =
        planner::SolveLimbPose(*model_, leg, measured_torso.inverse() * planned->sole_pose[swing],
                               planner::LimbSegment(q_ref, leg));
    // The other leg (now supporting) keeps fading its correction out: a leg that touched down
    // just as this one lifted (a body caught on its swing sole) must not lose it in one tick.
    // (With push_recovery only: it changes the undisturbed stair runs by the faded remainder.)
    const double keep = !config_.push_recovery
                            ? 0.0
                            : std::max(0.0, 1.0 - dt / std::max(dt, config_.swing_release_time));
    planner::LimbSegment(swing_correction_, kLegs[1 - swing]) *= keep;
    planner::LimbSegment(swing_correction_, leg).setZero();
    if (ik.ok()) {
      planner::LimbSegment(swing_correction_, leg) =
          gait::ClampAbs(planner::LimbJoints(ik.q - planner::LimbSegment(q_ref, leg)),
                         config_.max_swing_correction);
    }
    return swing_correction_;
  }
  // Both down (or none): fade the last correction out.
  const double keep = std::max(0.0, 1.0 - dt / std::max(dt, config_.swing_release_time));
  swing_correction_ *= keep;
  return swing_correction_;
}

JointVector JointTrajectoryController::BalanceCorrection(const RobotState& s, double t,
                                                         const PlannedBody* planned) const {
  JointVector c = JointVector::Zero();
  if (legs_only_weight_ <= 0.0) return c;
  const Eigen::Quaterniond plan = PlannedRootOrientation(t);
  const Eigen::Vector3d forward = plan * Eigen::Vector3d::UnitX();
  const double heading = std::atan2(forward.y(), forward.x());
  const Eigen::Matrix3d to_heading =
      Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // Where the planned torso's up axis points now: its lean against the plan.
  const Eigen::Vector3d up =
      to_heading * (s.torso_orientation * (plan.conjugate() * Eigen::Vector3d::UnitZ()));
  const double pitch = std::atan2(up.x(), up.z());
  const double roll = std::atan2(-up.y(), up.z());
  double pitch_total = pitch, roll_total = roll;
  if (planned != nullptr && config_.balance_com_gain != 0.0) {
    gait::MeasureBody(*model_, s, fk_.get());
    // Ahead by the velocity error only on one leg, where a push tips the body over the sole's
    // edge within a second; on both, the lead answered command latency with a rocking that
    // failed the kneel (stand_crawl_stand, two ticks late: 12/20 with it, 15/20 without).
    const std::array<bool, 2> down = LegsDown(s);
    const double lead = down[0] != down[1] ? config_.balance_com_lead : 0.0;
    const Eigen::Vector3d error =
        to_heading *
        (fk_->com - planned->com + lead * (s.torso_linear_velocity - planned->com_velocity));
    double low_sole = std::numeric_limits<double>::infinity();
    for (Limb leg : {Limb::kLeftLeg, Limb::kRightLeg}) {
      low_sole = std::min(low_sole, fk_->SolePose(leg).translation().z());
    }
    const double height = std::max(0.3, fk_->com.z() - low_sole);
    pitch_total += config_.balance_com_gain * error.x() / height;
    roll_total += config_.balance_com_gain * -error.y() / height;
  }
  const Eigen::Vector3d rate = to_heading * (s.torso_orientation * s.torso_angular_velocity);
  const double limit = config_.max_balance_correction;
  constexpr int kHipRoll = 1, kHipPitch = 2, kAnklePitch = 4, kAnkleRoll = 5;
  for (Limb leg : {Limb::kLeftLeg, Limb::kRightLeg}) {
    if (!s.contacts[LimbIndex(leg)].in_contact) continue;
    const int base = LimbIndex(leg) * kJointsPerLimb;
    c[base + kAnklePitch] = gait::ClampAbs(
        config_.balance_ankle_kp * pitch_total + config_.balance_ankle_kd * rate.y(), limit);
    c[base + kAnkleRoll] = gait::ClampAbs(
        config_.balance_ankle_kp * roll_total + config_.balance_ankle_kd * rate.x(), limit);
    c[base + kHipPitch] =
        gait::ClampAbs(config_.balance_hip_kp * pitch + config_.balance_hip_kd * rate.y(), limit);
    c[base + kHipRoll] =
        gait::ClampAbs(config_.balance_hip_kp * roll + config_.balance_hip_kd * rate.x(), limit);
  }
  return c;
}

JointVector JointTrajectoryController::SagFeedforward(const RobotState& s,
                                                      const PlannedBody* planned,
                                                      const JointVector& q_ref) const {
  if (planned == nullptr) return JointVector::Zero();
  constexpr std::array<Limb, 2> kLegs = {Limb::kLeftLeg, Limb::kRightLeg};
  const std::array<bool, 2> down = LegsDown(s);
  const Eigen::Vector3d& com = planned->com;
  std::array<double, 2> share = {down[0] ? 1.0 : 0.0, down[1] ? 1.0 : 0.0};
  if (down[0] && down[1]) {
    const Eigen::Vector2d a = planned->sole_pose[1].translation().head<2>(),
                          b = planned->sole_pose[0].translation().head<2>();
    const double len2 = std::max(1e-6, (b - a).squaredNorm());
    share[0] = std::clamp((com.head<2>() - a).dot(b - a) / len2, 0.0, 1.0);
    share[1] = 1.0 - share[0];
  }
  const bool single = down[0] != down[1];
  const double weight = (model_->total_mass() - (single ? kLimbMass : 0.0)) * 9.81;
  gait::ServoSag servo;
  servo.kp = config_.servo_kp;
  servo.max_feedforward = config_.max_feedforward;
  // The Jacobians are taken at the reference joints: feed forward into a copy of them.
  JointVector with_sag = q_ref;
  for (int i = 0; i < 2; ++i) {
    if (share[i] <= 0.0) continue;
    // Single support: the centre of pressure lies under the COM; double: the sole centre.
    const double sole_z = planned->sole_pose[i].translation().z();
    const Eigen::Vector3d point =
        planned->torso.inverse() * Eigen::Vector3d(com.x(), com.y(), sole_z);
    gait::AddSagFeedforward(*model_, kLegs[i], planned->torso.linear(), share[i] * weight,
                            single ? &point : nullptr, servo, &with_sag);
  }
  return with_sag - q_ref;
}

void JointTrajectoryController::AdvancePlanTime(const RobotState& s, double dt) {
  const double wall = s.time - start_time_;
  const double end = knot_times_.back();
  const bool on = config_.push_recovery && model_ != nullptr && capture_valid_ && ArmsFree(s);
  if (!on && clock_ != Clock::kRunning) {
    clock_ = Clock::kRunning;
    spdlog::debug("joint_trajectory t={:.2f} plan time {:.2f} runs again (arms in contact)", wall,
                  plan_time_);
  }
  const double error = capture_valid_ ? capture_error_.norm() : 0.0;
  // Calm: the body near its planned COM and moving with it.
  const bool calm =
      capture_valid_ && com_error_ < config_.resume_error && velocity_error_ < config_.calm_speed;
  if (!calm) calm_since_ = wall;
  const bool settled = wall - calm_since_ >= config_.resume_hold;
  const auto pause = [&](const char* why) {
    clock_ = Clock::kPaused;
    pause_start_ = wall;
    spdlog::debug(
        "joint_trajectory t={:.2f} plan time {:.2f} paused ({}): capture error {:.3f} m, COM "
        "{:.3f} m, velocity {:.3f} m/s",
        wall, plan_time_, why, error, com_error_, velocity_error_);
  };
  const std::array<bool, 2> down = LegsDown(s);
  if (on && clock_ == Clock::kRunning && plan_time_ < end) {
    const bool single = down[0] != down[1];
    const int n = static_cast<int>(knots_.size());
    // knot_times_[next - 1] <= plan time < knot_times_[next]
    const int next_knot = static_cast<int>(
        std::upper_bound(knot_times_.begin(), knot_times_.end(), plan_time_) - knot_times_.begin());
    if (single && error > config_.recovery_trigger) {
      // The double-support knots around the plan time: the swing sole's planned pose before its
      // lift-off and after its landing.
      const int swing = down[0] ? 1 : 0;
      int previous = next_knot - 1, next = next_knot;
      while (previous >= 0 && !knot_double_[previous]) --previous;
      while (next < n && !knot_double_[next]) ++next;
      if (previous >= 0 && next < n) {
        const Eigen::Vector2d cp = capture_point_.head<2>();
        const double to_previous = (knot_soles_[previous][swing].head<2>() - cp).norm();
        const double to_next = (knot_soles_[next][swing].head<2>() - cp).norm();
        const int target = to_previous <= to_next ? previous : next;
        recovery_target_ = knot_times_[target];
        recovery_swing_ = swing;
        clock_ = Clock::kRecovering;
        ++recoveries_;
        spdlog::debug(
            "joint_trajectory t={:.2f} push recovery: capture error {:.3f} m on one leg, plan time "
            "{:.2f} -> {:.2f} (knot {}; swing sole {:.3f} m from the capture point, the other "
            "knot's {:.3f})",
            wall, error, plan_time_, recovery_target_, target, std::min(to_previous, to_next),
            std::max(to_previous, to_next));
      } else {
        pause("one leg, no double support around");
      }
    } else if (!settled && next_knot < n && knot_liftoff_[next_knot] &&
               plan_time_ + dt >= knot_times_[next_knot]) {
      // About to lift a sole off while the body still sways: wait at the lift-off.
      // (the paused clock below adds this tick's dt to the offset: the plan time stays there)
      plan_offset_ += plan_time_ - knot_times_[next_knot];
      pause("lift-off");
    }
  }
  switch (clock_) {
    case Clock::kRunning:
      break;
    case Clock::kRecovering: {
      const double step = config_.recovery_rate * dt;
      const double to_go = recovery_target_ - plan_time_;
      const double advance = std::abs(to_go) <= step ? to_go : std::copysign(step, to_go);
      plan_offset_ += dt - advance;
      // Caught: the swing sole is down (before the plan's knot, as the body fell towards it).
      if (std::abs(to_go) <= step || down[recovery_swing_]) {
        clock_ = Clock::kPaused;
        pause_start_ = wall;
      }
      break;
    }
    case Clock::kPaused: {
      plan_offset_ += dt;
      if (settled || wall - pause_start_ > config_.max_pause) {
        clock_ = Clock::kRunning;
        spdlog::debug(
            "joint_trajectory t={:.2f} plan time {:.2f} runs again after {:.2f} s: capture error "
            "{:.3f} m, COM {:.3f} m, velocity {:.3f} m/s",
            wall, wall - plan_offset_, wall - pause_start_, error, com_error_, velocity_error_);
      }
      break;
    }
  }
  plan_time_ = wall - plan_offset_;
}

ControllerResult JointTrajectoryController::Tick(RobotInterface& robot) {
  const RobotState& s = robot.State();
  if (knots_.empty()) {
    return ControllerResult::Failed(reason::kInvalidSegment, "tick before any segment");
  }
  if (!started_) {
    start_time_ = s.time;
    started_ = true;
    next_log_time_ = 0.0;
    last_planned_com_.reset();
  }
  const double dt = robot.ControlPeriod();
  // The first tick is at plan time 0; from the second on the clock advances (push recovery).
  if (s.time > start_time_) AdvancePlanTime(s, dt);
  const double t = plan_time_;
  const double wall = s.time - start_time_;
  const JointVector q_ref = ReferenceAt(t);
  const JointVector error = q_ref - s.q;
  const JointVector proportional =
      gait::ClampAbs(JointVector(config_.error_gain * error), config_.max_correction);
  // The legs-only terms ramp with the arms' contact, so that a hand's touch-down or lift-off
  // does not step the legs' commands.
  const double fade_step = dt / config_.support_fade_time;
  legs_only_weight_ =
      std::clamp(legs_only_weight_ + (ArmsFree(s) ? fade_step : -fade_step), 0.0, 1.0);
  const bool arms_free = legs_only_weight_ > 0.0;
  // One FK of the planned body per tick, shared by the COM feedback and the sag feedforward.
  const std::array<bool, 2> down = LegsDown(s);
  const bool legs_down = down[0] || down[1];
  const bool com_feedback = config_.balance_com_gain != 0.0;
  const bool sag = config_.sag_feedforward && legs_down;
  const bool swing = config_.swing_placement && legs_down && ArmsFree(s);
  std::optional<PlannedBody> planned;
  if (model_ != nullptr && arms_free && (com_feedback || sag || swing)) {
    planned = PlanBody(t, q_ref);
    if (last_planned_com_) planned->com_velocity = (planned->com - *last_planned_com_) / dt;
    last_planned_com_ = planned->com;
  } else {
    last_planned_com_.reset();
  }
  const PlannedBody* body = planned ? &*planned : nullptr;
  capture_valid_ = body != nullptr;
  if (body != nullptr) {
    // The capture error for the next tick's plan clock: the measured COM against the planned
    // one, ahead by the velocity error (as the balance feedback's lead), horizontal.
    gait::MeasureBody(*model_, s, fk_.get());
    const Eigen::Vector3d ahead = config_.balance_com_lead * s.torso_linear_velocity;
    capture_point_ = fk_->com + ahead;
    capture_error_ =
        fk_->com - body->com + config_.balance_com_lead * (-body->com_velocity) + ahead;
    capture_error_.z() = 0.0;
    com_error_ = (fk_->com - body->com).head<2>().norm();
    velocity_error_ = (s.torso_linear_velocity - body->com_velocity).head<2>().norm();
  }
  const JointVector sag_ff = SagFeedforward(s, sag ? body : nullptr, q_ref);
  const JointVector swing_fix = SwingPlacement(s, swing ? body : nullptr, q_ref, dt);
  robot.CommandJointPositions(q_ref + proportional +
                              legs_only_weight_ * (BalanceCorrection(s, t, body) + sag_ff) +
                              swing_fix);

  // The root is checked against the interpolated waypoint roots, never commanded.
  const Eigen::Vector3d root_error = s.torso_position - RootPositionAt(t);
  last_root_error_ = root_error.norm();
  if (wall >= next_log_time_ && spdlog::should_log(spdlog::level::debug)) {
    next_log_time_ = wall + 0.25;
    const auto knot = std::upper_bound(knot_times_.begin(), knot_times_.end(), t);
    spdlog::debug(
        "joint_trajectory t={:.2f} plan {:.2f} knot {}/{} legs down {} {} root error ({:.3f} "
        "{:.3f} {:.3f}) torso velocity ({:.3f} {:.3f} {:.3f}) capture error {:.3f}",
        wall, t, knot - knot_times_.begin(), knot_times_.size(), down[0], down[1], root_error.x(),
        root_error.y(), root_error.z(), s.torso_linear_velocity.x(), s.torso_linear_velocity.y(),
        s.torso_linear_velocity.z(), capture_valid_ ? capture_error_.norm() : -1.0);
  }
  if (t > knot_times_.front() && last_root_error_ > config_.abort_root_distance) {
    std::ostringstream m;
    m << "torso " << last_root_error_ << " m from the planned root at t=" << wall
      << " s into the segment (plan time " << t << " s; abort at " << config_.abort_root_distance
      << " m)";
    return ControllerResult::Failed(reason::kTrackingError, m.str());
  }
  const Knot& goal = knots_.back();
  last_joint_error_ = (goal.q - s.q).head<kNumLimbJoints>().cwiseAbs().maxCoeff();
  if (t < knot_times_.back()) return ControllerResult::Running();
  if (end_reached_time_ < 0) end_reached_time_ = wall;
  const double root_position_error = (s.torso_position - goal.root_position).norm();
  const double root_orientation_error = AngleBetween(s.torso_orientation, goal.root_orientation);
  const bool at_rest =
      s.qd.head<kNumLimbJoints>().cwiseAbs().maxCoeff() < config_.settle_velocity &&
      s.torso_linear_velocity.norm() < config_.settle_velocity;
  if (last_joint_error_ <= config_.joint_tolerance &&
      root_position_error <= config_.root_position_tolerance &&
      root_orientation_error <= config_.root_orientation_tolerance && at_rest) {
    return ControllerResult::Succeeded();
  }
  if (wall > end_reached_time_ + config_.settle_timeout) {
    std::ostringstream m;
    m << "last waypoint not reached " << config_.settle_timeout << " s after its time: joint error "
      << last_joint_error_ << " rad (tolerance " << config_.joint_tolerance << "), torso "
      << root_position_error << " m / " << root_orientation_error
      << " rad from the waypoint root (tolerances " << config_.root_position_tolerance << " m / "
      << config_.root_orientation_tolerance << " rad)" << (at_rest ? "" : ", still moving");
    return ControllerResult::Failed(reason::kTimeout, m.str());
  }
  return ControllerResult::Running();
}

}  // namespace hmp::controllers
