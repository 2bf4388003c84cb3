#include "controllers/crawl_controller.h"

#include <algorithm>
#include <cmath>

#include "controllers/config_schema.h"
#include "controllers/quasi_static_gait.h"

namespace hmp::controllers {
namespace {

using gait::Blend;
using gait::Rz;
using gait::Where;
using gait::WrapAngle;
using planner::CrawlPose;

constexpr double kGravity = 9.81;

// The crawl orientation for a heading: torso pitched 90 degrees forward (its z axis, the head
// direction, along the heading).
Eigen::Matrix3d CrawlOrientation(double yaw) {
  return Rz(yaw) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

// Heading of a crawling torso: where its z axis points, projected on the floor.
double CrawlHeading(const Eigen::Matrix3d& r) { return std::atan2(r(1, 2), r(0, 2)); }

// Weight share of each support so that the shares' centroid is the COM (barycentric for three,
// minimum norm for four), clipped to >= 0 and renormalised.
std::array<double, kNumLimbs> Shares(const std::array<Eigen::Vector3d, kNumLimbs>& feet,
                                     const std::array<bool, kNumLimbs>& support,
                                     const Eigen::Vector2d& com) {
  std::array<int, kNumLimbs> ids{};
  int n = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (support[i]) ids[n++] = i;
  }
  std::array<double, kNumLimbs> share{};
  // Fixed maximum sizes: no heap allocation in the 500 Hz loop.
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kNumLimbs> a(3, n);
  for (int k = 0; k < n; ++k) a.col(k) << feet[ids[k]].x(), feet[ids[k]].y(), 1.0;
  const Eigen::Vector3d b(com.x(), com.y(), 1.0);
  const Eigen::Matrix3d normal = a * a.transpose();
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kNumLimbs, 1> w =
      a.transpose() * normal.ldlt().solve(b);
  double sum = 0.0;
  for (int k = 0; k < n; ++k) sum += std::max(0.0, w[k]);
  for (int k = 0; k < n; ++k) share[ids[k]] = sum > 0 ? std::max(0.0, w[k]) / sum : 1.0 / n;
  return share;
}

// Tilt of a crawling torso from the crawl orientation of its own heading.
Eigen::AngleAxisd BodyTilt(const Eigen::Matrix3d& r) {
  return Eigen::AngleAxisd(r * CrawlOrientation(CrawlHeading(r)).transpose());
}

}  // namespace

CrawlConfig CrawlConfig::FromYamlFile(const std::string& path) {
  return LoadConfigFile(path).crawl;
}

CrawlController::CrawlController(CrawlConfig config, const planner::RobotModel& model)
    : config_(config), model_(model), kin_(model) {}

bool CrawlController::CheckPose(const CrawlPose& p, const Pose& before, int index,
                                ControllerResult* failure) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(p.yaw)) {
    *failure =
        ControllerResult::Failed(reason::kInvalidSegment, Where(index) + ": non-finite pose");
    return false;
  }
  auto unreachable = [&](const std::string& why) {
    *failure = ControllerResult::Failed(reason::kWaypointUnreachable, Where(index) + ": " + why);
    return false;
  };
  const double move = std::hypot(p.x - before.com.x(), p.y - before.com.y());
  if (move > config_.max_translation) {
    return unreachable("moves the COM " + std::to_string(move) + " m, allowed " +
                       std::to_string(config_.max_translation) + " m per pose");
  }
  const double turn = std::abs(WrapAngle(p.yaw - before.yaw));
  if (turn > config_.max_yaw) {
    return unreachable("turns " + std::to_string(turn) + " rad, allowed " +
                       std::to_string(config_.max_yaw) + " rad per pose");
  }
  if (std::abs(p.z - before.com.z()) > config_.max_height_change) {
    return unreachable("changes the COM height by " + std::to_string(p.z - before.com.z()) +
                       " m: crawling keeps the body height (use a full-body transition)");
  }
  return true;
}

bool CrawlController::CheckPoses(const std::vector<CrawlPose>& list, Pose before,
                                 ControllerResult* failure) const {
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!CheckPose(list[i], before, static_cast<int>(i), failure)) return false;
    before = {Eigen::Vector3d(list[i].x, list[i].y, list[i].z), list[i].yaw};
  }
  return true;
}

