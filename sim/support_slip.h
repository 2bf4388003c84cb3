#pragma once
// How far the robot's supports slid while they carried it: for each limb, from the moment its
// end effector comes to carry load on the world (vertical contact force above `load_fraction`
// of the robot's weight) until it stops, the horizontal distance its sole site moved from where
// it was then. A controller that moves the body by dragging loaded soles (a closed chain of
// limbs commanded from a torso pose the robot is not at) passes a COM-based success judge and
// a fall judge, and shows here. Leg odometry assumes exactly this distance is zero
// (sim/state_estimator.h). A latched limb is not measured (its stance ends when it latches): a
// hooked foot pivots about its rung, which moves its sole site without any slide, and a
// latched hook's slide along its bar is the latch's to report (hook_latch.h logs it).
// Read-only: the physics is the same with or without the monitor.

#include <array>
#include <nlohmann/json.hpp>
#include <string>

#include "planner/path/hybrid_path.h"
#include "sim/simulation.h"

namespace hmp::sim {

// The largest slide of one limb's support over a run, with when and in which mode it happened.
struct SupportSlide {
  double distance = 0.0;  // m, horizontal, from where the support took its load
  double time = -1.0;     // s, when that distance was reached; -1: the limb never carried load
  planner::Representation mode = planner::Representation::kBiped;
  int stances = 0;  // loaded periods of this limb over the run
  // m, the slides of all its stances added (each stance's distance at its end): a gait that
  // drags its supports a little every stance shows here, not in the largest.
  double total = 0.0;
  nlohmann::json ToJson() const;
};

struct SupportSlip {
  std::array<SupportSlide, kNumLimbs> limbs;  // robot_layout.h limb order
  // The largest over all limbs, and per mode (the largest of any limb while in that mode).
  double max_distance = 0.0;
  std::array<double, 4> max_by_mode{};  // indexed by Representation (biped, crawl, ladder, full)
  nlohmann::json ToJson() const;
};

class SupportSlipMonitor {
 public:
  // A support takes its load above load_fraction * weight (below is a touch: a landing sole's
  // first contact, a swinging hook brushing a bar) and keeps it until the load has stayed below
  // release_fraction * weight for release_time: a sole whose contact force flickers (a crawl's
  // supports as the weight shifts between them, a sliding sole chattering on the floor) is one
  // stance, not many, so that a slide across the flicker is seen. A swing lasts 0.5 s or more.
  explicit SupportSlipMonitor(const Simulation& sim, double load_fraction = 0.1,
                              double release_fraction = 0.01, double release_time = 0.1);

  // After a physics step, with the mode of the segment running (or that last ran) and which
  // hooks are latched (none when not given).
  void Sample(const Simulation& sim, planner::Representation mode,
              const std::array<bool, kNumLimbs>& latched = {});

  const SupportSlip& result() const { return result_; }

 private:
  double load_threshold_ = 0.0, release_threshold_ = 0.0;  // N
  double release_time_ = 0.0;                              // s
  std::array<bool, kNumLimbs> loaded_{};
  std::array<double, kNumLimbs> unloaded_since_{};  // s; while loaded_, when its load last dropped
  std::array<Eigen::Vector2d, kNumLimbs> anchor_{};
  std::array<double, kNumLimbs> ended_total_{};  // m, the slides of the stances that ended
  SupportSlip result_;
};

}  // namespace hmp::sim
