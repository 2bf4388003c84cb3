#include "sim/hook_latch.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace hmp::sim {

std::string HookLatchName(Limb limb) {
  return std::string(kLimbNames[LimbIndex(limb)]) + "_hook_latch";
}

nlohmann::json LatchEvent::ToJson() const {
  return {{"time", time},   {"limb", limb},   {"event", event}, {"bar", bar},
          {"distance", distance}, {"force", force}, {"speed", speed}};
}

HookLatch::HookLatch(Simulation* sim, std::vector<planner::Bar> bars, HookLatchConfig config)
    : sim_(sim), bars_(std::move(bars)), config_(config) {
  mjModel* m = sim_->mutable_model();
  available_ = true;
  for (const planner::Bar& bar : bars_) {
    bar_geom_.push_back(mj_name2id(m, mjOBJ_GEOM, bar.name.c_str()));
  }
  for (int l = 0; l < kNumLimbs; ++l) {
    eq_[l] = mj_name2id(m, mjOBJ_EQUALITY, HookLatchName(static_cast<Limb>(l)).c_str());
    bar_of_[l] = -1;
    if (eq_[l] < 0) {
      available_ = false;
      continue;
    }
    m->eq_active[eq_[l]] = 0;
    // The hook's material: from the hook site towards its bar's and its tip's centres, in the
    // end-effector frame (models/mhi_humanoid.xml, "<limb>_hook_bar", "<limb>_hook_tip").
    const std::string limb_name = kLimbNames[l];
    const int site = sim_->robot().hook_site[l];
    const Eigen::Vector3d site_pos(m->site_pos[3 * site], m->site_pos[3 * site + 1],
                                   m->site_pos[3 * site + 2]);
    const int bar_geom = mj_name2id(m, mjOBJ_GEOM, (limb_name + "_hook_bar").c_str());
    const int tip_geom = mj_name2id(m, mjOBJ_GEOM, (limb_name + "_hook_tip").c_str());
    if (bar_geom < 0 || tip_geom < 0 || m->geom_bodyid[bar_geom] != m->site_bodyid[site] ||
        m->geom_bodyid[tip_geom] != m->site_bodyid[site]) {
      throw SimError("hook latch: the " + limb_name + " hook needs geoms " + limb_name +
                     "_hook_bar and " + limb_name + "_hook_tip on the hook site's body");
    }
    // The contact normal a bar held at the hook site meets on a capsule: from the site to the
    // nearest point of the capsule's axis (the bar's underside: +z of the end-effector frame;
    // the tip's inner side: +x).
    auto dir = [&](int g) {
      const Eigen::Vector3d centre(m->geom_pos[3 * g], m->geom_pos[3 * g + 1],
                                   m->geom_pos[3 * g + 2]);
      const Eigen::Quaterniond q(m->geom_quat[4 * g], m->geom_quat[4 * g + 1],
                                 m->geom_quat[4 * g + 2], m->geom_quat[4 * g + 3]);
      const Eigen::Vector3d half = q * Eigen::Vector3d(0, 0, m->geom_size[3 * g + 1]);
      const double t = std::clamp((site_pos - centre).dot(half) / half.squaredNorm(), -1.0, 1.0);
      return (centre + t * half - site_pos).normalized();
    };
    bar_dir_[l] = dir(bar_geom);
    hook_geom_[l] = {bar_geom, tip_geom};
    tip_dir_[l] = dir(tip_geom);
    hook_normal_[l] = bar_dir_[l].cross(tip_dir_[l]).normalized();
  }
}

double HookLatch::HookSpeed(Limb limb) const {
  const int site = sim_->robot().hook_site[LimbIndex(limb)];
  mjtNum v[6];
  mj_objectVelocity(sim_->model(), sim_->data(), mjOBJ_SITE, site, v, 0);
  return Eigen::Vector3d(v[3], v[4], v[5]).norm();
}

Eigen::Vector3d HookLatch::LoadOnHook(Limb limb) const {
  const int l = LimbIndex(limb);
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  if (!latched_[l]) return f;
  const mjData* d = sim_->data();
  // A connect equality's three rows are the world x, y, z of (body1 anchor - body2 anchor); its
  // generalised force is J^T efc_force, so efc_force is the force on body1 (the hook) at the
  // anchor, in the world frame.
  int k = 0;
  for (int i = 0; i < d->nefc && k < 3; ++i) {
    if (d->efc_type[i] == mjCNSTR_EQUALITY && d->efc_id[i] == eq_[l]) f[k++] = d->efc_force[i];
  }
  return f;
}

