#pragma once
// Input checks shared by CLI commands: bad input must fail early with exit code 2.

#include <mujoco/mujoco.h>

#include <string>

#include "sim/mujoco_model.h"
#include "sim/renderer.h"

namespace hmp::cli {

// A fixed camera must exist in the world before any simulation or rendering starts.
inline void RequireCamera(const mjModel* m, const sim::CameraSpec& camera, const std::string& world) {
  if (camera.mode == sim::CameraMode::kFixed &&
      mj_name2id(m, mjOBJ_CAMERA, camera.target.c_str()) < 0) {
    throw sim::InputError("world " + world + " has no camera named '" + camera.target +
                          "' (use --camera track, track:BODY, free or a camera of the world)");
  }
  if (camera.mode == sim::CameraMode::kTracking &&
      mj_name2id(m, mjOBJ_BODY, camera.target.c_str()) < 0) {
    throw sim::InputError("world " + world + " has no body named '" + camera.target + "' to track");
  }
}

}  // namespace hmp::cli
