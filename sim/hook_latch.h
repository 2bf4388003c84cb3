#pragma once
// The hook latch: emulation of the mechanical hook closing on a rung or handrail (DESIGN.md,
// "Honest physics"). One `connect` equality per hook, `<limb>_hook_latch`, declared inactive in
// the robot model (models/mhi_humanoid.xml, so every world has them). MuJoCo 2.2.2 keeps
// eq_active in mjModel, so the latch toggles m->eq_active between steps; eq_data re-anchors it at
// latch time: body1 anchor = the hook site in the limb's last link frame, body2 (world) anchor =
// where the hook site is at that moment (within 2 cm of the bar axis; anchoring on the axis
// itself snapped the hook against the servos with a 2.8 kN spike).
//
// A hook, not a pin. The constraint alone would be a ball joint at wherever the hook closed; the
// latch keeps only what the hook's shape can hold (models/README.md, "Hook latch", gives the
// limits and where they come from):
// - Latches only on request, within `latch_radius` (2 cm) of a rung or handrail axis, and only
//   while the hook site moves slower than `max_approach_speed` (a closing hook bounces off a bar
//   it hits fast): else refused (LatchResult::kTooFar / kTooFast), logged once per series.
// - Holds load only into the hook: the load on the hook (the equality's efc_force, the force the
//   bar puts on the hook) must point, in the hook's plane, into the sector between the bar's and
//   the tip's contact normals (from the hook site to the nearest point of the axis of the
//   `<limb>_hook_bar` and `<limb>_hook_tip` capsules, read from the model: +z and +x of the
//   end-effector frame), widened by the friction angle atan(mu).
//   A load above `pull_out_deadband` outside that sector is not held: the hook yields ("yield":
//   the constraint off, the hook still closed; only the real contacts of its bar and tip
//   capsules with the bar hold it) until the bar presses into the hook again through those
//   contacts (above the dead band, inside the sector: "engage", the constraint back on where
//   the hook is). When the hook site is more than `pull_out_distance` from the bar axis the bar
//   has left the hook's mouth: released, logged "pulled_out".
// - Slides along the bar: a load along the bar's axis above mu times the load across it moves the
//   world anchor along the axis to the hook site (each control tick, logged once per slip
//   series as "slip"), so the bar does not hold the hook in place along its length by more
//   than friction.
// - Releases on request, or above `rated_load` ("overload").
// Every latch, refusal, slip, release, pull-out and overload is logged with time, limb, bar,
// distance, force and hook speed.

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "controllers/robot_interface.h"
#include "planner/world/world_model.h"
#include "sim/simulation.h"