bool HookLatch::HoldsInto(Limb limb, const Eigen::Vector3d& load) const {
  const int l = LimbIndex(limb);
  if (load.norm() <= config_.pull_out_deadband) return true;
  const mjData* d = sim_->data();
  const int body = sim_->robot().effector_body[l];
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(d->xmat + 9 * body);
  const Eigen::Vector3d f = r.transpose() * load;  // end-effector frame
  // In the hook's plane: the load's angle from the tip's direction towards the bar's.
  const Eigen::Vector3d n = hook_normal_[l];
  const Eigen::Vector3d in_plane = f - f.dot(n) * n;
  if (in_plane.norm() <= config_.pull_out_deadband) return true;  // along the bar: slip decides
  const Eigen::Vector3d x = tip_dir_[l];
  const Eigen::Vector3d y = x.cross(n);  // in plane, towards the bar's side
  const double sector = std::atan2(bar_dir_[l].dot(y), bar_dir_[l].dot(x));
  const double angle = std::atan2(in_plane.dot(y), in_plane.dot(x));
  const double widen = std::atan(config_.friction);
  return angle >= -widen && angle <= sector + widen;
}

double HookLatch::NearestBar(Limb limb, int* bar) const {
  const mjData* d = sim_->data();
  const int site = sim_->robot().hook_site[LimbIndex(limb)];
  const Eigen::Vector3d p(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                          d->site_xpos[3 * site + 2]);
  double best = std::numeric_limits<double>::infinity();
  *bar = -1;
  for (size_t i = 0; i < bars_.size(); ++i) {
    const double dist = bars_[i].DistanceToAxis(p);
    if (dist < best) {
      best = dist;
      *bar = static_cast<int>(i);
    }
  }
  return best;
}

void HookLatch::Log(Limb limb, const char* event, int bar, double distance, double force,
                    double speed) {
  LatchEvent e;
  e.time = sim_->time();
  e.limb = kLimbNames[LimbIndex(limb)];
  e.event = event;
  e.bar = bar >= 0 ? bars_[bar].name : "";
  e.distance = std::isfinite(distance) ? distance : -1.0;
  e.force = force;
  e.speed = speed;
  spdlog::debug("latch t={:.3f} {} {} bar={} distance={:.4f} force={:.1f} speed={:.3f}", e.time,
                e.limb, e.event, e.bar, e.distance, e.force, e.speed);
  events_.push_back(std::move(e));
}

controllers::LatchResult HookLatch::Request(Limb limb) {
  const int l = LimbIndex(limb);
  if (latched_[l]) return controllers::LatchResult::kAlreadyLatched;
  int bar = -1;
  const double distance = NearestBar(limb, &bar);
  if (!available_ || bar < 0 || distance > config_.latch_radius) {
    // A controller retries every tick: log the first refusal of a series only.
    if (!refusing_[l]) Log(limb, "refused", bar, distance, 0.0, HookSpeed(limb));
    refusing_[l] = true;
    return controllers::LatchResult::kTooFar;
  }
  const double speed = HookSpeed(limb);
  if (config_.hook_shape && speed > config_.max_approach_speed) {
    if (!refusing_[l]) Log(limb, "refused_speed", bar, distance, 0.0, speed);
    refusing_[l] = true;
    return controllers::LatchResult::kTooFast;
  }
  refusing_[l] = false;
  slipping_[l] = false;
  yielding_[l] = false;
  mjModel* m = sim_->mutable_model();
  const mjData* d = sim_->data();
  const int site = sim_->robot().hook_site[l];
  const int eq = eq_[l];
  // body1 anchor: the hook site in its body's frame; body2 (world) anchor: where the hook site
  // is now, within latch_radius of the axis. The hook closes where it is: anchoring on the axis
  // instead would snap the hook up to 2 cm against the servos (measured: a 2.8 kN spike, above
  // the rated load, the instant two hooks latched 2 cm off).
  const Eigen::Vector3d p(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                          d->site_xpos[3 * site + 2]);
  for (int k = 0; k < 3; ++k) {
    m->eq_data[mjNEQDATA * eq + k] = m->site_pos[3 * site + k];
    m->eq_data[mjNEQDATA * eq + 3 + k] = p[k];
  }
  m->eq_active[eq] = 1;
  latched_[l] = true;
  bar_of_[l] = bar;
  Log(limb, "latch", bar, distance, 0.0, speed);
  return controllers::LatchResult::kLatched;
}

double HookLatch::Force(Limb limb) const { return LoadOnHook(limb).norm(); }

Eigen::Vector3d HookLatch::ContactIntoHook(int l) const {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  if (bar_of_[l] < 0 || bar_geom_[bar_of_[l]] < 0) return total;
  const int bar_geom = bar_geom_[bar_of_[l]];
  for (const RobotContact& c : sim_->RobotContacts()) {
    if (c.world_geom == bar_geom && (c.robot_geom == hook_geom_[l][0] || c.robot_geom == hook_geom_[l][1])) {
      total += c.force_world;
    }
  }
  return total;
}

void HookLatch::Unlatch(int l, const char* event, double force) {
  const Limb limb = static_cast<Limb>(l);
  int bar = -1;
  const double distance = NearestBar(limb, &bar);
  sim_->mutable_model()->eq_active[eq_[l]] = 0;
  latched_[l] = false;
  refusing_[l] = false;
  slipping_[l] = false;
  yielding_[l] = false;
  Log(limb, event, bar_of_[l], distance, force, HookSpeed(limb));
  bar_of_[l] = -1;
}

