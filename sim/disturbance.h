#pragma once
// Declared disturbances (DESIGN.md, "Honest physics": the one use of xfrc_applied): pushes on the
// torso at stated times, for the disturbance benchmarks and for tests of the fall judge. Every
// push is part of the run's result, so a run with pushes is never mistaken for a nominal one.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/simulation.h"

namespace hmp::sim {

// A force on the torso's centre of mass, world frame, during [time, time + duration).
struct Push {
  double time = 0.0;                                // s of simulated time
  double duration = 0.2;                            // s
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N
  nlohmann::json ToJson() const;
};

// Parses "T:FX,FY,FZ:D" (e.g. "12.5:100,0,0:0.2"). Throws InputError naming the text and the
// accepted form for anything else: missing fields, non-finite numbers, a negative time, a
// duration outside (0, 10] s or a force above 5 kN.
Push ParsePush(const std::string& text);

// Sets the torso's external force for the current time: the sum of the pushes acting now, zero
// otherwise. Call before every physics step.
void ApplyPushes(const std::vector<Push>& pushes, Simulation* sim);

}  // namespace hmp::sim
