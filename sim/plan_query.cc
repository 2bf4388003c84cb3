#include "sim/plan_query.h"

#include <filesystem>

#include "sim/mujoco_model.h"
#include "sim/world_loader.h"

namespace hmp::sim {

PlanningWorld LoadPlanningWorld(const std::string& world_file, const std::string& source_dir) {
  PlanningWorld out;
  out.world_file = world_file;
  const ModelPtr model = LoadModel(world_file);
  out.world = LoadWorldModel(model.get());
  const std::filesystem::path urdf = std::filesystem::path(source_dir) / "models/mhi_humanoid.urdf";
  if (std::filesystem::exists(urdf)) {
    out.robot = std::make_unique<planner::RobotModel>(planner::RobotModel::LoadUrdf(urdf.string()));
  }
  return out;
}

}  // namespace hmp::sim