void HookLatch::Release(Limb limb) {
  const int l = LimbIndex(limb);
  if (!latched_[l]) return;
  Unlatch(l, "release", Force(limb));
}

double HookLatch::CheckLoads() {
  double largest = 0.0;
  mjModel* m = sim_->mutable_model();
  const mjData* d = sim_->data();
  for (int l = 0; l < kNumLimbs; ++l) {
    if (!latched_[l]) continue;
    const Limb limb = static_cast<Limb>(l);
    if (yielding_[l]) {
      const int site = sim_->robot().hook_site[l];
      const Eigen::Vector3d p(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                              d->site_xpos[3 * site + 2]);
      const double from_axis = bars_[bar_of_[l]].DistanceToAxis(p);
      if (from_axis > config_.pull_out_distance) {
        Unlatch(l, "pulled_out", 0.0);
        spdlog::info("hook {} pulled out of its opening at t={:.3f} s ({:.3f} m from the bar axis)",
                     kLimbNames[l], sim_->time(), from_axis);
        continue;
      }
      const Eigen::Vector3d pressing = ContactIntoHook(l);
      if (pressing.norm() > config_.pull_out_deadband && HoldsInto(limb, pressing)) {
        // The bar presses into the hook again: the latch holds from here.
        double* anchor = m->eq_data + mjNEQDATA * eq_[l] + 3;
        for (int k = 0; k < 3; ++k) anchor[k] = p[k];
        m->eq_active[eq_[l]] = 1;
        yielding_[l] = false;
        Log(limb, "engage", bar_of_[l], from_axis, pressing.norm(), HookSpeed(limb));
      }
      continue;
    }
    const Eigen::Vector3d load = LoadOnHook(limb);
    const double force = load.norm();
    largest = std::max(largest, force);
    max_force_ = std::max(max_force_, force);
    if (force > config_.rated_load) {
      Unlatch(l, "overload", force);
      spdlog::warn("hook {} overloaded at t={:.3f} s: {:.0f} N > rated {:.0f} N, released",
                   kLimbNames[l], sim_->time(), force, config_.rated_load);
      continue;
    }
    if (!config_.hook_shape) continue;  // the pin: nothing but the rating lets go
    const int site = sim_->robot().hook_site[l];
    const Eigen::Vector3d p(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                            d->site_xpos[3 * site + 2]);
    Eigen::Map<Eigen::Vector3d> world_anchor(m->eq_data + mjNEQDATA * eq_[l] + 3);
    // Pulled out of its opening: the bar has left the hook's mouth.
    const double from_axis = bars_[bar_of_[l]].DistanceToAxis(p);
    if (from_axis > config_.pull_out_distance) {
      Unlatch(l, "pulled_out", force);
      spdlog::info("hook {} pulled out of its opening at t={:.3f} s ({:.3f} m from the bar axis)",
                   kLimbNames[l], sim_->time(), from_axis);
      continue;
    }
    // A load out of the hook (towards its opening) is not held: the hook yields to it, the
    // latch's constraint off, the hook's own capsules against the bar (real contacts) all that
    // holds it; it takes load again when the bar presses into it (ContactIntoHook).
    if (!HoldsInto(limb, load)) {
      if (spdlog::should_log(spdlog::level::debug)) {
        const int body = sim_->robot().effector_body[l];
        const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(d->xmat + 9 * body);
        const Eigen::Vector3d f = r.transpose() * load;
        spdlog::debug("hook {} yields: load world ({:.0f} {:.0f} {:.0f}) effector ({:.0f} {:.0f} "
                      "{:.0f}), {:.4f} m from the bar axis",
                      kLimbNames[l], load.x(), load.y(), load.z(), f.x(), f.y(), f.z(), from_axis);
      }
      m->eq_active[eq_[l]] = 0;
      yielding_[l] = true;
      slipping_[l] = false;
      Log(limb, "yield", bar_of_[l], from_axis, force, HookSpeed(limb));
      continue;
    }
    yielding_[l] = false;
    // Along the bar the hook holds only by friction: above mu times the load across the bar it
    // slides, the anchor following the hook site along the axis.
    const planner::Bar& bar = bars_[bar_of_[l]];
    const Eigen::Vector3d axis = (bar.b - bar.a).normalized();
    const double axial = std::abs(load.dot(axis));
    const double across = (load - load.dot(axis) * axis).norm();
    const bool slip = axial > config_.pull_out_deadband && axial > config_.friction * across;
    if (slip) {
      world_anchor += (p - world_anchor).dot(axis) * axis;
      if (!slipping_[l]) {
        int nearest = -1;
        Log(limb, "slip", bar_of_[l], NearestBar(limb, &nearest), force, HookSpeed(limb));
      }
    }
    slipping_[l] = slip;
  }
  return largest;
}

}  // namespace hmp::sim