CrawlController::Pose CrawlController::QueuePoses(const std::vector<CrawlPose>& list, Pose before) {
  for (const CrawlPose& p : list) {
    QueuePose(p, before);
    before = {Eigen::Vector3d(p.x, p.y, p.z), p.yaw};
  }
  return before;
}

void CrawlController::QueuePose(const CrawlPose& p, const Pose& before) {
  const Eigen::Vector3d to(p.x, p.y, p.z);
  const double turn = WrapAngle(p.yaw - before.yaw);
  const double move = (to - before.com).head<2>().norm();
  const int n =
      std::max({1, static_cast<int>(std::ceil(move / config_.max_cycle_translation - 1e-9)),
                static_cast<int>(std::ceil(std::abs(turn) / config_.max_cycle_yaw - 1e-9))});
  for (int k = 1; k <= n; ++k) {
    const double f = static_cast<double>(k) / n;
    cycles_.push_back({before.com + f * (to - before.com), before.yaw + f * turn});
  }
}

ControllerResult CrawlController::Accept(const planner::Segment& segment, const RobotState& state) {
  const ControllerResult refused =
      gait::CheckSegment<CrawlPose>(segment, state, "crawl controller takes crawl segments, got ",
                                    "crawl segment is not executable");
  if (refused.status != ControllerStatus::kRunning) return refused;
  const auto& list = segment.As<CrawlPose>();
  Measure(state);
  const Eigen::Matrix3d r = state.torso_orientation.toRotationMatrix();
  if (std::acos(std::clamp(r(2, 2), -1.0, 1.0)) < 1.0) {
    return ControllerResult::Failed(reason::kInvalidSegment,
                                    "the robot is not on all fours (start from the crawl posture)");
  }
  Pose start{com_measured_, CrawlHeading(r)};
  Pose before = start;
  ControllerResult failure;
  if (!CheckPoses(list, before, &failure)) return failure;
  // Accepted: set up from the measured state; nothing has moved.
  cycles_.clear();
  before = start;
  before = QueuePoses(list, before);
  last_ = before;
  has_waypoints_ = true;
  nominal_ = state.q;
  const Eigen::Matrix3d heading_inv = Rz(start.yaw).transpose();
  for (int i = 0; i < kNumLimbs; ++i) {
    offsets_[i] = heading_inv * (sole_measured_[i] - com_measured_);
    feet_[i] = sole_measured_[i];
    foot_yaw_[i] = gait::HeadingOf(kin_.SolePose(static_cast<Limb>(i)).linear());
  }
  torso_offset_ = heading_inv * (state.torso_position - com_measured_);
  body_ = body_from_ = start;
  pending_yaw_ = start.yaw;
  com_desired_ = start.com;
  com_integral_.setZero();
  heading_integral_ = 0.0;
  swing_ = -1;
  has_last_command_ = false;
  ankle_offset_.setZero();
  phase_ = Phase::kStart;  // the first tick begins the first creep cycle
  clock_ = {};
  const double cycle = 4 * (config_.shift_time + config_.swing_time + config_.land_time);
  allowed_time_ = config_.timeout_factor *
                      (cycles_.size() * cycle + config_.body_time + config_.final_hold_time) +
                  config_.timeout_margin;
  return ControllerResult::Running();
}

ControllerResult CrawlController::Append(const planner::Segment& more) {
  if (!has_waypoints_)
    return ControllerResult::Failed(reason::kInvalidSegment, "Append before Accept");
  if (!more.Holds<CrawlPose>() || !more.executable) {
    return ControllerResult::Failed(reason::kInvalidSegment,
                                    "appended waypoints must be executable crawl poses");
  }
  const auto& list = more.As<CrawlPose>();
  Pose before = last_;
  ControllerResult failure;
  if (!CheckPoses(list, before, &failure)) return failure;
  const std::size_t old = cycles_.size();
  before = last_;
  before = QueuePoses(list, before);
  last_ = before;
  const double cycle = 4 * (config_.shift_time + config_.swing_time + config_.land_time);
  allowed_time_ += config_.timeout_factor * (cycles_.size() - old) * cycle;
  if (phase_ == Phase::kDone) phase_ = Phase::kFinalHold;
  return ControllerResult::Running();
}

