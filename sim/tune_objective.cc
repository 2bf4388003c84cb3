#include "sim/tune_objective.h"

#include <algorithm>
#include <sstream>

#include "planner/path/number_check.h"
#include "sim/mujoco_model.h"

namespace hmp::sim {
namespace {

double Squash(double x, double scale) { return std::max(0.0, x) / (std::max(0.0, x) + scale); }

// Just under 1: the secondary term of an evaluation without any success.
constexpr double kWorstSecondary = 1.0 - 1e-9;

}  // namespace

nlohmann::json ObjectiveWeights::ToJson() const {
  return {{"time", time}, {"torque", torque}, {"error", error}};
}

ObjectiveWeights ParseWeights(const std::string& text) {
  ObjectiveWeights w;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    const size_t eq = item.find('=');
    const std::string name = item.substr(0, eq);
    double* target = name == "time"     ? &w.time
                     : name == "torque" ? &w.torque
                     : name == "error"  ? &w.error
                                        : nullptr;
    if (eq == std::string::npos || target == nullptr) {
      throw InputError("--weights item '" + item +
                       "': expected time=W, torque=W or error=W (comma-separated)");
    }
    try {
      *target = ParseChecked(item.substr(eq + 1), 0.0, 1000.0, "--weights " + name);
    } catch (const NumberRangeError& e) {
      throw InputError(e.what());
    }
  }
  return w;
}

nlohmann::json TuneScore::ToJson() const {
  return {{"runs", runs},
          {"successes", successes},
          {"success_rate", success_rate},
          {"mean_sim_time", mean_sim_time},
          {"mean_peak_joint_torque", mean_peak_joint_torque},
          {"mean_error", mean_error},
          {"secondary", secondary},
          {"objective", objective}};
}

TuneScore ScoreRuns(const std::vector<nlohmann::json>& runs, const ObjectiveWeights& weights) {
  TuneScore s;
  s.runs = static_cast<int>(runs.size());
  for (const nlohmann::json& r : runs) {
    if (!r.value("success", false)) continue;
    ++s.successes;
    s.mean_sim_time += r.value("sim_time", 0.0);
    s.mean_peak_joint_torque += r.value("peak_joint_torque", 0.0);
    s.mean_error += std::max(0.0, r.value("error_to_last_waypoint", 0.0));
  }
  s.success_rate = s.runs > 0 ? static_cast<double>(s.successes) / s.runs : 0.0;
  const double total = weights.time + weights.torque + weights.error;
  if (s.successes > 0) {
    s.mean_sim_time /= s.successes;
    s.mean_peak_joint_torque /= s.successes;
    s.mean_error /= s.successes;
    if (total > 0) {
      s.secondary = (weights.time * Squash(s.mean_sim_time, kTimeScale) +
                     weights.torque * Squash(s.mean_peak_joint_torque, kTorqueScale) +
                     weights.error * Squash(s.mean_error, kErrorScale)) /
                    total;
    }
  } else if (total > 0) {
    s.secondary = kWorstSecondary;
  }
  s.objective = (s.runs - s.successes) + std::min(s.secondary, kWorstSecondary);
  return s;
}

}  // namespace hmp::sim
