#include "sim/support_slip.h"

#include <algorithm>

namespace hmp::sim {

using planner::Representation;

nlohmann::json SupportSlide::ToJson() const {
  nlohmann::json j = {{"distance", distance}, {"stances", stances}, {"total", total}};
  if (time >= 0) {
    j["time"] = time;
    j["mode"] = planner::ToString(mode);
  }
  return j;
}

nlohmann::json SupportSlip::ToJson() const {
  nlohmann::json limbs_json = nlohmann::json::object();
  for (int l = 0; l < kNumLimbs; ++l) {
    limbs_json[kLimbNames[l]] = limbs[l].ToJson();
  }
  nlohmann::json by_mode = nlohmann::json::object();
  for (int m = 0; m < planner::kNumRepresentations; ++m) {
    by_mode[planner::ToString(static_cast<Representation>(m))] = max_by_mode[m];
  }
  return {{"max", max_distance}, {"by_mode", by_mode}, {"limbs", limbs_json}};
}

SupportSlipMonitor::SupportSlipMonitor(const Simulation& sim, double load_fraction,
                                       double release_fraction, double release_time)
    : release_time_(release_time) {
  unloaded_since_.fill(-1.0);
  const mjModel* m = sim.model();
  double mass = 0.0;
  for (int b = 0; b < m->nbody; ++b) {
    if (sim.robot().is_robot_body[b]) mass += m->body_mass[b];
  }
  const double weight = mass * -m->opt.gravity[2];
  load_threshold_ = load_fraction * weight;
  release_threshold_ = release_fraction * weight;
}

void SupportSlipMonitor::Sample(const Simulation& sim, Representation mode,
                                const std::array<bool, kNumLimbs>& latched) {
  std::array<double, kNumLimbs> load{};
  for (const RobotContact& c : sim.RobotContacts()) {
    if (c.effector_limb >= 0) load[c.effector_limb] += c.force_world.z();
  }
  for (int l = 0; l < kNumLimbs; ++l) {
    const double* p = sim.data()->site_xpos + 3 * sim.robot().sole_site[l];
    const Eigen::Vector2d sole(p[0], p[1]);
    const auto end_stance = [&] {
      loaded_[l] = false;
      ended_total_[l] = result_.limbs[l].total;  // the stance's last slide is in it
    };
    if (latched[l]) {
      if (loaded_[l]) end_stance();
      continue;
    }
    if (!loaded_[l]) {
      if (load[l] <= load_threshold_) continue;
      loaded_[l] = true;
      unloaded_since_[l] = -1.0;
      anchor_[l] = sole;
      ++result_.limbs[l].stances;
    } else if (load[l] < release_threshold_) {
      // Not measured while it carries nothing: a sole lifting into its swing moves freely.
      if (unloaded_since_[l] < 0) unloaded_since_[l] = sim.time();
      if (sim.time() - unloaded_since_[l] >= release_time_) end_stance();
      continue;
    } else {
      unloaded_since_[l] = -1.0;
    }
    const double slid = (sole - anchor_[l]).norm();
    SupportSlide& s = result_.limbs[l];
    s.total = ended_total_[l] + slid;
    if (slid > s.distance || s.time < 0) {
      s.distance = std::max(s.distance, slid);
      s.time = sim.time();
      s.mode = mode;
    }
    double& by_mode = result_.max_by_mode[static_cast<int>(mode)];
    by_mode = std::max(by_mode, slid);
    result_.max_distance = std::max(result_.max_distance, slid);
  }
}

}  // namespace hmp::sim
