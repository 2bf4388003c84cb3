#include "controllers/config_schema.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "planner/path/number_check.h"

namespace hmp::controllers {
namespace {

// One row of the schema: the member `KEY` of section `SECTION` of ControllerConfigSet. The default
// is that member's initialiser; the type is the member's.
// clang-format off
#define HMP_PARAM(SECTION, KEY, LO, HI, UNIT, MEANING)                      \
  ParamInfo{#SECTION, #KEY, LO, HI, UNIT, MEANING,                          \
            [](ControllerConfigSet& c) -> ParamRef { return &c.SECTION.KEY; }}
// clang-format on

constexpr double kPi = 3.14159265358979;

std::vector<ParamInfo> MakeSchema() {
  return {
      // ---- walking (controllers/walking_controller.h) ----
      HMP_PARAM(walking, torso_height, 0.6, 0.93, "m", "torso frame above the soles while walking"),
      HMP_PARAM(walking, lift_height, 0.005, 0.2, "m", "swing foot clearance"),
      HMP_PARAM(walking, lower_time, 0.1, 10, "s", "from the start posture down to torso_height"),
      HMP_PARAM(walking, shift_time, 0.1, 10, "s", "COM onto the pivot foot"),
      HMP_PARAM(walking, hold_time, 0, 5, "s", "settle before lift-off"),
      HMP_PARAM(walking, swing_time, 0.2, 10, "s", "lift, move, land"),
      HMP_PARAM(walking, land_time, 0, 5, "s", "both feet down before the next weight shift"),
      HMP_PARAM(walking, final_time, 0.1, 10, "s", "COM back between the feet"),
      HMP_PARAM(walking, final_hold_time, 0, 10, "s", "settle before judging success"),
      HMP_PARAM(walking, com_inward_offset, -0.05, 0.05, "m",
                "COM target in single support, towards the other foot"),
      HMP_PARAM(walking, com_kp, 0, 5, "m/m", "torso correction per m of COM error"),
      HMP_PARAM(walking, com_ki, 0, 10, "1/s", "integral of the COM correction"),
      HMP_PARAM(walking, com_kd, 0, 5, "s", "torso correction per m/s of COM velocity error"),
      HMP_PARAM(walking, max_com_correction, 0, 0.2, "m", "clamp on the torso correction"),
      HMP_PARAM(walking, ankle_kp, 0, 5, "rad/rad", "ankle correction per rad of torso tilt"),
      HMP_PARAM(walking, ankle_kd, 0, 1, "s", "ankle correction per rad/s of tilt rate"),
      HMP_PARAM(walking, hip_kp, 0, 5, "rad/rad", "hip correction per rad of torso tilt"),
      HMP_PARAM(walking, hip_kd, 0, 1, "s", "hip correction per rad/s of tilt rate"),
      HMP_PARAM(walking, max_tilt_correction, 0, 0.5, "rad", "clamp on the tilt corrections"),
      HMP_PARAM(walking, ankle_com_damping, 0, 1, "s",
                "COM velocity error as an equivalent lean of the ankles"),
      HMP_PARAM(walking, sag_feedforward, 0, 0, "",
                "static servo-sag feedforward from the planned load"),
      HMP_PARAM(walking, push_recovery, 0, 0, "",
                "capture-point push recovery: COM integral anti-windup, early landing with a "
                "bounded step adjustment (walking_controller.h)"),
      HMP_PARAM(walking, sole_half_length, 0.05, 0.2, "m",
                "support polygon of a sole (the plate is 0.24 m long)"),
      HMP_PARAM(walking, sole_half_width, 0.03, 0.1, "m",
                "support polygon of a sole (the plate is 0.13 m wide)"),
      HMP_PARAM(walking, com_integral_band, 0, 1, "m",
                "with push_recovery the COM integral integrates only errors below this (it is "
                "for the servo sag's static error; a push's wound-up integral drove the rebound)"),
      HMP_PARAM(walking, recovery_cp_margin, 0, 0.05, "m",
                "the swing lands early once the capture point is this close to the stance "
                "sole's inner, front or back edge (or past it)"),
      HMP_PARAM(walking, recovery_swing_time, 0.2, 1.5, "s",
                "early landing time (xi diverges as e^(omega t), omega ~3.3 1/s)"),
      HMP_PARAM(walking, max_step_adjustment, 0, 0.15, "m",
                "bound on a recovery step's distance from its planned footprint"),
      HMP_PARAM(walking, max_feedforward, 0, 0.5, "rad", "clamp of the feedforward per joint"),
      HMP_PARAM(walking, feedforward_scale, 0, 1.5, "",
                "fraction of the modelled sag fed forward (over 1 tips the stance)"),
      HMP_PARAM(walking, joint_damping_time, 0, 0.1, "s",
                "leg joint velocity feedback through the servos (damping = kp * this)"),
      HMP_PARAM(walking, nominal_width, 0.14, 0.4, "m", "sole-to-sole distance of the stance"),
      HMP_PARAM(walking, max_step_length, 0, 0.6, "m",
                "active foot from its nominal spot beside the pivot (reach check)"),
      HMP_PARAM(walking, min_foot_separation, 0.05, 0.4, "m", "lateral, in the pivot's frame"),
      HMP_PARAM(walking, max_foot_separation, 0.15, 0.8, "m", "lateral, in the pivot's frame"),
      HMP_PARAM(walking, max_relative_yaw, 0, kPi / 2, "rad", "active foot heading vs the pivot's"),
      HMP_PARAM(walking, max_swing_yaw, 0, kPi, "rad", "heading change of the swinging foot"),
      HMP_PARAM(walking, max_step_height, 0, 0.2, "m", "sole height difference (even terrain)"),
      HMP_PARAM(walking, pivot_tolerance, 0, 0.5, "m", "pivot foot vs where that foot is"),
      HMP_PARAM(walking, pivot_yaw_tolerance, 0, 1, "rad", "pivot heading vs that foot's"),
      HMP_PARAM(walking, max_reanchor_shift, 0, 0.5, "m",
                "measured vs planned start sole still re-anchored"),
      HMP_PARAM(walking, max_reanchor_yaw, 0, 1, "rad", "the same for the heading"),
      HMP_PARAM(walking, reanchor_fade_waypoints, 1, 100, "",
                "waypoints over which the start correction fades out"),
      HMP_PARAM(walking, final_correction_distance, 0, 0.5, "m",
                "a final foot further than this from its planned pose steps onto it"),
      HMP_PARAM(walking, final_correction_yaw, 0, 1, "rad", "the same for the heading"),
      HMP_PARAM(walking, max_final_corrections, 0, 10, "", "rounds of final correction steps"),
      HMP_PARAM(walking, goal_tolerance, 0.001, 1, "m", "COM xy to the last feet mid-point"),
      HMP_PARAM(walking, timeout_factor, 1, 10, "", "allowed time = factor * planned + margin"),
      HMP_PARAM(walking, timeout_margin, 0, 600, "s", "see timeout_factor"),
      // ---- crawl (controllers/crawl_controller.h) ----
      HMP_PARAM(crawl, lift_height, 0.005, 0.2, "m", "swing sole clearance"),
      HMP_PARAM(crawl, shift_time, 0.1, 10, "s", "COM into the next support triangle"),
      HMP_PARAM(crawl, swing_time, 0.2, 10, "s", "one limb up, across and down"),
      HMP_PARAM(crawl, land_time, 0, 5, "s", "all four down before the next shift"),
      HMP_PARAM(crawl, body_time, 0.1, 10, "s", "body onto the last pose after its four limbs"),
      HMP_PARAM(crawl, final_hold_time, 0, 10, "s", "settle before judging success"),
      HMP_PARAM(crawl, max_cycle_translation, 0.01, 0.3, "m", "body translation per creep cycle"),
      HMP_PARAM(crawl, max_cycle_yaw, 0.01, kPi / 2, "rad", "body turn per creep cycle"),
      HMP_PARAM(crawl, com_kp, 0, 5, "m/m", "body correction per m of COM error"),
      HMP_PARAM(crawl, com_ki, 0, 10, "1/s", "integral of the COM correction"),
      HMP_PARAM(crawl, max_com_correction, 0, 0.2, "m", "clamp on the body correction"),
      HMP_PARAM(crawl, tilt_kp, 0, 5, "rad/rad", "body counter-rotation per rad of tilt"),
      HMP_PARAM(crawl, max_tilt_correction, 0, 0.5, "rad", "clamp on the counter-rotation"),
      HMP_PARAM(crawl, heading_kp, 0, 5, "rad/rad", "body turn per rad of heading error"),
      HMP_PARAM(crawl, heading_ki, 0, 10, "1/s", "integral of the heading correction"),
      HMP_PARAM(crawl, max_heading_correction, 0, 0.5, "rad", "clamp on the body turn"),
      HMP_PARAM(crawl, joint_damping_time, 0, 0.5, "s",
                "added joint damping per unit servo stiffness (kd = kp * this), on the limbs' "
                "velocity error"),
      HMP_PARAM(crawl, max_damping_offset, 0, 0.2, "rad", "clamp of the damping's command offset"),
      HMP_PARAM(crawl, force_relax_rate, 0, 0.01, "m/(N s)",
                "supporting soles' commanded positions follow their internal horizontal force"),
      HMP_PARAM(crawl, ankle_admittance_rate, 0, 50, "1/s",
                "a supporting sole's ankle pitch/roll targets follow the measured angles (its "
                "torque to zero), so that the sole lies flat"),
      HMP_PARAM(crawl, wrist_roll_admittance, 0, 0, "",
                "the hands' wrist roll follows too (the legs' ankle roll always does)"),
      HMP_PARAM(crawl, sag_feedforward, 0, 0, "",
                "static servo-sag feedforward from the planned load"),
      HMP_PARAM(crawl, max_feedforward, 0, 0.5, "rad", "clamp of the feedforward per joint"),
      HMP_PARAM(crawl, max_translation, 0, 0.5, "m", "between consecutive poses (reach check)"),
      HMP_PARAM(crawl, max_yaw, 0, kPi, "rad", "between consecutive poses"),
      HMP_PARAM(crawl, max_height_change, 0, 0.5, "m", "COM height between consecutive poses"),
      HMP_PARAM(crawl, start_tolerance, 0, 0.5, "m", "robot COM to where the first pose starts"),
      HMP_PARAM(crawl, goal_tolerance, 0.001, 1, "m", "measured COM xy to the last pose"),
      HMP_PARAM(crawl, timeout_factor, 1, 10, "", "allowed time = factor * planned + margin"),
      HMP_PARAM(crawl, timeout_margin, 0, 600, "s", "see timeout_factor"),
      // ---- ladder (controllers/ladder_controller.h) ----
      HMP_PARAM(ladder, release_time, 0, 5, "s", "after a release before the limb moves"),
      HMP_PARAM(ladder, lift_time, 0.1, 10, "s", "hook out of its bar"),
      HMP_PARAM(ladder, move_time, 0.1, 10, "s", "hook to before-above its target"),
      HMP_PARAM(ladder, seat_time, 0.1, 10, "s", "hook onto its target"),
      HMP_PARAM(ladder, settle_time, 0, 5, "s", "after seating before latching"),
      HMP_PARAM(ladder, latch_timeout, 0.1, 10, "s", "latch requests before a re-seat"),
      HMP_PARAM(ladder, torso_time, 0.1, 10, "s", "torso shift between limb moves (at least)"),
      HMP_PARAM(ladder, torso_speed, 0.01, 1, "m/s", "longer torso shifts take longer"),
      HMP_PARAM(ladder, handover_time, 0, 5, "s",
                "an arrived limb goes over from the measured to the commanded torso"),
      HMP_PARAM(ladder, across_rise, 0, 0.3, "m", "long sideways hook moves go this much higher"),
      HMP_PARAM(ladder, clearance, 0, 0.3, "m", "hook above the bar while it moves"),
      HMP_PARAM(ladder, standoff, 0, 0.3, "m", "hook away from the ladder while it moves"),
      HMP_PARAM(ladder, torso_back, 0, 1.2, "m", "torso frame behind the mean hook target"),
      HMP_PARAM(ladder, torso_up, -0.8, 0.8, "m", "torso frame above the mean hook target"),
      HMP_PARAM(ladder, reach_tolerance, 0.001, 0.2, "m", "hook site to target at the end"),
      HMP_PARAM(ladder, max_limb_step, 0.1, 2, "m", "one limb's target change (reach check)"),
      HMP_PARAM(ladder, max_hook_correction, 0, 0.2, "m",
                "clamp of a re-seat's move by the measured miss"),
      HMP_PARAM(ladder, torso_gain, 0, 5, "m/m", "torso pose error into the holding limbs"),
      HMP_PARAM(ladder, hold_load, 0, 2000, "N", "each holding hook's load into it, at least"),
      HMP_PARAM(ladder, hold_friction_angle, 0, 0.46, "rad",
                "holding hook's load sector widened by this much (friction)"),
      HMP_PARAM(ladder, hold_axial, 0, 1, "", "holding hook's load along its bar / across it"),
      HMP_PARAM(ladder, hold_gain, 0, 0.01, "m/(N s)",
                "hold target moved by its load's error (0: hooks held where latched)"),
      HMP_PARAM(ladder, max_hold_offset, 0, 0.3, "m", "hold target from where the hook latched"),
      HMP_PARAM(ladder, unload_time, 0, 5, "s", "a limb's load to zero before it lets go"),
      HMP_PARAM(ladder, sole_friction, 0, 2, "", "standing sole's load, horizontal / vertical"),
      HMP_PARAM(ladder, rehook_angle, 0, 3.2, "rad",
                "a hook asked to turn by more than this where it is is re-hooked (0: never)"),
      HMP_PARAM(ladder, torso_integral_gain, 0, 10, "1/s", "integral of the torso pose error"),
      HMP_PARAM(ladder, torso_damping, 0, 2, "s", "torso velocity out of the torso command"),
      HMP_PARAM(ladder, max_torso_correction, 0, 0.5, "m", "clamp on the torso integral (m, rad)"),
      HMP_PARAM(ladder, latch_retries, 0, 10, "", "re-seats of a hook that did not latch"),
      // ---- joint_trajectory (controllers/joint_trajectory_controller.h) ----
      HMP_PARAM(joint_trajectory, velocity_fraction, 0.05, 1, "",
                "of each joint's velocity limit, at the min-jerk peak"),
      HMP_PARAM(joint_trajectory, min_duration, 0.01, 10, "s", "per waypoint when none is given"),
      HMP_PARAM(joint_trajectory, error_gain, 0, 10, "rad/rad",
                "proportional correction of the tracking error (stairs need 2)"),
      HMP_PARAM(joint_trajectory, max_correction, 0, 0.5, "rad", "clamp per joint correction"),
      HMP_PARAM(joint_trajectory, balance_ankle_kp, 0, 5, "rad/rad",
                "legs-only support: ankle correction per rad of tilt error"),
      HMP_PARAM(joint_trajectory, balance_ankle_kd, 0, 1, "s", "per rad/s of tilt rate"),
      HMP_PARAM(joint_trajectory, balance_hip_kp, 0, 5, "rad/rad",
                "hip correction per rad of tilt"),
      HMP_PARAM(joint_trajectory, balance_hip_kd, 0, 1, "s", "per rad/s of tilt rate"),
      HMP_PARAM(joint_trajectory, max_balance_correction, 0, 0.5, "rad", "clamp per joint"),
      HMP_PARAM(joint_trajectory, balance_com_gain, 0, 5, "",
                "COM error (measured vs planned) as an equivalent lean"),
      HMP_PARAM(joint_trajectory, balance_com_lead, 0, 1, "s",
                "COM error taken ahead by the torso velocity times this"),
      HMP_PARAM(joint_trajectory, sag_feedforward, 0, 0, "",
                "servo-sag feedforward of the legs in legs-only support"),
      HMP_PARAM(joint_trajectory, max_feedforward, 0, 0.5, "rad", "clamp of the feedforward"),
      HMP_PARAM(joint_trajectory, support_fade_time, 0.002, 5, "s",
                "legs-only terms fade in and out as the arms leave or touch the world"),
      HMP_PARAM(joint_trajectory, swing_placement, 0, 0, "",
                "swing sole to its planned world pose from the measured torso"),
      HMP_PARAM(joint_trajectory, max_swing_correction, 0, 1, "rad", "clamp per joint"),
      HMP_PARAM(joint_trajectory, swing_release_time, 0, 5, "s", "fade-out after touch-down"),
      HMP_PARAM(joint_trajectory, joint_tolerance, 0.001, 1, "rad", "final joints (max)"),
      HMP_PARAM(joint_trajectory, root_position_tolerance, 0.001, 1, "m",
                "final torso vs the last root"),
      HMP_PARAM(joint_trajectory, root_orientation_tolerance, 0.001, kPi, "rad",
                "final torso orientation vs the last root"),
      HMP_PARAM(joint_trajectory, settle_velocity, 0.001, 5, "rad/s, m/s", "at rest below this"),
      HMP_PARAM(joint_trajectory, settle_timeout, 0, 60, "s", "after the last waypoint's time"),
      HMP_PARAM(joint_trajectory, abort_root_distance, 0.01, 5, "m",
                "measured vs planned torso: tracking_error"),
      HMP_PARAM(joint_trajectory, max_root_step, 0.01, 5, "m",
                "root move between consecutive waypoints"),
      HMP_PARAM(joint_trajectory, limit_margin, 0, 0.1, "rad",
                "joint targets may exceed the range by this much"),
      HMP_PARAM(joint_trajectory, push_recovery, 0, 0, "",
                "plan time to a double-support waypoint on a push, held until the COM is back"),
      HMP_PARAM(joint_trajectory, recovery_trigger, 0.001, 1, "m",
                "capture error on one leg that starts a recovery"),
      HMP_PARAM(joint_trajectory, recovery_rate, 0.1, 5, "", "plan s per s during a recovery"),
      HMP_PARAM(joint_trajectory, resume_error, 0.001, 1, "m",
                "calm: COM error below this (and the velocity below calm_speed)"),
      HMP_PARAM(joint_trajectory, calm_speed, 0.001, 5, "m/s",
                "calm: COM velocity error below this"),
      HMP_PARAM(joint_trajectory, resume_hold, 0, 10, "s",
                "calm this long before the plan time runs again or a sole lifts off"),
      HMP_PARAM(joint_trajectory, max_pause, 0, 60, "s", "the plan time runs again after this"),
      // ---- stand (controllers/stand_controller.h) ----
      HMP_PARAM(stand, ankle_kp, 0, 5, "rad/rad", "ankle correction per rad of torso tilt"),
      HMP_PARAM(stand, ankle_kd, 0, 1, "s", "per rad/s of tilt rate"),
      HMP_PARAM(stand, hip_kp, 0, 5, "rad/rad", "hip correction per rad of torso tilt"),
      HMP_PARAM(stand, hip_kd, 0, 1, "s", "per rad/s of tilt rate"),
      HMP_PARAM(stand, max_correction, 0, 0.5, "rad", "clamp on each joint's correction"),
      // ---- servo: shared by walking, crawl and joint_trajectory (controllers/servo_model.h) ----
      HMP_PARAM(servo, kp, 1, 1e5, "N m/rad",
                "position-servo gains per limb joint, hip yaw to ankle yaw (the MJCF's)"),
  };
}

#undef HMP_PARAM

// Shortest text that reads back as the same double.
std::string NumberText(double v) {
  for (int precision = 6; precision <= 17; ++precision) {
    std::ostringstream out;
    out.precision(precision);
    out << v;
    if (std::stod(out.str()) == v) return out.str();
  }
  return std::to_string(v);
}

std::string RangeComment(const ParamInfo& p) {
  ControllerConfigSet scratch;
  if (std::holds_alternative<bool*>(p.ref(scratch))) return "true|false";
  return "[" + NumberText(p.lo) + ", " + NumberText(p.hi) + "]";
}

// Reads one number, checked against the parameter's range; false (and a problem) if it is not.
bool ReadNumber(const ParamInfo& p, const YAML::Node& node, const std::string& where,
                std::vector<std::string>* problems, double* out) {
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    problems->push_back(where + ": " + p.Name() + " must be " + RangeText(p.lo, p.hi, p.unit));
    return false;
  }
  try {
    *out = CheckRange(v, p.lo, p.hi, p.Name(), p.unit);
  } catch (const NumberRangeError& e) {
    problems->push_back(where + ": " + e.what());
    return false;
  }
  return true;
}

// Reads one value into its place; a problem is a message naming `where` (the file) and the key.
void ReadValue(const ParamInfo& p, const YAML::Node& node, ControllerConfigSet* configs,
               const std::string& where, std::vector<std::string>* problems) {
  const ParamRef ref = p.ref(*configs);
  auto problem = [&](const std::string& what) {
    problems->push_back(where + ": " + p.Name() + " " + what);
  };
  if (auto* v = std::get_if<double*>(&ref)) {
    ReadNumber(p, node, where, problems, *v);
  } else if (auto* count = std::get_if<int*>(&ref)) {
    double d = 0.0;
    if (!ReadNumber(p, node, where, problems, &d)) return;
    if (d != std::floor(d)) return problem("must be a whole number");
    **count = static_cast<int>(d);
  } else if (auto* flag = std::get_if<bool*>(&ref)) {
    try {
      **flag = node.as<bool>();
    } catch (const YAML::Exception&) {
      problem("must be true or false");
    }
  } else if (auto* list = std::get_if<std::array<double, 7>*>(&ref)) {
    if (!node.IsSequence() || node.size() != (*list)->size()) {
      return problem("needs 7 values (one per limb joint, hip yaw to ankle yaw)");
    }
    std::array<double, 7> read = **list;
    for (size_t i = 0; i < read.size(); ++i) {
      if (!ReadNumber(p, node[i], where, problems, &read[i])) return;
    }
    **list = read;
  }
}

// The message for a key that is not in its section's schema.
std::string UnknownKey(const std::string& section, const std::string& key) {
  std::string message = section + "." + key + " is not a " + section + " setting";
  if (key == "servo_kp") {
    message += " (the servo gains are shared by every controller: set servo.kp)";
  } else {
    message += " (`hmp config dump` lists them)";
  }
  return message;
}

void ReadSection(const std::string& section, const YAML::Node& node, ControllerConfigSet* configs,
                 const std::string& where, std::vector<std::string>* problems) {
  if (node.IsNull()) return;
  if (!node.IsMap()) {
    problems->push_back(where + ": " + section + " must be a map of " + section + " settings");
    return;
  }
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const ParamInfo* p = FindParam(section + "." + key);
    if (p == nullptr) {
      problems->push_back(where + ": " + UnknownKey(section, key));
      continue;
    }
    ReadValue(*p, kv.second, configs, where, problems);
  }
}

