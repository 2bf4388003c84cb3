#pragma once
// A loaded world with the robot: reset to a keyframe, step at the model's fixed timestep, read
// the physics state. The only writes to qpos/qvel happen in ResetToKeyframe (DESIGN.md).

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sim/mujoco_model.h"
#include "sim/robot_index.h"

namespace hmp::sim {

// Why a run stopped being trustworthy.
enum class Divergence { kNone, kNonFinite, kBadQacc, kBadQpos, kBadQvel, kMujocoError };
const char* ToString(Divergence d);

struct StepReport {
  Divergence divergence = Divergence::kNone;
  std::string message;  // empty when fine
  bool ok() const { return divergence == Divergence::kNone; }
};

// A contact between a robot body and the world (or anything not in the robot).
struct RobotContact {
  int robot_geom = -1;
  int world_geom = -1;
  int robot_body = -1;
  int effector_limb = -1;                               // -1 if not a sole/hook link
  Eigen::Vector3d force_world = Eigen::Vector3d::Zero();  // N, acting on the robot
  Eigen::Vector3d position = Eigen::Vector3d::Zero();     // m, world
};

class Simulation {
 public:
  explicit Simulation(ModelPtr model);
  static Simulation FromFile(const std::string& path) { return Simulation(LoadModel(path)); }

  const mjModel* model() const { return model_.get(); }
  // Mutable only for set-up before a run (visual options, declared perturbations).
  mjModel* mutable_model() { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  mjData* data() { return data_.get(); }
  const RobotIndex& robot() const { return index_; }

  // Resets the state to a named keyframe (qpos, qvel, ctrl). Throws InputError naming the
  // available keyframes if there is none of that name.
  void ResetToKeyframe(const std::string& name);
  std::vector<std::string> KeyframeNames() const;

  // A declared start placement or perturbation (benchmark and test seeds): shifts the root by
  // (dx, dy, dz) m and turns it by dyaw rad about the vertical, after a reset and before the first
  // step. Throws SimError once the simulation has started: the robot never moves but through
  // physics.
  void OffsetRootAtStart(double dx, double dy, double dyaw, double dz = 0.0);

  // Advances `steps` physics steps; stops early and reports on NaN/inf or a MuJoCo instability
  // warning (MuJoCo 2.2 silently resets the data on bad qacc; we refuse to continue instead).
  StepReport Step(int steps = 1);

  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }

  Eigen::Vector3d TorsoPosition() const;
  Eigen::Quaterniond TorsoOrientation() const;
  // Angle between the torso's z axis and the world's, rad.
  double TorsoTilt() const;
  std::vector<RobotContact> RobotContacts() const;

 private:
  ModelPtr model_;
  DataPtr data_;
  RobotIndex index_;
};

}  // namespace hmp::sim
