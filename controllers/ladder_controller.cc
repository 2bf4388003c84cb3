#include "controllers/ladder_controller.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "controllers/config_schema.h"
#include "controllers/quasi_static_gait.h"

namespace hmp::controllers {
namespace {

using planner::LadderGrasp;

// Horizontal direction the hooks face (towards the ladder): the mean of the target frames' x axes.
Eigen::Vector3d Forward(const LadderGrasp& g) {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const auto& t : g.targets) f += t.orientation * Eigen::Vector3d::UnitX();
  f.z() = 0.0;
  if (f.norm() < 1e-6) return Eigen::Vector3d::UnitX();
  return f.normalized();
}

}  // namespace

LadderConfig LadderConfig::FromYamlFile(const std::string& path) {
  return LoadConfigFile(path).ladder;
}

Eigen::Isometry3d LadderController::TorsoPoseFor(const LadderGrasp& grasp) const {
  if (grasp.torso) {
    return planner::MakePose(grasp.torso->Position(), grasp.torso->Orientation());
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& t : grasp.targets) mean += t.position / kNumLimbs;
  const Eigen::Vector3d forward = Forward(grasp);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() =
      mean - config_.torso_back * forward + config_.torso_up * Eigen::Vector3d::UnitZ();
  pose.linear() = Eigen::AngleAxisd(std::atan2(forward.y(), forward.x()), Eigen::Vector3d::UnitZ())
                      .toRotationMatrix();
  return pose;
}

Eigen::Vector3d LadderController::EstimateLoad(Limb limb, const RobotState& s,
                                               const Eigen::Vector3d& point) const {
  const int base = LimbIndex(limb) * kJointsPerLimb;
  const planner::LimbJoints q = planner::LimbSegment(s.q, limb);
  std::array<Eigen::Isometry3d, kJointsPerLimb> frames;
  planner::LimbFrames(model_, limb, q, &frames);
  const planner::LimbChain& chain = model_.limb(limb);
  const Eigen::Matrix3d r = s.torso_orientation.normalized().toRotationMatrix();
  const Eigen::Vector3d gravity = r.transpose() * Eigen::Vector3d(0.0, 0.0, -9.81);  // torso frame
  const Eigen::Vector3d hook = frames.back() * point;
  Eigen::Matrix<double, kJointsPerLimb, 3> jt;
  Eigen::Matrix<double, kJointsPerLimb, 1> rhs;
  double mass = 0.0;                                  // of the links beyond joint j
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();   // their mass times COM (torso frame)
  for (int j = kJointsPerLimb - 1; j >= 0; --j) {
    const planner::LinkInfo& link = model_.links()[chain.links[j]];
    mass += link.mass;
    moment += link.mass * (frames[j] * link.com);
    const Eigen::Vector3d axis = frames[j].linear() * link.axis;
    const Eigen::Vector3d origin = frames[j].translation();
    jt.row(j) = axis.cross(hook - origin).transpose();
    const double tau_gravity = axis.dot((moment - mass * origin).cross(gravity));
    const double command =
        std::clamp(q_cmd_[base + j], limits_.lower[base + j], limits_.upper[base + j]);
    const double tau_servo = std::clamp(config_.servo_kp[j] * (command - q[j]),
                                        -limits_.effort[base + j], limits_.effort[base + j]);
    rhs[j] = -(tau_servo + tau_gravity);
  }
  const Eigen::Vector3d load = (jt.transpose() * jt).ldlt().solve(jt.transpose() * rhs);
  return r * load;
}

Eigen::Vector3d LadderController::HookSectorLoad(const Eigen::Vector3d& f) const {
  // In the hook's plane: the angle from the tip's normal towards the bar's.
  const double widen = config_.hold_friction_angle;
  Eigen::Vector2d in_plane(f.x(), f.z());
  const double angle = std::atan2(in_plane.y(), in_plane.x());
  const double lo = -widen, hi = 0.5 * M_PI + widen;
  const double mid = 0.25 * M_PI;
  if (std::abs(std::remainder(angle - mid, 2 * M_PI)) > 0.75 * M_PI || in_plane.norm() < 1e-9) {
    in_plane.setZero();  // pulling straight out of the mouth: ask for the middle
  } else if (angle < lo || angle > hi) {
    const double edge = angle < lo && angle > mid - M_PI ? lo : hi;
    const Eigen::Vector2d e(std::cos(edge), std::sin(edge));
    in_plane = std::max(0.0, in_plane.dot(e)) * e;  // nearest load on the sector's edge
  }
  const Eigen::Vector2d middle(std::cos(mid), std::sin(mid));
  const double along_middle = in_plane.dot(middle);
  if (along_middle < config_.hold_load) in_plane += (config_.hold_load - along_middle) * middle;
  const double n = in_plane.norm();
  const double axial = std::clamp(f.y(), -config_.hold_axial * n, config_.hold_axial * n);
  return Eigen::Vector3d(in_plane.x(), axial, in_plane.y());
}

