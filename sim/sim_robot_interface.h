#pragma once
// RobotInterface on a Simulation: the controllers' only window onto MuJoCo.

#include <array>

#include "controllers/robot_interface.h"
#include "sim/hook_latch.h"
#include "sim/simulation.h"

namespace hmp::sim {

class SimRobotInterface : public controllers::RobotInterface {
 public:
  // `control_period` must be a whole number of physics steps.
  SimRobotInterface(Simulation* sim, double control_period);

  // Refreshes State() from mjData; call once per control tick before the controller runs.
  void Refresh();

  // The hook latch mechanism (owned by the caller, outliving this); without one every latch
  // request is refused (kTooFar): the hook closes on nothing.
  void AttachLatch(HookLatch* latch) { latch_ = latch; }
  // Joint velocity limits (rad/s) from the URDF twin; MJCF position servos do not carry them.
  void SetVelocityLimits(const controllers::JointVector& velocity) { limits_.velocity = velocity; }

  const controllers::RobotState& State() const override { return state_; }
  const controllers::JointLimits& Limits() const override { return limits_; }
  double ControlPeriod() const override { return control_period_; }
  int StepsPerTick() const { return steps_per_tick_; }

  void CommandJointPositions(const controllers::JointVector& q_target) override;
  controllers::LatchResult RequestLatch(Limb limb) override;
  void RequestRelease(Limb limb) override;

 private:
  Simulation* sim_;
  HookLatch* latch_ = nullptr;
  double control_period_;
  int steps_per_tick_;
  controllers::RobotState state_;
  controllers::JointLimits limits_;
};

}  // namespace hmp::sim
