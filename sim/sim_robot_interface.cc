#include "sim/sim_robot_interface.h"

#include <algorithm>
#include <cmath>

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
}

void SimRobotInterface::CommandJointPositions(const controllers::JointVector& q_target) {
  mjData* d = sim_->data();
  const RobotIndex& index = sim_->robot();
  for (int i = 0; i < kNumActuatedJoints; ++i) {
    double q = q_target[i];
    if (!std::isfinite(q)) q = state_.q[i];  // never feed NaN to the servos
    d->ctrl[index.actuator[i]] = std::clamp(q, limits_.lower[i], limits_.upper[i]);
  }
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