int LadderController::UnloadingLimb() const {
  if (phase_ != Phase::kUnload || moves_.empty() || moves_.front().torso_only) return -1;
  return LimbIndex(moves_.front().limb);
}

void LadderController::UpdateHoldOffsets(const RobotState& s, double dt) {
  if (config_.hold_gain <= 0.0) {  // hooks held where they latched; the loads only for the log
    for (auto& o : hold_offset_) o.setZero();
    if (!spdlog::should_log(spdlog::level::debug)) return;
  }
  gait::MeasureBody(model_, s, &fk_);
  // The supports: latched hooks and standing soles of the limbs not moving.
  enum class Kind { kNone, kHook, kSole };
  std::array<Kind, kNumLimbs> kind{};
  std::array<Eigen::Vector3d, kNumLimbs> point, load, desired;
  std::array<Eigen::Matrix3d, kNumLimbs> frame;
  for (int l = 0; l < kNumLimbs; ++l) {
    point[l] = load[l] = desired[l] = Eigen::Vector3d::Zero();
    frame[l] = Eigen::Matrix3d::Identity();
  }
  const int unloading = UnloadingLimb();
  int n = 0;
  for (int l = 0; l < kNumLimbs; ++l) {
    const Limb limb = static_cast<Limb>(l);
    if (MovingLimb() == l) continue;
    const planner::LimbChain& chain = model_.limb(limb);
    if (current_.hooked[l] && s.latched[l]) {
      kind[l] = Kind::kHook;
      point[l] = fk_.HookPose(limb).translation();
      frame[l] = fk_.HookPose(limb).linear();
      load[l] = EstimateLoad(limb, s, chain.hook_offset);
    } else if (s.contacts[l].in_contact) {
      kind[l] = Kind::kSole;
      point[l] = fk_.SolePose(limb).translation();
      frame[l] = fk_.SolePose(limb).linear();
      load[l] = EstimateLoad(limb, s, chain.sole_offset);
    } else {
      continue;
    }
    desired[l] = load[l];
    ++n;
  }
  // Redistribution: alternate between each support's own set (a hook's sector, the unloading
  // limb's ramp; a sole takes any load) and the loads with the measured net force and moment
  // (about the torso): the least change that restores them.
  Eigen::Matrix<double, 6, 1> net = Eigen::Matrix<double, 6, 1>::Zero();
  const Eigen::Vector3d c = s.torso_position;
  for (int l = 0; l < kNumLimbs; ++l) {
    if (kind[l] == Kind::kNone) continue;
    net.head<3>() += load[l];
    net.tail<3>() += (point[l] - c).cross(load[l]);
  }
  const double ramp =
      unloading >= 0 ? std::clamp((s.time - phase_start_) / config_.unload_time, 0.0, 1.0) : 0.0;
  if (n >= 2) {
    Eigen::Matrix<double, 6, 6> aat = Eigen::Matrix<double, 6, 6>::Zero();
    for (int l = 0; l < kNumLimbs; ++l) {
      if (kind[l] == Kind::kNone) continue;
      Eigen::Matrix3d cross;
      const Eigen::Vector3d r = point[l] - c;
      cross << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
      Eigen::Matrix<double, 6, 3> a;
      a.topRows<3>().setIdentity();
      a.bottomRows<3>() = cross;
      aat += a * a.transpose();
    }
    aat += 1e-6 * Eigen::Matrix<double, 6, 6>::Identity();
    const auto solver = aat.ldlt();
    for (int iter = 0; iter < 20; ++iter) {
      for (int l = 0; l < kNumLimbs; ++l) {
        if (kind[l] == Kind::kNone) continue;
        if (l == unloading) {
          desired[l] = (1.0 - gait::Blend(ramp)) * unload_from_;
        } else if (kind[l] == Kind::kHook) {
          desired[l] = frame[l] * HookSectorLoad(frame[l].transpose() * desired[l]);
        } else {
          Eigen::Vector3d f = desired[l];
          f.z() = std::max(f.z(), 0.0);
          const double h = f.head<2>().norm(), limit = config_.sole_friction * f.z();
          if (h > limit) f.head<2>() *= limit / h;
          desired[l] = f;
        }
      }
      Eigen::Matrix<double, 6, 1> now = Eigen::Matrix<double, 6, 1>::Zero();
      for (int l = 0; l < kNumLimbs; ++l) {
        if (kind[l] == Kind::kNone) continue;
        now.head<3>() += desired[l];
        now.tail<3>() += (point[l] - c).cross(desired[l]);
      }
      const Eigen::Matrix<double, 6, 1> lambda = solver.solve(net - now);
      for (int l = 0; l < kNumLimbs; ++l) {
        if (kind[l] == Kind::kNone) continue;
        desired[l] += lambda.head<3>() + lambda.tail<3>().cross(point[l] - c);
      }
    }
  }
  for (int l = 0; l < kNumLimbs; ++l) {
    // Hooks move their hold targets; so does a sole bringing its load to zero. Other soles stand.
    const bool adjust = config_.hold_gain > 0.0 && n >= 2 &&
                        (kind[l] == Kind::kHook || (kind[l] == Kind::kSole && l == unloading));
    if (!adjust) {
      if (kind[l] == Kind::kNone || config_.hold_gain <= 0.0) hold_offset_[l].setZero();
      continue;
    }
    // The support's load grows along u as the limb pushes it along -u.
    hold_offset_[l] -= config_.hold_gain * dt * (desired[l] - load[l]);
    const double norm = hold_offset_[l].norm();
    if (norm > config_.max_hold_offset) hold_offset_[l] *= config_.max_hold_offset / norm;
  }
  est_load_ = load;
  desired_load_ = desired;
}

