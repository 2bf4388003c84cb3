#pragma once
// Declared disturbances (DESIGN.md, "Honest physics": the one use of xfrc_applied): pushes on the
// torso at stated times, for the disturbance benchmarks and for tests of the fall judge. Every
// push is part of the run's result, so a run with pushes is never mistaken for a nominal one.

#include <Eigen/Core>
#include <cstdint>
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

// Parses "T:FX,FY,FZ:D" (e.g. "12.5:100,0,0:0.2"), or the same five numbers all separated by
// commas ("12.5,100,0,0,0.2"). Throws InputError naming the text and the
// accepted form for anything else: missing fields, non-finite numbers, a negative time, a
// duration outside (0, 10] s or a force above 5 kN.
Push ParsePush(const std::string& text);

// Perturbation classes of a seeded run (`hmp bench-controllers --perturb`, `hmp execute
// --perturb`), each drawn from the run's seed in a stream of its own, so that naming another
// class leaves the others' draws as they were:
//   pose      start x, y +-2 cm, yaw +-3 deg (at reset)
//   friction  one factor on every geom's sliding friction in +-20%
//   gain      every servo's kp (and its bias term) by an independent factor in +-10%
//   mass      every robot body's mass and inertia by an independent factor in +-10%
//   latency1, latency2   joint commands take effect 1 or 2 control ticks late
//   push50, push100, push150   horizontal pushes of that many N on the torso for 0.2 s in a
//             random direction: the first at a random time in [2, 12) s, then every [5, 15) s
//             until the run's simulated-time budget (so a long run is pushed more often)
// The default, what a seeded run always had: pose, friction, gain.
const std::vector<std::string>& PerturbClassNames();
std::vector<std::string> DefaultPerturbClasses();
// "pose,friction,push100" -> the named classes in PerturbClassNames() order; "none" -> none.
// Throws InputError naming the option, the bad name and the accepted names; at most one latency
// and one push class.
std::vector<std::string> ParsePerturbClasses(const std::string& text,
                                             const std::string& option = "--perturb");
bool HasClass(const std::vector<std::string>& classes, const std::string& name);
// The push force of a push class (50, 100, 150 N), 0 if none is named; latency ticks likewise.
double PushForceOf(const std::vector<std::string>& classes);
int LatencyTicksOf(const std::vector<std::string>& classes);

// A seeded generator for one class's draws: the same (seed, class) always gives the same stream.
std::uint64_t ClassSeed(std::uint64_t seed, const std::string& name);
// The pushes of a push class for a run of at most `until` s (see above).
std::vector<Push> DrawPushes(std::uint64_t seed, double force, double until);
// Independent mass factors in [0.9, 1.1], one per body.
std::vector<double> DrawMassScales(std::uint64_t seed, int bodies);

// Sets the torso's external force for the current time: the sum of the pushes acting now, zero
// otherwise. Call before every physics step.
void ApplyPushes(const std::vector<Push>& pushes, Simulation* sim);

}  // namespace hmp::sim