// The shared servo gains into every controller that feeds forward with them.
void ShareServoGains(ControllerConfigSet* c) {
  c->walking.servo_kp = c->servo.kp;
  c->crawl.servo_kp = c->servo.kp;
  c->joint_trajectory.servo_kp = c->servo.kp;
  c->ladder.servo_kp = c->servo.kp;
}

std::string ValueText(const ParamRef& ref) {
  struct Visitor {
    std::string operator()(double* v) const { return NumberText(*v); }
    std::string operator()(int* v) const { return std::to_string(*v); }
    std::string operator()(bool* v) const { return *v ? "true" : "false"; }
    std::string operator()(std::array<double, 7>* v) const {
      std::string s = "[";
      for (size_t i = 0; i < v->size(); ++i) s += (i ? ", " : "") + NumberText((*v)[i]);
      return s + "]";
    }
  };
  return std::visit(Visitor{}, ref);
}

}  // namespace

bool ParamInfo::IsNumber() const {
  ControllerConfigSet scratch;
  return std::holds_alternative<double*>(ref(scratch));
}

const std::vector<ParamInfo>& ParamSchema() {
  static const std::vector<ParamInfo> schema = MakeSchema();
  return schema;
}

const std::vector<std::string>& SectionNames() {
  static const std::vector<std::string> names = {"walking",          "crawl", "ladder",
                                                 "joint_trajectory", "stand", "servo"};
  return names;
}