ControllerResult LadderController::CheckGrasp(const LadderGrasp& g,
                                              const std::string& where) const {
  for (int l = 0; l < kNumLimbs; ++l) {
    const auto& t = g.targets[l];
    if (!t.position.allFinite() || !t.orientation.coeffs().allFinite()) {
      return ControllerResult::Failed(reason::kInvalidSegment,
                                      where + ": target of " + kLimbNames[l] + " is not finite");
    }
  }
  const Eigen::Isometry3d torso = TorsoPoseFor(g);
  for (int l = 0; l < kNumLimbs; ++l) {
    const Limb limb = static_cast<Limb>(l);
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = g.targets[l].position;
    target.linear() = g.targets[l].orientation.normalized().toRotationMatrix();
    const planner::IkResult ik =
        planner::SolveLimbPose(model_, limb, torso.inverse() * target, planner::LimbJoints::Zero(),
                               {}, planner::EndFrame::kHook);
    if (!ik.ok()) {
      std::ostringstream m;
      m << where << ": " << kLimbNames[l] << " hook target (" << g.targets[l].position.transpose()
        << ") is not reachable from the torso pose the controller keeps ("
        << torso.translation().transpose() << "): " << planner::ToString(ik.status) << " "
        << ik.message;
      return ControllerResult::Failed(reason::kWaypointUnreachable, m.str());
    }
  }
  return ControllerResult::Succeeded();
}

ControllerResult LadderController::Validate(const planner::Segment& segment) const {
  if (!segment.Holds<LadderGrasp>()) {
    return ControllerResult::Failed(reason::kInvalidSegment,
                                    std::string("ladder controller got a ") +
                                        planner::ToString(segment.representation()) + " segment");
  }
  const auto& list = segment.As<LadderGrasp>();
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string where = "waypoints[" + std::to_string(i) + "]";
    ControllerResult r = CheckGrasp(list[i], where);
    if (r.status == ControllerStatus::kFailed) return r;
    if (i == 0) continue;
    for (int l = 0; l < kNumLimbs; ++l) {
      const double step = (list[i].targets[l].position - list[i - 1].targets[l].position).norm();
      if (step > config_.max_limb_step) {
        std::ostringstream m;
        m << where << ": " << kLimbNames[l] << " moves " << step << " m, more than the "
          << config_.max_limb_step << " m one limb move can reach";
        return ControllerResult::Failed(reason::kWaypointUnreachable, m.str());
      }
    }
  }
  return ControllerResult::Succeeded();
}