double CrawlController::PhaseDuration(Phase phase) const {
  switch (phase) {
    case Phase::kShift:
      return config_.shift_time;
    case Phase::kSwing:
      return config_.swing_time;
    case Phase::kLand:
      return config_.land_time;
    case Phase::kBody:
      return config_.body_time;
    case Phase::kFinalHold:
      return config_.final_hold_time;
    default:
      return 0.0;
  }
}

Eigen::Vector3d CrawlController::SoleSpot(const Pose& pose, int limb) const {
  Eigen::Vector3d spot = pose.com + Rz(pose.yaw) * offsets_[limb];
  spot.z() = feet_[limb].z();  // the floor under that sole stays where it is
  return spot;
}

void CrawlController::BeginCycle(double now) {
  target_ = cycles_.front();
  cycles_.pop_front();
  // Creep order: hind then front limb on one side, then the other side; reversed going backward
  // so that a lifted limb never has to reach past the COM shift.
  const Eigen::Vector2d heading(std::cos(body_.yaw), std::sin(body_.yaw));
  const bool backward = (target_.com - body_.com).head<2>().dot(heading) < -1e-6;
  const int ll = LimbIndex(Limb::kLeftLeg), rl = LimbIndex(Limb::kRightLeg);
  const int la = LimbIndex(Limb::kLeftArm), ra = LimbIndex(Limb::kRightArm);
  order_ = backward ? std::array<int, kNumLimbs>{la, ll, ra, rl}
                    : std::array<int, kNumLimbs>{ll, la, rl, ra};
  limb_step_ = 0;
  BeginShift(now);
}

void CrawlController::BeginShift(double now) {
  const int limb = order_[limb_step_];
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i = 0; i < kNumLimbs; ++i) {
    if (i != limb) centroid += feet_[i] / 3.0;
  }
  body_from_ = body_;
  body_.com.head<2>() = centroid.head<2>();
  body_.yaw = pending_yaw_;
  body_.com.z() = target_.com.z();
  phase_ = Phase::kShift;
  phase_start_ = now;
}

void CrawlController::AdvancePhases(double now) {
  for (int guard = 0; guard < 8; ++guard) {
    const bool waiting = phase_ == Phase::kFinalHold || phase_ == Phase::kDone;
    if (waiting) {
      if (cycles_.empty()) return;
      BeginCycle(now);
      continue;
    }
    if (now - phase_start_ < PhaseDuration(phase_)) return;
    const double end = phase_start_ + PhaseDuration(phase_);
    switch (phase_) {
      case Phase::kShift: {
        swing_ = order_[limb_step_];
        swing_from_ = feet_[swing_];
        swing_to_ = SoleSpot(target_, swing_);
        swing_yaw_from_ = foot_yaw_[swing_];
        swing_yaw_to_ = target_.yaw;
        phase_ = Phase::kSwing;
        phase_start_ = end;
        break;
      }
      case Phase::kSwing:
        feet_[swing_] = swing_to_;
        foot_yaw_[swing_] = swing_yaw_to_;
        phase_ = Phase::kLand;
        phase_start_ = end;
        break;
      case Phase::kLand: {
        // Re-anchor the landed sole where it really is on the floor (x, y, heading); its height
        // stays the floor's, so that landing transients do not accumulate into a body tilt.
        feet_[swing_].head<2>() = sole_measured_[swing_].head<2>();
        foot_yaw_[swing_] = gait::HeadingOf(kin_.SolePose(static_cast<Limb>(swing_)).linear());
        swing_ = -1;
        if (++limb_step_ < kNumLimbs) {
          BeginShift(end);
        } else if (!cycles_.empty()) {
          // The next cycle's first weight shift also carries the body onto this cycle's heading;
          // no separate body motion in between (it would only move the COM twice).
          pending_yaw_ = target_.yaw;
          BeginCycle(end);
        } else {
          body_from_ = body_;
          body_ = target_;
          phase_ = Phase::kBody;
          phase_start_ = end;
        }
        break;
      }
      case Phase::kStart:
      case Phase::kBody:
        if (!cycles_.empty()) {
          BeginCycle(end);
        } else {
          phase_ = Phase::kFinalHold;
          phase_start_ = end;
        }
        break;
      default:
        return;
    }
  }
}

