#pragma once
// RobotInterface on a Simulation: the controllers' only window onto MuJoCo.

#include <array>
#include <deque>

#include "controllers/robot_interface.h"
#include <memory>

#include "sim/hook_latch.h"
#include "sim/state_estimator.h"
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
  // The torso state the controllers see (sim/state_estimator.h): the truth (default) or the IMU
  // + leg odometry estimate, started from the robot's pose now; `seed` draws the sensor biases
  // and noise. Call before the first tick.
  void SetEstimator(const EstimatorOptions& options, std::uint64_t seed);
  EstimatorKind estimator() const { return estimator_ ? EstimatorKind::kImu : EstimatorKind::kTruth; }
  // The estimator's error against the truth so far (imu only; zero for truth): the largest
  // position error (m) and orientation error (rad) seen at any Refresh.
  double max_position_error() const { return max_position_error_; }
  double max_orientation_error() const { return max_orientation_error_; }
  // Joint commands take effect `ticks` control ticks late (a declared disturbance, 0: at once):
  // the command of tick k drives the servos from tick k + ticks; until then they hold the
  // targets they had.
  void SetCommandLatency(int ticks) { latency_ = ticks; }
  int command_latency() const { return latency_; }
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
  int latency_ = 0;
  std::unique_ptr<ImuLegOdometry> estimator_;
  Eigen::Vector3d last_velocity_ = Eigen::Vector3d::Zero();  // truth, for the accelerometer
  bool has_last_velocity_ = false;
  double max_position_error_ = 0.0, max_orientation_error_ = 0.0;
  bool has_pending_ = false;
  controllers::JointVector pending_ = controllers::JointVector::Zero();  // this tick's command
  std::deque<controllers::JointVector> delayed_;                          // latency > 0
};

}  // namespace hmp::sim