void LadderController::PlanMoves(int waypoint) {
  moves_.clear();
  if (waypoint >= static_cast<int>(grasps_.size())) return;
  const LadderGrasp& g = grasps_[waypoint];
  Eigen::Vector3d rise = Eigen::Vector3d::Zero();
  for (int l = 0; l < kNumLimbs; ++l) rise += g.targets[l].position - current_.targets[l].position;
  const bool up = rise.z() >= 0.0;
  // Up: arms lead (the legs push the body after them); down: legs lead.
  const std::vector<Limb> order =
      up ? std::vector<Limb>{Limb::kLeftArm, Limb::kRightArm, Limb::kLeftLeg, Limb::kRightLeg}
         : std::vector<Limb>{Limb::kLeftLeg, Limb::kRightLeg, Limb::kLeftArm, Limb::kRightArm};
  for (Limb limb : order) {
    const int l = LimbIndex(limb);
    // A limb moves when its planned target changes and it is not already there: a hook latched
    // a centimetre off its nominal target stays (re-hooking it would only risk the hold).
    const bool moves =
        (g.targets[l].position - planned_.targets[l].position).norm() > 0.01 &&
        (g.targets[l].position - current_.targets[l].position).norm() > config_.reach_tolerance;
    const bool hook_change = g.hooked[l] != current_.hooked[l];
    // A hook held where it latched but asked to sit on its bar turned by more than
    // `rehook_angle` (a hook latched at the mount's steep tilt, which a hanging body's pull
    // would slide off) is lifted off and seated again.
    const bool turns = g.hooked[l] && config_.rehook_angle > 0.0 &&
                       current_.targets[l].orientation.normalized().angularDistance(
                           g.targets[l].orientation.normalized()) > config_.rehook_angle;
    if (moves || hook_change || turns) moves_.push_back({waypoint, limb});
  }
  if (moves_.empty() && g.torso) moves_.push_back({waypoint, Limb::kLeftArm, true});
}

ControllerResult LadderController::Accept(const planner::Segment& segment,
                                          const RobotState& state) {
  ControllerResult valid = Validate(segment);
  if (valid.status == ControllerStatus::kFailed) return valid;
  grasps_ = segment.As<LadderGrasp>();
  // Where the hooks are now, from the measured state.
  gait::MeasureBody(model_, state, &fk_);
  for (int l = 0; l < kNumLimbs; ++l) {
    const Eigen::Isometry3d& hook = fk_.HookPose(static_cast<Limb>(l));
    current_.targets[l].position = hook.translation();
    current_.targets[l].orientation = Eigen::Quaterniond(hook.linear());
    current_.hooked[l] = state.latched[l];
  }
  planned_ = current_;
  handover_limb_ = -1;
  for (auto& o : hold_offset_) o.setZero();
  torso_integral_.setZero();
  seat_offset_.setZero();
  retries_ = 0;
  q_cmd_ = state.q;
  waypoint_ = 0;
  PlanMoves(0);
  started_ = false;
  phase_ = Phase::kTorso;
  return ControllerResult::Running();
}

ControllerResult LadderController::Append(const planner::Segment& more) {
  ControllerResult valid = Validate(more);
  if (valid.status == ControllerStatus::kFailed) return valid;
  for (const auto& g : more.As<LadderGrasp>()) grasps_.push_back(g);
  if (phase_ == Phase::kDone) {
    phase_ = Phase::kTorso;
    PlanMoves(waypoint_);
  }
  return ControllerResult::Running();
}

Eigen::Isometry3d LadderController::TorsoTarget(const LadderGrasp& grasp,
                                                const Eigen::Isometry3d& now) const {
  // The torso is carried by the latched hooks: until two hold, it stays where it is.
  int holding = 0;
  for (int l = 0; l < kNumLimbs; ++l) holding += current_.hooked[l] ? 1 : 0;
  return holding >= 2 ? TorsoPoseFor(grasp) : now;
}

void LadderController::StartPhase(Phase phase, double now) {
  phase_ = phase;
  phase_start_ = now;
}

Eigen::Vector3d LadderController::HookTargetNow(double now) const {
  // The hook's way from its bar to the next (planner/kinematics/hook_way.h, which the planner's
  // ladder tracking checks too): lift covers the first two legs, move the middle ones, seat the
  // last two.
  const Move& mv = moves_.front();
  const int l = LimbIndex(mv.limb);
  // A re-seat lifts the hook off the bar it was meant for, in that hook's frame.
  const Eigen::Quaterniond& from_hook =
      retries_ > 0 ? grasps_[mv.waypoint].targets[l].orientation : planned_.targets[l].orientation;
  const planner::HookWay way = planner::PlanHookWay(
      move_from_, from_hook, MoveTarget(), grasps_[mv.waypoint].targets[l].orientation,
      grasps_[mv.waypoint].hooked[l], Forward(grasps_[mv.waypoint]), retries_ == 0, WayParams());
  const double t = now - phase_start_;
  auto along = [](const std::vector<Eigen::Vector3d>& points, double u) {
    u = gait::Blend(u) * (points.size() - 1);
    const size_t i = std::min(points.size() - 2, static_cast<size_t>(u));
    return points[i] + (u - i) * (points[i + 1] - points[i]);
  };
  // The same at constant speed along the polyline (its legs may be of any length, or none).
  auto along_length = [](const std::vector<Eigen::Vector3d>& points, double u) {
    double total = 0.0;
    for (size_t i = 0; i + 1 < points.size(); ++i) total += (points[i + 1] - points[i]).norm();
    double s = gait::Blend(u) * total;
    for (size_t i = 0; i + 1 < points.size(); ++i) {
      const double leg = (points[i + 1] - points[i]).norm();
      if (s <= leg && leg > 1e-9)
        return Eigen::Vector3d(points[i] + s / leg * (points[i + 1] - points[i]));
      s -= leg;
    }
    return points.back();
  };
  switch (phase_) {
    case Phase::kLift:
      return along(way.lift, t / config_.lift_time);
    case Phase::kMove:
      return along_length(way.move, t / config_.move_time);
    case Phase::kSeat:
      return along(way.seat, t / config_.seat_time);
    case Phase::kRelease:
      return move_from_;
    default:
      return MoveTarget();
  }
}

