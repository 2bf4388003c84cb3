#include "sim/hook_latch.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <limits>

namespace hmp::sim {

std::string HookLatchName(Limb limb) {
  return std::string(kLimbNames[LimbIndex(limb)]) + "_hook_latch";
}

nlohmann::json LatchEvent::ToJson() const {
  return {{"time", time}, {"limb", limb},         {"event", event},
          {"bar", bar},   {"distance", distance}, {"force", force}};
}

HookLatch::HookLatch(Simulation* sim, std::vector<planner::Bar> bars, HookLatchConfig config)
    : sim_(sim), bars_(std::move(bars)), config_(config) {
  mjModel* m = sim_->mutable_model();
  available_ = true;
  for (int l = 0; l < kNumLimbs; ++l) {
    eq_[l] = mj_name2id(m, mjOBJ_EQUALITY, HookLatchName(static_cast<Limb>(l)).c_str());
    bar_of_[l] = -1;
    if (eq_[l] < 0) {
      available_ = false;
      continue;
    }
    m->eq_active[eq_[l]] = 0;
  }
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

void HookLatch::Log(Limb limb, const char* event, int bar, double distance, double force) {
  LatchEvent e;
  e.time = sim_->time();
  e.limb = kLimbNames[LimbIndex(limb)];
  e.event = event;
  e.bar = bar >= 0 ? bars_[bar].name : "";
  e.distance = std::isfinite(distance) ? distance : -1.0;
  e.force = force;
  spdlog::debug("latch t={:.3f} {} {} bar={} distance={:.4f} force={:.1f}", e.time, e.limb, e.event,
                e.bar, e.distance, e.force);
  events_.push_back(std::move(e));
}

controllers::LatchResult HookLatch::Request(Limb limb) {
  const int l = LimbIndex(limb);
  if (latched_[l]) return controllers::LatchResult::kAlreadyLatched;
  int bar = -1;
  const double distance = NearestBar(limb, &bar);
  if (!available_ || bar < 0 || distance > config_.latch_radius) {
    // A controller retries every tick: log the first refusal of a series only.
    if (!refusing_[l]) Log(limb, "refused", bar, distance, 0.0);
    refusing_[l] = true;
    return controllers::LatchResult::kTooFar;
  }
  refusing_[l] = false;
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
  Log(limb, "latch", bar, distance, 0.0);
  return controllers::LatchResult::kLatched;
}

double HookLatch::Force(Limb limb) const {
  const int l = LimbIndex(limb);
  if (!latched_[l]) return 0.0;
  const mjData* d = sim_->data();
  double sq = 0.0;
  for (int i = 0; i < d->nefc; ++i) {
    if (d->efc_type[i] == mjCNSTR_EQUALITY && d->efc_id[i] == eq_[l]) {
      sq += d->efc_force[i] * d->efc_force[i];
    }
  }
  return std::sqrt(sq);
}

void HookLatch::Release(Limb limb) {
  const int l = LimbIndex(limb);
  if (!latched_[l]) return;
  int bar = -1;
  const double distance = NearestBar(limb, &bar);
  const double force = Force(limb);
  sim_->mutable_model()->eq_active[eq_[l]] = 0;
  latched_[l] = false;
  refusing_[l] = false;
  Log(limb, "release", bar_of_[l], distance, force);
  bar_of_[l] = -1;
}

double HookLatch::CheckLoads() {
  double largest = 0.0;
  for (int l = 0; l < kNumLimbs; ++l) {
    if (!latched_[l]) continue;
    const Limb limb = static_cast<Limb>(l);
    const double force = Force(limb);
    largest = std::max(largest, force);
    max_force_ = std::max(max_force_, force);
    if (force > config_.rated_load) {
      int bar = -1;
      const double distance = NearestBar(limb, &bar);
      sim_->mutable_model()->eq_active[eq_[l]] = 0;
      latched_[l] = false;
      Log(limb, "overload", bar_of_[l], distance, force);
      spdlog::warn("hook {} overloaded at t={:.3f} s: {:.0f} N > rated {:.0f} N, released",
                   kLimbNames[l], sim_->time(), force, config_.rated_load);
      bar_of_[l] = -1;
    }
  }
  return largest;
}

}  // namespace hmp::sim
