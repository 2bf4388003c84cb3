#pragma once
// The hook latch: emulation of the mechanical hook closing on a rung or handrail (DESIGN.md,
// "Honest physics"). One `connect` equality per hook, `<limb>_hook_latch`, declared inactive in
// the robot model (models/mhi_humanoid.xml, so every world has them). MuJoCo 2.2.2 keeps
// eq_active in mjModel, so the latch toggles m->eq_active between steps; eq_data re-anchors it at
// latch time: body1 anchor = the hook site in the limb's last link frame, body2 (world) anchor =
// where the hook site is at that moment (within 2 cm of the bar axis; anchoring on the axis
// itself snapped the hook against the servos with a 2.8 kN spike).
//
// Latches only on request and only when the hook site is within `latch_radius` (2 cm) of a
// rung or handrail axis; releases on request or when the constraint force (the equality's
// efc_force rows) exceeds `rated_load`. Every latch, release and overload is logged with time,
// limb, bar, distance and force; refusals once per series of retries.

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "controllers/robot_interface.h"
#include "planner/world/world_model.h"
#include "sim/simulation.h"

namespace hmp::sim {

struct HookLatchConfig {
  double latch_radius = 0.02;  // m, hook site to bar axis, as DESIGN.md states
  // N, per hook. Engineering estimate: 150 kg robot, 1.7x its weight on one hook (2500 N) before
  // the hook mechanism lets go; two hooks hold the robot's weight with margin for the dynamic
  // loads of a limb swing.
  double rated_load = 2500.0;
};

struct LatchEvent {
  double time = 0.0;      // s
  std::string limb;       // "left_arm", ...
  std::string event;      // "latch", "refused", "release", "overload"
  std::string bar;        // rung/handrail name (nearest bar for refusals); empty if none
  double distance = 0.0;  // m, hook site to the bar axis when the event happened
  double force = 0.0;     // N, constraint force (release/overload); 0 for latch/refused
  nlohmann::json ToJson() const;
};

class HookLatch {
 public:
  // `bars`: rungs and handrails of the world (sim/world_loader.h). Finds the four latch
  // equalities by name; a world without them has no latches (every request is refused and
  // logged as such). Switches all four off.
  HookLatch(Simulation* sim, std::vector<planner::Bar> bars, HookLatchConfig config = {});

  bool available() const { return available_; }
  controllers::LatchResult Request(Limb limb);
  void Release(Limb limb);
  // Call after every physics step (or control tick): releases overloaded hooks. Returns the
  // largest latch force seen this call (N).
  double CheckLoads();

  bool latched(Limb limb) const { return latched_[LimbIndex(limb)]; }
  // Current constraint force on a hook (N), 0 when not latched.
  double Force(Limb limb) const;
  // Distance from the hook site to the nearest bar axis (m) and that bar's index (-1 if none).
  double NearestBar(Limb limb, int* bar) const;
  const std::vector<LatchEvent>& events() const { return events_; }
  double max_force() const { return max_force_; }
  const HookLatchConfig& config() const { return config_; }

 private:
  void Log(Limb limb, const char* event, int bar, double distance, double force);

  Simulation* sim_;
  std::vector<planner::Bar> bars_;
  HookLatchConfig config_;
  bool available_ = false;
  std::array<int, kNumLimbs> eq_{};  // equality ids
  std::array<bool, kNumLimbs> latched_{};
  std::array<bool, kNumLimbs> refusing_{};  // last request refused (logged once per series)
  std::array<int, kNumLimbs> bar_of_{};
  std::vector<LatchEvent> events_;
  double max_force_ = 0.0;
};

// The name of the latch equality of a limb: "<limb>_hook_latch".
std::string HookLatchName(Limb limb);

}  // namespace hmp::sim