planner::HookWayParams LadderController::WayParams() const {
  planner::HookWayParams p;
  p.clearance = config_.clearance;
  p.standoff = config_.standoff;
  p.across_rise = config_.across_rise;
  return p;
}

void LadderController::LogTick(const RobotState& s, const Eigen::Isometry3d& torso) const {
  gait::MeasureBody(model_, s, &fk_);
  std::ostringstream m;
  m.precision(3);
  m << std::fixed << "ladder t=" << s.time << " waypoint " << waypoint_ << " phase "
    << static_cast<int>(phase_) << " limb "
    << (moves_.empty() ? -1 : LimbIndex(moves_.front().limb)) << " torso "
    << s.torso_position.transpose() << " commanded " << torso.translation().transpose() << " ik "
    << ik_status_[0] << ik_status_[1] << ik_status_[2] << ik_status_[3] << " rpy "
    << Eigen::Matrix3d(s.torso_orientation).eulerAngles(2, 1, 0).reverse().transpose() << " hooks";
  for (int l = 0; l < kNumLimbs; ++l) {
    m << " " << (s.latched[l] ? "L" : "-") << "("
      << fk_.HookPose(static_cast<Limb>(l)).translation().transpose() << ")";
  }
  m << " com " << fk_.com.transpose();
  m.precision(0);
  m << " load/desired";
  for (int l = 0; l < kNumLimbs; ++l) {
    const Eigen::Matrix3d r = fk_.HookPose(static_cast<Limb>(l)).linear().transpose();
    m << " (" << (r * est_load_[l]).transpose() << " / " << (r * desired_load_[l]).transpose()
      << ")";
  }
  m << " contact";
  for (int l = 0; l < kNumLimbs; ++l) m << " (" << s.contacts[l].force_world.transpose() << ")";
  m.precision(3);
  m << " offsets";
  for (int l = 0; l < kNumLimbs; ++l) m << " (" << hold_offset_[l].transpose() << ")";
  spdlog::debug("{}", m.str());
}

bool LadderController::TorsoHeld(const RobotState& s) const {
  int holding = 0;
  for (int l = 0; l < kNumLimbs; ++l) holding += s.latched[l] ? 1 : 0;
  return holding >= 2;
}

int LadderController::MovingLimb() const {
  if (moves_.empty() || moves_.front().torso_only) return -1;
  if (phase_ == Phase::kTorso || phase_ == Phase::kUnload || phase_ == Phase::kDone) return -1;
  return LimbIndex(moves_.front().limb);
}

Eigen::Isometry3d LadderController::TorsoGoal(const Eigen::Isometry3d& now) const {
  const int w = moves_.empty() ? static_cast<int>(grasps_.size()) - 1 : moves_.front().waypoint;
  return TorsoTarget(grasps_[w], now);
}

void LadderController::StartTorsoMove(const RobotState& s, double now) {
  torso_from_ = planner::MakePose(s.torso_position, s.torso_orientation);
  torso_to_ = TorsoGoal(torso_from_);
  const double distance = (torso_to_.translation() - torso_from_.translation()).norm();
  torso_duration_ = std::max(config_.torso_time, distance / config_.torso_speed);
  StartPhase(Phase::kTorso, now);
}

void LadderController::FinishMove() {
  moves_.erase(moves_.begin());
  if (moves_.empty()) {
    ++waypoint_;
    PlanMoves(waypoint_);
  }
}

Eigen::Vector3d LadderController::MoveTarget() const {
  const Move& mv = moves_.front();
  return grasps_[mv.waypoint].targets[LimbIndex(mv.limb)].position + seat_offset_;
}

