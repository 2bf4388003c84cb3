#include "controllers/quasi_static_gait.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "planner/kinematics/inverse_kinematics.h"

namespace hmp::controllers::gait {
namespace {

const planner::IkOptions& IkSwivelOptions() {
  static const planner::IkOptions options = [] {
    planner::IkOptions o;
    o.swivel = 0.0;
    return o;
  }();
  return options;
}

}  // namespace

double WrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

double Blend(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

Eigen::Matrix3d Rz(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Matrix2d Rot2(double yaw) {
  Eigen::Matrix2d r;
  r << std::cos(yaw), -std::sin(yaw), std::sin(yaw), std::cos(yaw);
  return r;
}

double HeadingOf(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

void TorsoLean(const Eigen::Quaterniond& q, double* pitch, double* roll) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  const Eigen::Vector3d up = Eigen::AngleAxisd(-HeadingOf(r), Eigen::Vector3d::UnitZ()) * r.col(2);
  *pitch = std::atan2(up.x(), up.z());
  *roll = std::atan2(-up.y(), up.z());
}

Eigen::Isometry3d FlatPose(const Eigen::Vector3d& p, double yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = p;
  pose.linear() = Rz(yaw);
  return pose;
}

SwingProfile SwingAt(double u) {
  SwingProfile s;
  s.travel = Blend((u - 0.2) / 0.6);
  s.lift = u < 0.25 ? Blend(u / 0.25) : (u > 0.75 ? Blend((1.0 - u) / 0.25) : 1.0);
  return s;
}

PlanarAnchor PlanarAnchor::Between(const Eigen::Vector2d& planned, double planned_yaw,
                                   const Eigen::Vector2d& measured, double measured_yaw) {
  PlanarAnchor a;
  a.centre = planned;
  a.shift = measured - planned;
  a.yaw = WrapAngle(measured_yaw - planned_yaw);
  return a;
}

Eigen::Vector2d PlanarAnchor::Apply(const Eigen::Vector2d& p, double s) const {
  return centre + s * shift + Rot2(s * yaw) * (p - centre);
}

bool PlanarAnchor::Within(double max_shift, double max_yaw, std::string* why) const {
  if (shift.norm() <= max_shift && std::abs(yaw) <= max_yaw) return true;
  *why = std::to_string(shift.norm()) + " m and " + std::to_string(std::abs(yaw)) +
         " rad from the planned start (re-anchoring allows " + std::to_string(max_shift) +
         " m and " + std::to_string(max_yaw) + " rad)";
  return false;
}

double AnchorFade(int index, int count, int fade_waypoints) {
  const int n = std::max(1, std::min(fade_waypoints, count - 2));
  return std::clamp(1.0 - static_cast<double>(index) / n, 0.0, 1.0);
}

void MeasureBody(const planner::RobotModel& model, const RobotState& s,
                 planner::KinematicsData* kin) {
  planner::ForwardKinematics(model, s.torso_position, s.torso_orientation, s.q, kin);
}

void CommandLimbPose(const planner::RobotModel& model, Limb limb,
                     const Eigen::Isometry3d& sole_in_torso, JointVector* seeds,
                     JointVector* command) {
  const planner::IkResult ik = planner::SolveLimbPose(
      model, limb, sole_in_torso, planner::LimbSegment(*seeds, limb), IkSwivelOptions());
  planner::LimbSegment(*command, limb) = ik.q;
  planner::LimbSegment(*seeds, limb) = ik.q;  // continuity of the swivel
}

void AddSagFeedforward(const planner::RobotModel& model, Limb limb,
                       const Eigen::Matrix3d& torso_rotation, double load,
                       const Eigen::Vector3d* load_point, const ServoSag& servo,
                       JointVector* command) {
  const Eigen::Vector3d force = torso_rotation.transpose() * Eigen::Vector3d(0.0, 0.0, load);
  // Joint frames once: the analytic Jacobian column of a revolute joint is axis x (p - origin),
  // for a seventh of the cost of finite differences through LimbFk.
  std::array<Eigen::Isometry3d, kJointsPerLimb> frames;
  planner::LimbFrames(model, limb, planner::LimbSegment(*command, limb), &frames);
  const planner::LimbChain& chain = model.limb(limb);
  const Eigen::Vector3d p =
      load_point != nullptr ? *load_point : Eigen::Vector3d(frames.back() * chain.sole_offset);
  const int base = LimbIndex(limb) * kJointsPerLimb;
  for (int j = 0; j < kJointsPerLimb; ++j) {
    const Eigen::Vector3d axis = frames[j].linear() * model.links()[chain.links[j]].axis;
    const Eigen::Vector3d column = axis.cross(p - frames[j].translation());
    const double tau = -servo.scale * column.dot(force);
    (*command)[base + j] +=
        std::clamp(tau / servo.kp[j], -servo.max_feedforward, servo.max_feedforward);
  }
}

bool TickClock::Start(double now) {
  if (started) return false;
  started = true;
  segment_start = now;
  last_time = now;
  return true;
}

double TickClock::Dt(double now, double control_period) {
  const double dt = now > last_time ? now - last_time : control_period;
  last_time = now;
  return dt;
}

std::string Where(int index) { return "waypoint " + std::to_string(index); }

ControllerResult JudgeFinalHold(bool done, double held, double error, double hold_time,
                                double tolerance, const std::string& what,
                                const std::string& where) {
  if (done || (held >= hold_time && error <= tolerance)) return ControllerResult::Succeeded();
  if (held >= hold_time + 3.0) {
    return ControllerResult::Failed(
        reason::kTrackingError, what + " settled " + std::to_string(error) + " m from " + where);
  }
  return ControllerResult::Running();
}

}  // namespace hmp::controllers::gait
