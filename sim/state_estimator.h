#pragma once
// State estimation for the controllers (DESIGN.md, "Honest physics": the state estimate is
// declared, never silently the truth). Two estimators of the torso (floating base) state:
// - truth: the free joint's qpos/qvel (world position, orientation, velocities), as MuJoCo has
//   them: what a motion-capture room would give; the default, and what the nominal benches use.
// - imu: what the robot could know on its own. An IMU on the torso (gyroscope and accelerometer,
//   each with a constant per-run bias and white noise per sample, drawn from the run's seed)
//   and leg odometry: orientation by a complementary (Mahony) filter, gyro integration corrected
//   towards the accelerometer's gravity direction (roll and pitch observable, yaw drifts with the
//   gyro bias); position by leg odometry over the stance contacts (every limb whose effector is
//   loaded or latched is assumed to hold the point where it came into stance still in the
//   world: the torso moves by minus the change of that point seen from the torso, averaged over
//   such limbs weighted by their loads; none: the last velocity carries it); linear velocity by
//   low-passed differences of that position.
// Joint angles and velocities and contact forces stay as measured (encoders and foot/hook load
// cells are taken as exact). The noise figures and their sources: models/README.md, "IMU model".

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "planner/path/robot_layout.h"

namespace hmp::sim {

enum class EstimatorKind { kTruth, kImu };
// "truth" | "imu"; throws InputError naming the accepted names otherwise.
EstimatorKind ParseEstimatorKind(const std::string& text);
const char* ToString(EstimatorKind kind);

// 1-sigma figures per sample at the control rate (500 Hz). Assumed from a mid-grade industrial
// MEMS IMU (models/README.md, "IMU model").
struct ImuNoise {
  double gyro_noise = 0.003;   // rad/s, white noise per sample
  double gyro_bias = 1e-4;     // rad/s, constant per run, per axis
  double accel_noise = 0.02;   // m/s^2, white noise per sample
  double accel_bias = 0.01;    // m/s^2, constant per run, per axis
  nlohmann::json ToJson() const;
};

// N, the load a latched hook counts with in the leg odometry (at least; a robot's weight is
// about 1.5 kN): a hook holds its bar whatever the sensed force.
constexpr double kLatchedLoad = 1000.0;

struct EstimatorOptions {
  EstimatorKind kind = EstimatorKind::kTruth;
  double noise_scale = 1.0;  // --sensor-noise: every figure of `noise` times this (0: none)
  ImuNoise noise;
  // 1/s, accelerometer correction of roll and pitch (Mahony kp). 1/s (the first choice) let the
  // torso's own accelerations tilt the estimate by 0.07 rad while crawling, noiseless; at 0.1 the
  // walking body's accelerations still tilted it 0.01-0.016 rad, and the walking controller's
  // final correction steps fell on it (walk_turn_90 16/20, walk_3m 9/20 on 20 seeds); at 0.03
  // (gyro bias 1e-4 rad/s then leaves 0.003 rad) 20/20 and 15/20.
  double tilt_gain = 0.03;
  double stance_force = 60.0;       // N, an effector loaded above this is a stance contact
  double velocity_time = 0.02;      // s, low-pass time constant of the velocity estimate
  nlohmann::json ToJson() const;
};

// What the sensors see of the truth in one control tick (filled by SimRobotInterface).
struct ImuTruth {
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s, torso frame
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();    // m/s^2, torso frame, R^T (a - g)
};

struct TorsoEstimate {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // torso -> world
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();   // m/s, world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s, torso frame
};

class ImuLegOdometry {
 public:
  // `seed` draws the run's biases and noise (same seed, same sensor readings).
  ImuLegOdometry(const EstimatorOptions& options, std::uint64_t seed);

  // Starts from the robot's known start pose (it is placed there; IMUs are aligned at rest).
  void Reset(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation);

  // What the leg odometry senses of one limb in a tick.
  struct EffectorSense {
    // The effector body (the limb's last link) in the torso frame: forward kinematics of the
    // measured joints (the encoders are exact).
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    // Where it holds, in the torso frame: the centre of pressure of its contacts (a foot's
    // force/torque sensor), or the hook site when latched (the latch holds that point).
    Eigen::Vector3d contact_point = Eigen::Vector3d::Zero();
    // N: the contact force's magnitude, a latched hook at least kLatchedLoad. At least
    // `stance_force` in this tick and the last one makes it a stance contact.
    double load = 0.0;
  };

  // One control tick: the true IMU quantities (noise is added here) and each limb's sensing; dt
  // in s. A limb in stance holds the point of its effector where it came into stance (its
  // contact point then, in the effector's frame): a foot that rolls onto its toe or edge pivots
  // about that point, and the effector's origin would move with the roll.
  void Update(const ImuTruth& truth, const std::array<EffectorSense, kNumLimbs>& limbs, double dt);

  const TorsoEstimate& estimate() const { return estimate_; }
  const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }
  const Eigen::Vector3d& accel_bias() const { return accel_bias_; }

 private:
  EstimatorOptions options_;
  ImuNoise noise_;  // scaled
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero();
  TorsoEstimate estimate_;
  bool started_ = false;
  // Per limb: the held point in the effector's frame (set when the limb came into stance), where
  // it was at the last tick (world-rotated, torso-relative) and the last load.
  std::array<Eigen::Vector3d, kNumLimbs> anchor_{};
  std::array<Eigen::Vector3d, kNumLimbs> last_point_{};
  std::array<double, kNumLimbs> last_load_{};
};

}  // namespace hmp::sim