bool LadderController::RetrySeat(const RobotState& s, double now) {
  if (retries_ >= static_cast<int>(config_.latch_retries)) return false;
  ++retries_;
  const Move& mv = moves_.front();
  gait::MeasureBody(model_, s, &fk_);
  const Eigen::Vector3d hook = fk_.HookPose(mv.limb).translation();
  const Eigen::Vector3d target = grasps_[mv.waypoint].targets[LimbIndex(mv.limb)].position;
  Eigen::Vector3d miss = target - hook;
  // A hook above its bar is sitting on it (its tip on the bar's top): the height error is the
  // bar's, not the servos'; only the horizontal miss is corrected.
  if (miss.z() < -0.01) miss.z() = 0.0;
  seat_offset_ += miss;
  if (seat_offset_.norm() > config_.max_hook_correction) {
    seat_offset_ *= config_.max_hook_correction / seat_offset_.norm();
  }
  move_from_ = hook;
  StartPhase(Phase::kLift, now);
  return true;
}

Eigen::Isometry3d LadderController::TorsoCommand(const Eigen::Isometry3d& desired,
                                                 const RobotState& s, double dt) {
  if (!TorsoHeld(s)) return desired;
  const Eigen::Isometry3d measured = planner::MakePose(s.torso_position, s.torso_orientation);
  Eigen::Matrix<double, 6, 1> error;
  error.head<3>() = desired.translation() - measured.translation();
  const Eigen::AngleAxisd turn(desired.linear() * measured.linear().transpose());
  error.tail<3>() = turn.angle() * turn.axis();
  // Anti-windup: no integration while a holding limb could not reach the last command (its IK
  // out of reach or at joint limits): pushing the command further only loads the latches.
  bool reached = true;
  for (int l = 0; l < kNumLimbs; ++l) {
    if (l != MovingLimb() && ik_status_[l] != static_cast<int>(planner::IkStatus::kSuccess)) {
      reached = false;
    }
  }
  if (reached) {
    torso_integral_ = gait::ClampAbs(
        Eigen::Matrix<double, 6, 1>(torso_integral_ + config_.torso_integral_gain * dt * error),
        config_.max_torso_correction);
  }
  Eigen::Matrix<double, 6, 1> velocity;
  velocity.head<3>() = s.torso_linear_velocity;
  velocity.tail<3>() = measured.linear() * s.torso_angular_velocity;
  const Eigen::Matrix<double, 6, 1> offset =
      gait::ClampAbs(Eigen::Matrix<double, 6, 1>(config_.torso_gain * error + torso_integral_ -
                                                 config_.torso_damping * velocity),
                     2.0 * config_.max_torso_correction);
  Eigen::Isometry3d command = desired;
  command.translation() += offset.head<3>();
  const double angle = offset.tail<3>().norm();
  if (angle > 1e-9) {
    command.linear() =
        Eigen::AngleAxisd(angle, offset.tail<3>() / angle).toRotationMatrix() * desired.linear();
  }
  return command;
}

