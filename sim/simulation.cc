#include "sim/simulation.h"

#include <algorithm>
#include <cmath>

namespace hmp::sim {

const char* ToString(Divergence d) {
  switch (d) {
    case Divergence::kNone: return "none";
    case Divergence::kNonFinite: return "non_finite_state";
    case Divergence::kBadQacc: return "bad_qacc";
    case Divergence::kBadQpos: return "bad_qpos";
    case Divergence::kBadQvel: return "bad_qvel";
    case Divergence::kMujocoError: return "mujoco_error";
  }
  return "unknown";
}

Simulation::Simulation(ModelPtr model)
    : model_(std::move(model)), data_(mj_makeData(model_.get())), index_(BuildRobotIndex(model_.get())) {
  mj_forward(model_.get(), data_.get());
}

std::vector<std::string> Simulation::KeyframeNames() const {
  std::vector<std::string> names;
  for (int k = 0; k < model_->nkey; ++k) names.emplace_back(mj_id2name(model_.get(), mjOBJ_KEY, k));
  return names;
}

void Simulation::ResetToKeyframe(const std::string& name) {
  const int key = mj_name2id(model_.get(), mjOBJ_KEY, name.c_str());
  if (key < 0) {
    std::string known;
    for (const auto& n : KeyframeNames()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown keyframe '" + name + "' (this model has: " + known + ")");
  }
  mj_resetDataKeyframe(model_.get(), data_.get(), key);
  mj_forward(model_.get(), data_.get());
}

void Simulation::OffsetRootAtStart(double dx, double dy, double dyaw, double dz) {
  if (data_->time != 0.0) {
    throw SimError("OffsetRootAtStart at t=" + std::to_string(data_->time) +
                   " s: the start pose may only change before the first step");
  }
  double* q = data_->qpos + index_.root_qpos_adr;
  q[0] += dx;
  q[1] += dy;
  q[2] += dz;
  Eigen::Quaterniond turned =
      Eigen::AngleAxisd(dyaw, Eigen::Vector3d::UnitZ()) * Eigen::Quaterniond(q[3], q[4], q[5], q[6]);
  turned.normalize();
  q[3] = turned.w();
  q[4] = turned.x();
  q[5] = turned.y();
  q[6] = turned.z();
  mj_forward(model_.get(), data_.get());
}

StepReport Simulation::Step(int steps) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  for (int s = 0; s < steps; ++s) {
    const int qacc_warnings = d->warning[mjWARN_BADQACC].number;
    const int qpos_warnings = d->warning[mjWARN_BADQPOS].number;
    const int qvel_warnings = d->warning[mjWARN_BADQVEL].number;
    try {
      mj_step(m, d);
    } catch (const SimError& e) {
      return {Divergence::kMujocoError, e.what()};
    }
    const double t = d->time;
    if (d->warning[mjWARN_BADQACC].number > qacc_warnings) {
      return {Divergence::kBadQacc, "simulation diverged at t=" + std::to_string(t) +
                                        " s: MuJoCo reported unstable accelerations (bad qacc)"};
    }
    if (d->warning[mjWARN_BADQPOS].number > qpos_warnings) {
      return {Divergence::kBadQpos, "simulation diverged at t=" + std::to_string(t) + " s: bad qpos"};
    }
    if (d->warning[mjWARN_BADQVEL].number > qvel_warnings) {
      return {Divergence::kBadQvel, "simulation diverged at t=" + std::to_string(t) + " s: bad qvel"};
    }
    for (int i = 0; i < m->nq; ++i) {
      if (!std::isfinite(d->qpos[i])) {
        return {Divergence::kNonFinite, "simulation diverged at t=" + std::to_string(t) +
                                            " s: qpos[" + std::to_string(i) + "] is not finite"};
      }
    }
  }
  return {};
}

Eigen::Vector3d Simulation::TorsoPosition() const {
  return Eigen::Map<const Eigen::Vector3d>(data_->qpos + index_.root_qpos_adr);
}

Eigen::Quaterniond Simulation::TorsoOrientation() const {
  const double* q = data_->qpos + index_.root_qpos_adr + 3;
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}

double Simulation::TorsoTilt() const {
  const Eigen::Vector3d z = TorsoOrientation() * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(z.z(), -1.0, 1.0));
}

std::vector<RobotContact> Simulation::RobotContacts() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  std::vector<RobotContact> contacts;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool robot1 = index_.is_robot_body[m->geom_bodyid[c.geom1]];
    const bool robot2 = index_.is_robot_body[m->geom_bodyid[c.geom2]];
    if (robot1 == robot2) continue;  // world-world or self contact
    RobotContact rc;
    rc.robot_geom = robot1 ? c.geom1 : c.geom2;
    rc.world_geom = robot1 ? c.geom2 : c.geom1;
    rc.robot_body = m->geom_bodyid[rc.robot_geom];
    rc.effector_limb = EffectorLimbOfBody(index_, rc.robot_body);
    mjtNum local[6];
    mj_contactForce(m, d, i, local);
    // The contact frame's rows are its axes in world coordinates; the force acts on geom2.
    Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> frame(c.frame);
    Eigen::Vector3d f = frame.transpose() * Eigen::Vector3d(local[0], local[1], local[2]);
    rc.force_world = robot1 ? Eigen::Vector3d(-f) : f;
    rc.position = Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]);
    contacts.push_back(rc);
  }
  return contacts;
}

}  // namespace hmp::sim