void CrawlController::Measure(const RobotState& s) {
  gait::MeasureBody(model_, s, &kin_);
  com_measured_ = kin_.com;
  for (int i = 0; i < kNumLimbs; ++i) {
    sole_measured_[i] = kin_.SolePose(static_cast<Limb>(i)).translation();
  }
}

void CrawlController::RelaxInternalForces(const RobotState& s, double dt) {
  if (config_.force_relax_rate <= 0 || dt <= 0) return;
  constexpr double kMinLoad = 50.0;  // N
  double total_load = 0.0;
  Eigen::Vector2d net = Eigen::Vector2d::Zero();
  std::array<bool, kNumLimbs> relax{};
  for (int i = 0; i < kNumLimbs; ++i) {
    const Eigen::Vector3d& f = s.contacts[i].force_world;
    relax[i] = i != swing_ && f.z() > kMinLoad;
    if (!relax[i]) continue;
    total_load += f.z();
    net += f.head<2>();
  }
  if (total_load <= 0) return;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!relax[i]) continue;
    const Eigen::Vector3d& f = s.contacts[i].force_world;
    const Eigen::Vector2d internal = f.head<2>() - net * (f.z() / total_load);
    feet_[i].head<2>() += config_.force_relax_rate * dt * internal;
  }
}

JointVector CrawlController::ComputeCommand(const RobotState& s, const Eigen::Matrix3d& measured,
                                            const Eigen::AngleAxisd& tilt, double dt) {
  const double duration = std::max(1e-6, PhaseDuration(phase_));
  const double u = std::clamp((s.time - phase_start_) / duration, 0.0, 1.0);
  const double blend = Blend(u);
  const bool moving_body = phase_ == Phase::kShift || phase_ == Phase::kBody;
  com_desired_ = moving_body ? body_from_.com + blend * (body_.com - body_from_.com) : body_.com;
  const double yaw =
      moving_body ? body_from_.yaw + blend * WrapAngle(body_.yaw - body_from_.yaw) : body_.yaw;

  std::array<Eigen::Vector3d, kNumLimbs> feet = feet_;
  std::array<double, kNumLimbs> foot_yaw = foot_yaw_;
  if (phase_ == Phase::kSwing && swing_ >= 0) {
    const gait::SwingProfile swing = gait::SwingAt(u);
    feet[swing_] = swing_from_ + swing.travel * (swing_to_ - swing_from_);
    feet[swing_].z() += config_.lift_height * swing.lift;
    foot_yaw[swing_] = swing_yaw_from_ + swing.travel * WrapAngle(swing_yaw_to_ - swing_yaw_from_);
  }

  // COM feedback (PI, x y z) on the commanded body position.
  const Eigen::Vector3d correction = gait::ClampedPi<Eigen::Vector3d>(
      com_desired_ - com_measured_, Eigen::Vector3d::Zero(), config_.com_kp, config_.com_ki, dt,
      config_.max_com_correction, &com_integral_);

  // Tilt feedback: counter-rotate the commanded body by the measured tilt.
  const double counter = std::clamp(config_.tilt_kp * tilt.angle(), -config_.max_tilt_correction,
                                    config_.max_tilt_correction);
  // Heading feedback (PI) on the commanded body's turn.
  const double turn = gait::ClampedPi<double>(WrapAngle(yaw - CrawlHeading(measured)), 0.0,
                                              config_.heading_kp, config_.heading_ki, dt,
                                              config_.max_heading_correction, &heading_integral_);
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
  torso.linear() =
      Eigen::AngleAxisd(-counter, tilt.axis()).toRotationMatrix() * CrawlOrientation(yaw + turn);
  torso.translation() = com_desired_ + correction + Rz(yaw) * torso_offset_;
  const Eigen::Isometry3d torso_inv = torso.inverse();

  JointVector command = nominal_;
  std::array<bool, kNumLimbs> support{};
  for (int i = 0; i < kNumLimbs; ++i) {
    const Eigen::Isometry3d sole = gait::FlatPose(feet[i], foot_yaw[i]);
    Eigen::Isometry3d target = torso_inv * sole;
    // A swinging sole is oriented from the measured torso, so that it lands flat whatever the
    // body's tilt (a toe-down sole would touch with its hook first; only 7 mm of clearance).
    if (i == swing_) target.linear() = measured.transpose() * sole.linear();
    gait::CommandLimbPose(model_, static_cast<Limb>(i), target, &nominal_, &command);
    support[i] = i != swing_;
    if (config_.ankle_admittance_rate > 0) {
      // Ankle pitch and roll of a supporting sole: the target creeps towards the measured angle
      // (the servo's error, its torque, to zero), so that the sole settles flat on the floor
      // whatever the body's tilt; a swinging sole returns to its kinematic target. A hand's
      // wrist roll only if asked: a free wrist roll let the hands roll outwards and slide apart.
      constexpr double kSwingReturnRate = 10.0;  // 1/s
      const int last = IsLeg(static_cast<Limb>(i)) || config_.wrist_roll_admittance ? 5 : 4;
      for (int j = 4; j <= last; ++j) {
        const int k = i * kJointsPerLimb + j;
        double& offset = ankle_offset_[k];
        if (support[i]) {
          offset += dt * config_.ankle_admittance_rate * (s.q[k] - (command[k] + offset));
        } else {
          offset -= std::min(1.0, dt * kSwingReturnRate) * offset;
        }
        offset = std::clamp(offset, -0.2, 0.2);
        command[k] += offset;
      }
    }
  }

  // Damping: the position servos have no velocity gain and the joints little damping, so the
  // body rings on its limbs; offset each limb joint's target by kd/kp times its velocity error
  // (commanded minus measured, from the encoders).
  if (config_.joint_damping_time > 0 && has_last_command_ && dt > 0) {
    for (int k = 0; k < kNumLimbJoints; ++k) {
      const double qd_command = (command[k] - last_command_[k]) / dt;
      const double offset = std::clamp(config_.joint_damping_time * (qd_command - s.qd[k]),
                                       -config_.max_damping_offset, config_.max_damping_offset);
      last_command_[k] = command[k];
      command[k] += offset;
    }
  } else {
    last_command_ = command;
  }
  has_last_command_ = true;

  // Servo sag feedforward from the planned weight share of each supporting sole.
  if (config_.sag_feedforward) {
    const auto share = Shares(feet, support, com_desired_.head<2>());
    const double weight = model_.total_mass() * kGravity;
    const gait::ServoSag servo{config_.servo_kp, config_.max_feedforward, 1.0};
    for (int i = 0; i < kNumLimbs; ++i) {
      if (!support[i] || share[i] <= 0.0) continue;
      gait::AddSagFeedforward(model_, static_cast<Limb>(i), torso.linear(), share[i] * weight,
                              nullptr, servo, &command);
    }
  }
  return command;
}