ControllerResult LadderController::Tick(RobotInterface& robot) {
  const RobotState& s = robot.State();
  const double now = s.time;
  if (!started_) {
    started_ = true;
    StartTorsoMove(s, now);
  }

  UpdateHoldOffsets(s, robot.ControlPeriod());
  // Phase transitions.
  const double t = now - phase_start_;
  switch (phase_) {
    case Phase::kTorso: {
      // No torso move to make (fewer than two hooks hold it): go on at once.
      const bool still = (torso_to_.translation() - torso_from_.translation()).norm() < 1e-9;
      if (t >= torso_duration_ || still) {
        if (moves_.empty()) {
          StartPhase(Phase::kDone, now);
        } else if (moves_.front().torso_only) {
          FinishMove();
          StartTorsoMove(s, now);
        } else {
          const Limb limb = moves_.front().limb;
          const int l = LimbIndex(limb);
          // From where its hold put it (a hook pulled onto its bar by hold_offset).
          move_from_ = current_.targets[l].position + hold_offset_[l];
          // A hook already on its target (e.g. seated by the mount) only needs to latch.
          gait::MeasureBody(model_, s, &fk_);
          const Eigen::Vector3d target = grasps_[moves_.front().waypoint].targets[l].position;
          if ((fk_.HookPose(limb).translation() - target).norm() <= config_.reach_tolerance &&
              !s.latched[l]) {
                      StartPhase(Phase::kLatch, now);
          } else if (config_.unload_time > 0.0 && (s.latched[l] || s.contacts[l].in_contact)) {
            // Its load over to the others first (unload_time), then let go.
            unload_from_ = est_load_[l];
            StartPhase(Phase::kUnload, now);
          } else {
            if (s.latched[l]) robot.RequestRelease(limb);
            StartPhase(Phase::kRelease, now);
          }
        }
      }
      break;
    }
    case Phase::kUnload:
      if (t >= config_.unload_time) {
        const Limb limb = moves_.front().limb;
        const int l = LimbIndex(limb);
        move_from_ = current_.targets[l].position + hold_offset_[l];
        if (s.latched[l]) robot.RequestRelease(limb);
        StartPhase(Phase::kRelease, now);
      }
      break;
    case Phase::kRelease:
      if (t >= config_.release_time) StartPhase(Phase::kLift, now);
      break;
    case Phase::kLift:
      if (t >= config_.lift_time) StartPhase(Phase::kMove, now);
      break;
    case Phase::kMove:
      if (t >= config_.move_time) StartPhase(Phase::kSeat, now);
      break;
    case Phase::kSeat:
      if (t >= config_.seat_time) StartPhase(Phase::kSettle, now);
      break;
    case Phase::kSettle:
      if (t >= config_.settle_time) StartPhase(Phase::kLatch, now);
      break;
    case Phase::kLatch: {
      const Move mv = moves_.front();
      const int l = LimbIndex(mv.limb);
      bool done = true;
      if (grasps_[mv.waypoint].hooked[l]) {
        const LatchResult r = robot.RequestLatch(mv.limb);
        done = r == LatchResult::kLatched || r == LatchResult::kAlreadyLatched;
        // Standing (the ladder not yet holding the body), a hook left sitting on top of its bar
        // pushes the body over backwards: seat it again at once.
        bool on_top = false;
        if (!done && !TorsoHeld(s)) {
          gait::MeasureBody(model_, s, &fk_);
          on_top = fk_.HookPose(mv.limb).translation().z() - MoveTarget().z() > 0.015;
        }
        if (!done && (on_top || t > config_.latch_timeout) && RetrySeat(s, now)) break;
        if (!done && t > config_.latch_timeout) {
          std::ostringstream m;
          m << "waypoints[" << mv.waypoint << "]: " << kLimbNames[l]
            << " hook could not latch (not within the latch radius of a bar) for "
            << config_.latch_timeout << " s";
          return ControllerResult::Failed(reason::kLatchFailed, m.str());
        }
      }
      if (done) {
        // The limb holds where it latched (its measured hook pose), not at the nominal target:
        // pulling a latched hook elsewhere only loads the latch.
        gait::MeasureBody(model_, s, &fk_);
        const Eigen::Isometry3d hook = fk_.HookPose(mv.limb);
        current_.targets[l].position = hook.translation();
        current_.targets[l].orientation = Eigen::Quaterniond(hook.linear());
        current_.hooked[l] = grasps_[mv.waypoint].hooked[l];
        handover_limb_ = l;
        handover_start_ = now;
        planned_.targets[l] = grasps_[mv.waypoint].targets[l];
        planned_.hooked[l] = grasps_[mv.waypoint].hooked[l];
        seat_offset_.setZero();
        retries_ = 0;
        FinishMove();
        StartTorsoMove(s, now);
      }
      break;
    }
    case Phase::kDone:
      break;
  }

  // A hook that was holding and is not latched any more (overloaded, or pulled out of its bar's
  // mouth by a load the hook cannot hold): the climb has failed. The latch's events say which.
  for (int l = 0; l < kNumLimbs; ++l) {
    if (current_.hooked[l] && MovingLimb() != l && !s.latched[l]) {
      return ControllerResult::Failed(reason::kLatchFailed,
                                      std::string(kLimbNames[l]) +
                                          " hook let go (overloaded or pulled out of its bar)");
    }
  }

  // Desired torso pose.
  Eigen::Isometry3d torso = torso_to_;
  if (phase_ == Phase::kTorso) {
    const double u = gait::Blend((now - phase_start_) / torso_duration_);
    torso.translation() =
        torso_from_.translation() + u * (torso_to_.translation() - torso_from_.translation());
    torso.linear() = Eigen::Quaterniond(torso_from_.linear())
                         .slerp(u, Eigen::Quaterniond(torso_to_.linear()))
                         .toRotationMatrix();
  }
  const Eigen::Isometry3d measured = planner::MakePose(s.torso_position, s.torso_orientation);
  torso = TorsoCommand(torso, s, robot.ControlPeriod());

  JointVector q = q_cmd_;
  for (int l = 0; l < kNumLimbs; ++l) {
    const Limb limb = static_cast<Limb>(l);
    const bool moving = MovingLimb() == l;
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    if (moving) {
      const auto& g = grasps_[moves_.front().waypoint].targets[l];
      target.translation() = HookTargetNow(now);
      // The hook turns to its new orientation while it moves (lift to seat), never in a jump.
      double u = 0.0;
      const double tp = now - phase_start_;
      if (phase_ == Phase::kLift) u = 0.2 * gait::Blend(tp / config_.lift_time);
      if (phase_ == Phase::kMove) u = 0.2 + 0.8 * gait::Blend(tp / config_.move_time);
      if (phase_ == Phase::kSeat || phase_ == Phase::kSettle || phase_ == Phase::kLatch) u = 1.0;
      target.linear() = current_.targets[l]
                            .orientation.normalized()
                            .slerp(u, g.orientation.normalized())
                            .toRotationMatrix();
    } else {
      target.translation() = current_.targets[l].position + hold_offset_[l];
      target.linear() = current_.targets[l].orientation.normalized().toRotationMatrix();
    }
    // The moving limb reaches from where the torso is; the holding ones move the torso. Standing
    // (fewer than two hooks hold the torso) it reaches from the torso pose measured when the move
    // began: reaching from the swaying torso of a free-standing body pushed it over backwards
    // (a hook pressed on its rung, the body leant back, the arm reached further, ...).
    Eigen::Isometry3d base = moving && TorsoHeld(s) ? measured : torso;
    const double handover = (now - handover_start_) / std::max(1e-6, config_.handover_time);
    if (!moving && l == handover_limb_ && handover < 1.0 && TorsoHeld(s)) {
      const double u = gait::Blend(handover);
      base.translation() =
          measured.translation() + u * (torso.translation() - measured.translation());
      base.linear() = Eigen::Quaterniond(measured.linear())
                          .slerp(u, Eigen::Quaterniond(torso.linear()))
                          .toRotationMatrix();
    }
    // Legs keep the knee ahead (swivel 0) where that is in reach: seeded from the last command
    // only, the knee's swivel drifted outwards over the climb (to 0.3 m out at the top rung,
    // against the stile as the torso went over it).
    const planner::LimbJoints seed = planner::LimbSegment(q_cmd_, limb);
    planner::IkResult ik;
    if (limb == Limb::kLeftLeg || limb == Limb::kRightLeg) {
      planner::IkOptions knee_ahead;
      knee_ahead.swivel = 0.0;
      ik = planner::SolveLimbPose(model_, limb, base.inverse() * target, seed, knee_ahead,
                                  planner::EndFrame::kHook);
    }
    if (!ik.ok()) {
      ik = planner::SolveLimbPose(model_, limb, base.inverse() * target, seed, {},
                                  planner::EndFrame::kHook);
    }
    ik_status_[l] = static_cast<int>(ik.status);
    if (ik.status == planner::IkStatus::kSuccess || ik.status == planner::IkStatus::kJointLimits) {
      planner::LimbSegment(q, limb) = ik.q;
    } else {
      last_error_ = ik.message;
    }
  }
  q_cmd_ = q;
  robot.CommandJointPositions(q_cmd_);
  if (spdlog::should_log(spdlog::level::debug) && std::fmod(now, 0.25) < robot.ControlPeriod()) {
    LogTick(s, torso);
  }

  if (phase_ == Phase::kDone) {
    gait::MeasureBody(model_, s, &fk_);
    const LadderGrasp& last = grasps_.back();
    double worst = 0.0;
    for (int l = 0; l < kNumLimbs; ++l) {
      const Eigen::Isometry3d& hook = fk_.HookPose(static_cast<Limb>(l));
      Eigen::Vector3d error = hook.translation() - last.targets[l].position;
      // A latched hook may have slid along its bar (the hook's y axis) beyond friction: it holds
      // where it is; only its error across the bar counts (the judge keeps its own 5 cm).
      if (last.hooked[l] && s.latched[l]) {
        const Eigen::Vector3d along = hook.linear().col(1);
        error -= error.dot(along) * along;
      }
      worst = std::max(worst, error.norm());
    }
    // Reached means in place and holding: every hook the last grasp asks for is latched.
    std::string unlatched;
    for (int l = 0; l < kNumLimbs; ++l) {
      if (last.hooked[l] && !s.latched[l]) unlatched += std::string(" ") + kLimbNames[l];
    }
    if (worst <= config_.reach_tolerance && unlatched.empty()) return ControllerResult::Succeeded();
    if (now - phase_start_ > 3.0) {
      std::ostringstream m;
      m << "last grasp not reached: worst hook " << worst << " m from its target (tolerance "
        << config_.reach_tolerance << " m)";
      if (!unlatched.empty()) m << "; not latched:" << unlatched;
      return ControllerResult::Failed(reason::kTimeout, m.str());
    }
  }
  return ControllerResult::Running();
}

}  // namespace hmp::controllers