const ParamInfo* FindParam(const std::string& name) {
  for (const ParamInfo& p : ParamSchema()) {
    if (p.Name() == name) return &p;
  }
  return nullptr;
}

double GetNumber(const ControllerConfigSet& configs, const std::string& name) {
  const ParamInfo* p = FindParam(name);
  if (p == nullptr) {
    throw std::invalid_argument(name +
                                " is not a controller parameter (`hmp config dump` lists "
                                "them as section.key)");
  }
  ControllerConfigSet copy = configs;  // ParamRef points into a mutable set
  const ParamRef ref = p->ref(copy);
  if (!std::holds_alternative<double*>(ref)) {
    throw std::invalid_argument(name + " is a switch, a count or a list, not a real number");
  }
  return *std::get<double*>(ref);
}

void SetNumber(ControllerConfigSet* configs, const std::string& name, double value) {
  GetNumber(*configs, name);  // exists and is a number
  const ParamInfo* p = FindParam(name);
  try {
    *std::get<double*>(p->ref(*configs)) = CheckRange(value, p->lo, p->hi, name, p->unit);
  } catch (const NumberRangeError& e) {
    throw std::invalid_argument(e.what());
  }
}

ConfigReport CheckConfigFile(const std::string& path) {
  ConfigReport report;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    report.problems.push_back("cannot read controller config " + path + ": " + e.what());
    return report;
  }
  if (root.IsNull()) return report;
  if (!root.IsMap()) {
    report.problems.push_back(path +
                              ": a controller config is a map of sections (walking, "
                              "crawl, ladder, joint_trajectory, stand, servo)");
    return report;
  }
  const auto& sections = SectionNames();
  try {  // a key that is not a scalar (a map or list as a key) is a parse problem, not a crash
    for (const auto& kv : root) {
      const std::string section = kv.first.as<std::string>();
      if (std::find(sections.begin(), sections.end(), section) == sections.end()) {
        report.problems.push_back(path + ": unknown section '" + section +
                                  "' (sections: walking, crawl, ladder, joint_trajectory, "
                                  "stand, servo)");
        continue;
      }
      ReadSection(section, kv.second, &report.configs, path, &report.problems);
    }
  } catch (const YAML::Exception& e) {
    report.problems.push_back(path + ": " + e.what());
  }
  ShareServoGains(&report.configs);
  return report;
}

ControllerConfigSet LoadConfigFile(const std::string& path) {
  if (path.empty()) return ControllerConfigSet{};
  const ConfigReport report = CheckConfigFile(path);
  if (!report.ok()) {
    std::string message = report.problems.front();
    for (size_t i = 1; i < report.problems.size(); ++i) message += "; " + report.problems[i];
    throw ConfigError(message);
  }
  return report.configs;
}

std::string DumpConfigYaml(const ControllerConfigSet& configs, bool with_schema) {
  ControllerConfigSet copy = configs;
  std::ostringstream out;
  if (with_schema) {
    out << "# hmp controller configuration (controllers/config_schema.h); read by "
           "--controller-config.\n# Every key: value  # unit, range: meaning. Missing keys keep "
           "their defaults.\n";
  }
  std::string section;
  for (const ParamInfo& p : ParamSchema()) {
    if (section != p.section) {
      section = p.section;
      out << section << ":\n";
    }
    out << "  " << p.key << ": " << ValueText(p.ref(copy));
    if (with_schema) {
      out << "  # " << (p.unit[0] ? std::string(p.unit) + ", " : "") << RangeComment(p) << ": "
          << p.meaning;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace hmp::controllers
