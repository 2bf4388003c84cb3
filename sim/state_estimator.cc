#include "sim/state_estimator.h"

#include <cmath>

#include "sim/mujoco_model.h"

namespace hmp::sim {

EstimatorKind ParseEstimatorKind(const std::string& text) {
  if (text == "truth") return EstimatorKind::kTruth;
  if (text == "imu") return EstimatorKind::kImu;
  throw InputError("--estimator '" + text + "': expected truth or imu");
}

const char* ToString(EstimatorKind kind) { return kind == EstimatorKind::kImu ? "imu" : "truth"; }

nlohmann::json ImuNoise::ToJson() const {
  return {{"gyro_noise", gyro_noise},
          {"gyro_bias", gyro_bias},
          {"accel_noise", accel_noise},
          {"accel_bias", accel_bias}};
}

nlohmann::json EstimatorOptions::ToJson() const {
  nlohmann::json j = {{"kind", ToString(kind)}};
  if (kind == EstimatorKind::kImu) {
    j["sensor_noise"] = noise_scale;
    j["noise"] = noise.ToJson();
    j["tilt_gain"] = tilt_gain;
    j["stance_force"] = stance_force;
  }
  return j;
}

ImuLegOdometry::ImuLegOdometry(const EstimatorOptions& options, std::uint64_t seed)
    : options_(options), rng_(seed ^ 0x1b873593a5a5a5a5ULL) {
  noise_ = options.noise;
  noise_.gyro_noise *= options.noise_scale;
  noise_.gyro_bias *= options.noise_scale;
  noise_.accel_noise *= options.noise_scale;
  noise_.accel_bias *= options.noise_scale;
  for (int k = 0; k < 3; ++k) gyro_bias_[k] = noise_.gyro_bias * normal_(rng_);
  for (int k = 0; k < 3; ++k) accel_bias_[k] = noise_.accel_bias * normal_(rng_);
}

void ImuLegOdometry::Reset(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) {
  estimate_ = TorsoEstimate{};
  estimate_.position = position;
  estimate_.orientation = orientation.normalized();
  started_ = false;
  last_load_.fill(0.0);
}

void ImuLegOdometry::Update(const ImuTruth& truth,
                            const std::array<EffectorSense, kNumLimbs>& limbs, double dt) {
  // Sensor readings.
  Eigen::Vector3d gyro = truth.angular_velocity + gyro_bias_;
  Eigen::Vector3d accel = truth.specific_force + accel_bias_;
  for (int k = 0; k < 3; ++k) {
    gyro[k] += noise_.gyro_noise * normal_(rng_);
    accel[k] += noise_.accel_noise * normal_(rng_);
  }
  // Orientation: Mahony's complementary filter. The accelerometer reads "up" (in the torso
  // frame) when the torso is not accelerating; it corrects roll and pitch only when its
  // magnitude is near g (within 20%), i.e. the torso is not being jolted.
  Eigen::Quaterniond& q = estimate_.orientation;
  Eigen::Vector3d omega = gyro;
  const double g = accel.norm();
  if (g > 0.8 * 9.81 && g < 1.2 * 9.81) {
    const Eigen::Vector3d up_measured = accel / g;
    const Eigen::Vector3d up_estimated = q.conjugate() * Eigen::Vector3d::UnitZ();
    omega += options_.tilt_gain * up_measured.cross(up_estimated);
  }
  const double angle = omega.norm() * dt;
  if (angle > 0) {
    q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega.normalized()))).normalized();
  }
  estimate_.angular_velocity = gyro;

  // Position: leg odometry over the limbs in stance now and at the last tick, each weighted by
  // the smaller of its two loads: a limb that is being unloaded (about to swing) may slide while
  // it still touches, and must not carry the estimate.
  std::array<Eigen::Vector3d, kNumLimbs> point;
  for (int l = 0; l < kNumLimbs; ++l) {
    const EffectorSense& e = limbs[l];
    const bool onset = e.load >= options_.stance_force && last_load_[l] < options_.stance_force;
    if (!started_ || onset) anchor_[l] = e.pose.inverse() * e.contact_point;
    point[l] = q * (e.pose * anchor_[l]);
  }
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  double weight = 0.0;
  if (started_) {
    for (int l = 0; l < kNumLimbs; ++l) {
      const double w = std::min(limbs[l].load, last_load_[l]);
      if (w >= options_.stance_force) {
        shift -= w * (point[l] - last_point_[l]);
        weight += w;
      }
    }
  }
  const bool supported = weight > 0.0;
  const Eigen::Vector3d previous = estimate_.position;
  if (supported) {
    estimate_.position += shift / weight;
  } else if (started_) {
    estimate_.position += estimate_.linear_velocity * dt;
  }
  if (started_ && supported && dt > 0) {
    const double a = dt / (options_.velocity_time + dt);
    estimate_.linear_velocity += a * ((estimate_.position - previous) / dt - estimate_.linear_velocity);
  }
  last_point_ = point;
  for (int l = 0; l < kNumLimbs; ++l) last_load_[l] = limbs[l].load;
  started_ = true;
}

}  // namespace hmp::sim