namespace hmp::sim {

struct HookLatchConfig {
  // true: the hook described above. false: the former two-way pin (latch within the radius at
  // any speed, hold in every direction until the rated load) -- declared in every result as
  // "latch_model": "pin"; kept only to measure the ladder controller, which does not climb on
  // hooks yet (README, Reliability).
  bool hook_shape = true;
  double latch_radius = 0.02;  // m, hook site to bar axis, as DESIGN.md states
  // N, per hook. Engineering estimate: 150 kg robot, 1.7x its weight on one hook (2500 N) before
  // the hook mechanism lets go; two hooks hold the robot's weight with margin for the dynamic
  // loads of a limb swing.
  double rated_load = 2500.0;
  // m/s, hook site speed (world) above which a latch request is refused. Assumption: the hook
  // closes in about 0.1 s (a small geared drive) and must not travel more than a quarter of the
  // 2 cm latch radius meanwhile: 0.005 m / 0.1 s = 0.05 m/s; doubled for margin: 0.1 m/s.
  double max_approach_speed = 0.1;
  // Friction coefficient hook-on-bar (steel on painted steel, dry: 0.4-0.6 in handbook tables;
  // 0.5). It widens the holding sector by atan(0.5) = 26.6 deg and limits the axial load.
  double friction = 0.5;
  // N, loads below this never yield or slip: the direction of a near-zero load is noise.
  double pull_out_deadband = 50.0;
  // m, hook site to the bar axis beyond which the bar is out of the hook's mouth (released): the
  // 2 cm latch radius plus the 7 mm the hook's bar and tip clear a 2 cm-radius rung by, rounded.
  double pull_out_distance = 0.03;
};

struct LatchEvent {
  double time = 0.0;      // s
  std::string limb;       // "left_arm", ...
  // "latch", "refused" (too far), "refused_speed", "release", "pulled_out", "overload", "slip",
  // "yield", "engage"
  std::string event;
  std::string bar;        // rung/handrail name (nearest bar for refusals); empty if none
  double distance = 0.0;  // m, hook site to the bar axis when the event happened
  double force = 0.0;     // N, constraint force (release/overload); 0 for latch/refused
  double speed = 0.0;     // m/s, hook site speed (latch and refusals)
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
  // Call after every physics step (or control tick): releases overloaded hooks and hooks pulled
  // out of their opening, lets a hook slide along its bar. Returns the largest latch force seen
  // this call (N).
  double CheckLoads();
  // The load the bar puts on a latched hook (N, world frame); zero when not latched.
  Eigen::Vector3d LoadOnHook(Limb limb) const;
  // Whether `load` (N, world) on the hook of `limb` points into the hook (its holding sector,
  // widened by friction) or is below the dead band; false: it pulls the bar out of the opening.
  bool HoldsInto(Limb limb, const Eigen::Vector3d& load) const;
  // Hook site speed (m/s, world).
  double HookSpeed(Limb limb) const;

  bool latched(Limb limb) const { return latched_[LimbIndex(limb)]; }
  // Latched but yielding to a load out of the hook (the constraint off for now).
  bool yielding(Limb limb) const { return yielding_[LimbIndex(limb)]; }
  // Current constraint force on a hook (N), 0 when not latched.
  double Force(Limb limb) const;
  // Distance from the hook site to the nearest bar axis (m) and that bar's index (-1 if none).
  double NearestBar(Limb limb, int* bar) const;
  const std::vector<LatchEvent>& events() const { return events_; }
  double max_force() const { return max_force_; }
  const HookLatchConfig& config() const { return config_; }

 private:
  void Log(Limb limb, const char* event, int bar, double distance, double force,
           double speed = 0.0);
  void Unlatch(int l, const char* event, double force);
  // Sum of the contact forces (world, on the robot) of limb l's hook capsules on its latched bar.
  Eigen::Vector3d ContactIntoHook(int l) const;

  Simulation* sim_;
  std::vector<planner::Bar> bars_;
  HookLatchConfig config_;
  bool available_ = false;
  std::array<int, kNumLimbs> eq_{};  // equality ids
  std::array<bool, kNumLimbs> latched_{};
  std::array<bool, kNumLimbs> refusing_{};  // last request refused (logged once per series)
  std::array<bool, kNumLimbs> slipping_{};  // slipped last check (logged once per series)
  std::array<bool, kNumLimbs> yielding_{};  // closed but not holding (constraint off)
  std::array<std::array<int, 2>, kNumLimbs> hook_geom_{};  // bar and tip capsule geom ids
  std::vector<int> bar_geom_;                              // geom id of each bar (-1: none)
  // Material directions of each hook in its end-effector body frame (unit vectors from the hook
  // site towards the bar's and the tip's centres) and the hook's plane normal.
  std::array<Eigen::Vector3d, kNumLimbs> bar_dir_{}, tip_dir_{}, hook_normal_{};
  std::array<int, kNumLimbs> bar_of_{};
  std::vector<LatchEvent> events_;
  double max_force_ = 0.0;
};

// The name of the latch equality of a limb: "<limb>_hook_latch".
std::string HookLatchName(Limb limb);

}  // namespace hmp::sim
