#include "sim/sim_robot_interface.h"

#include <algorithm>
#include <cmath>

#include "planner/kinematics/forward_kinematics.h"

namespace hmp::sim {

SimRobotInterface::SimRobotInterface(Simulation* sim, double control_period)
    : sim_(sim), control_period_(control_period) {
  steps_per_tick_ = std::max(1, static_cast<int>(std::lround(control_period / sim->timestep())));
  control_period_ = steps_per_tick_ * sim->timestep();
  const mjModel* m = sim->model();
  const RobotIndex& index = sim->robot();
  for (int i = 0; i < kNumActuatedJoints; ++i) {
    const int j = index.joint[i];
    limits_.lower[i] = m->jnt_range[2 * j];
    limits_.upper[i] = m->jnt_range[2 * j + 1];
    const int a = index.actuator[i];
    limits_.effort[i] = m->actuator_forcerange[2 * a + 1];
  }
  Refresh();
}

void SimRobotInterface::Refresh() {
  const mjModel* m = sim_->model();
  // A new tick: last tick's command enters the latency line; the one due now drives the servos.
  if (latency_ > 0 && has_pending_) {
    delayed_.push_back(pending_);
    has_pending_ = false;
    if (static_cast<int>(delayed_.size()) >= latency_) {
      const controllers::JointVector due = delayed_.front();
      delayed_.pop_front();
      for (int i = 0; i < kNumActuatedJoints; ++i) sim_->data()->ctrl[sim_->robot().actuator[i]] = due[i];
    }
  }
  const mjData* d = sim_->data();
  const RobotIndex& index = sim_->robot();
  state_.time = d->time;
  for (int i = 0; i < kNumActuatedJoints; ++i) {
    state_.q[i] = d->qpos[index.qpos_adr[i]];
    state_.qd[i] = d->qvel[index.dof_adr[i]];
  }
  state_.torso_position = sim_->TorsoPosition();
  state_.torso_orientation = sim_->TorsoOrientation();
  // MuJoCo 2.2 free joint velocity: linear in world frame, angular in the body frame.
  state_.torso_linear_velocity = Eigen::Map<const Eigen::Vector3d>(d->qvel + index.root_dof_adr);
  state_.torso_angular_velocity =
      Eigen::Map<const Eigen::Vector3d>(d->qvel + index.root_dof_adr + 3);
  for (auto& c : state_.contacts) c = {};
  for (const RobotContact& c : sim_->RobotContacts()) {
    if (c.effector_limb < 0) continue;
    state_.contacts[c.effector_limb].in_contact = true;
    state_.contacts[c.effector_limb].force_world += c.force_world;
  }
  for (int l = 0; l < kNumLimbs; ++l) {
    state_.latched[l] = latch_ != nullptr && latch_->latched(static_cast<Limb>(l));
  }
  (void)m;
  if (estimator_) {
    // What the sensors see: gyro = the torso's angular velocity (body frame); accelerometer =
    // R^T (a - g), a from the torso's velocity change over the tick; each effector's point in
    // the torso frame (forward kinematics of the measured joints; the joint encoders are exact).
    const Eigen::Vector3d p = state_.torso_position;
    const Eigen::Quaterniond q = state_.torso_orientation;
    const Eigen::Vector3d v = state_.torso_linear_velocity;
    ImuTruth imu;
    imu.angular_velocity = state_.torso_angular_velocity;
    const Eigen::Vector3d a =
        has_last_velocity_ ? Eigen::Vector3d((v - last_velocity_) / control_period_)
                           : Eigen::Vector3d::Zero();
    last_velocity_ = v;
    has_last_velocity_ = true;
    imu.specific_force = q.conjugate() * (a + Eigen::Vector3d(0, 0, 9.81));
    // Per limb: the effector body's pose and where it holds (the centre of pressure of its
    // contacts, or the hook site while latched), in the torso frame.
    std::array<Eigen::Vector3d, kNumLimbs> pressure_sum;
    std::array<double, kNumLimbs> force_sum{};
    pressure_sum.fill(Eigen::Vector3d::Zero());
    for (const RobotContact& c : sim_->RobotContacts()) {
      if (c.effector_limb < 0) continue;
      const double f = c.force_world.norm();
      pressure_sum[c.effector_limb] += f * c.position;
      force_sum[c.effector_limb] += f;
    }
    const Eigen::Isometry3d world_to_torso = planner::MakePose(p, q).inverse();
    std::array<ImuLegOdometry::EffectorSense, kNumLimbs> limbs;
    for (int l = 0; l < kNumLimbs; ++l) {
      const int b = index.effector_body[l];
      Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
      body.translation() = Eigen::Vector3d(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
      body.linear() = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
      ImuLegOdometry::EffectorSense& e = limbs[l];
      e.pose = world_to_torso * body;
      const int h = index.hook_site[l];
      const Eigen::Vector3d hook(d->site_xpos[3 * h], d->site_xpos[3 * h + 1], d->site_xpos[3 * h + 2]);
      const Eigen::Vector3d held = state_.latched[l] || force_sum[l] <= 0.0
                                       ? hook
                                       : Eigen::Vector3d(pressure_sum[l] / force_sum[l]);
      e.contact_point = world_to_torso * held;
      // A latched hook holds its bar whatever the sensed force: counted as fully loaded.
      e.load = state_.latched[l] ? std::max(kLatchedLoad, force_sum[l]) : force_sum[l];
    }
    estimator_->Update(imu, limbs, control_period_);
    const TorsoEstimate& e = estimator_->estimate();
    max_position_error_ = std::max(max_position_error_, (e.position - p).norm());
    max_orientation_error_ = std::max(max_orientation_error_, e.orientation.angularDistance(q));
    state_.torso_position = e.position;
    state_.torso_orientation = e.orientation;
    state_.torso_linear_velocity = e.linear_velocity;
    state_.torso_angular_velocity = e.angular_velocity;
  }
}

void SimRobotInterface::SetEstimator(const EstimatorOptions& options, std::uint64_t seed) {
  estimator_.reset();
  if (options.kind != EstimatorKind::kImu) return;
  Refresh();  // the truth now: the robot's start pose
  estimator_ = std::make_unique<ImuLegOdometry>(options, seed);
  estimator_->Reset(state_.torso_position, state_.torso_orientation);
  has_last_velocity_ = false;
  Refresh();
}

void SimRobotInterface::CommandJointPositions(const controllers::JointVector& q_target) {
  mjData* d = sim_->data();
  const RobotIndex& index = sim_->robot();
  for (int i = 0; i < kNumActuatedJoints; ++i) {
    double q = q_target[i];
    if (!std::isfinite(q)) q = state_.q[i];  // never feed NaN to the servos
    q = std::clamp(q, limits_.lower[i], limits_.upper[i]);
    if (latency_ > 0) {
      pending_[i] = q;
    } else {
      d->ctrl[index.actuator[i]] = q;
    }
  }
  has_pending_ = latency_ > 0;
}

controllers::LatchResult SimRobotInterface::RequestLatch(Limb limb) {
  if (latch_ == nullptr) return controllers::LatchResult::kTooFar;  // the hook closes on nothing
  const controllers::LatchResult r = latch_->Request(limb);
  state_.latched[LimbIndex(limb)] = latch_->latched(limb);
  return r;
}

void SimRobotInterface::RequestRelease(Limb limb) {
  if (latch_ != nullptr) latch_->Release(limb);
  state_.latched[LimbIndex(limb)] = false;
}

}  // namespace hmp::sim