ControllerResult CrawlController::Tick(RobotInterface& robot) {
  const RobotState& s = robot.State();
  if (phase_ == Phase::kIdle) {
    return ControllerResult::Failed(reason::kInvalidSegment, "Tick before a segment was accepted");
  }
  if (clock_.Start(s.time)) phase_start_ = s.time;
  const double dt = clock_.Dt(s.time, robot.ControlPeriod());
  Measure(s);

  const Eigen::Matrix3d r = s.torso_orientation.toRotationMatrix();
  const Eigen::AngleAxisd body_tilt = BodyTilt(r);
  // Falls are judged by the harness from the physics state (sim/fall_detector.h), not here.
  if (s.time - clock_.segment_start > allowed_time_) {
    return ControllerResult::Failed(reason::kTimeout,
                                    std::to_string(cycles_.size()) + " creep cycles left after " +
                                        std::to_string(s.time - clock_.segment_start) + " s");
  }
  AdvancePhases(s.time);
  RelaxInternalForces(s, dt);
  robot.CommandJointPositions(ComputeCommand(s, r, body_tilt, dt));

  if (phase_ == Phase::kFinalHold || phase_ == Phase::kDone) {
    const ControllerResult judged = gait::JudgeFinalHold(
        phase_ == Phase::kDone, s.time - phase_start_,
        (com_measured_.head<2>() - last_.com.head<2>()).norm(), config_.final_hold_time,
        config_.goal_tolerance, "COM", "the last pose");
    if (judged.status == ControllerStatus::kSucceeded) phase_ = Phase::kDone;
    return judged;
  }
  return ControllerResult::Running();
}

}  // namespace hmp::controllers
