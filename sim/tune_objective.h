#pragma once
// The objective of `hmp tune` (sim/controller_tuner.h): success first, then a weighted sum.
//
//   objective = failures + secondary,   secondary in [0, 1)
//
// `failures` counts the runs (fixtures x the fixed tuning seeds) that the execution judge
// (sim/execution_judge.h) did not call a success; `secondary` is the weighted mean of three
// normalised costs over the successful runs, each squashed by x / (x + scale) into [0, 1):
//   time    simulated execution time,            scale kTimeScale   (60 s)
//   torque  peak |joint servo torque| of a run,  scale kTorqueScale (300 N m)
//   error   final error to the last waypoint,    scale kErrorScale  (0.05 m)
// Since secondary < 1, one more success always beats any secondary gain: the order is
// lexicographic, and one number is what a derivative-free optimiser needs. With no successful
// run, secondary is its worst (just under 1). Weights (`--weights time=1,torque=1,error=1`) select
// the secondary terms; all zero means success alone.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hmp::sim {

constexpr double kTimeScale = 60.0;     // s
constexpr double kTorqueScale = 300.0;  // N m
constexpr double kErrorScale = 0.05;    // m

struct ObjectiveWeights {
  double time = 1.0;
  double torque = 1.0;
  double error = 1.0;
  nlohmann::json ToJson() const;
};

// "time=1,torque=0.5,error=0" (any subset; the rest keep 1). Throws InputError naming the bad
// item for unknown terms and for weights that are not finite numbers in [0, 1000].
ObjectiveWeights ParseWeights(const std::string& text);

struct TuneScore {
  int runs = 0;
  int successes = 0;
  double success_rate = 0.0;
  // Means over the successful runs (0 without any).
  double mean_sim_time = 0.0;           // s
  double mean_peak_joint_torque = 0.0;  // N m
  double mean_error = 0.0;              // m
  double secondary = 0.0;               // [0, 1)
  double objective = 0.0;               // failures + secondary
  nlohmann::json ToJson() const;
};

// Scores run summaries, each with "success", "sim_time", "peak_joint_torque" and
// "error_to_last_waypoint" (TuneEvaluator's records).
TuneScore ScoreRuns(const std::vector<nlohmann::json>& runs, const ObjectiveWeights& weights);

}  // namespace hmp::sim
