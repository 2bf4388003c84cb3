// Fuzzes the world loader: an MJCF string compiled by MuJoCo 2.2.2 from a virtual file system
// (mj_defaultVFS / mj_makeEmptyFileVFS / mj_loadXML with the VFS; no disk), then
// sim::LoadWorldModel. MuJoCo may refuse the string (null model, or its error handler's SimError);
// the loader may refuse the model only with WorldLoadError.

#include <mujoco/mujoco.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>

#include "sim/mujoco_model.h"
#include "sim/world_loader.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

constexpr char kFile[] = "fuzz_world.xml";

mjVFS* Vfs() {
  static mjVFS* vfs = [] {
    hmp::sim::InstallMujocoHandlers();  // mju_error -> SimError, warnings counted, not printed
    auto* v = new mjVFS;                // ~2 MB: one for the whole run
    mj_defaultVFS(v);
    return v;
  }();
  return vfs;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // An empty VFS file is refused by mj_makeEmptyFileVFS itself (size must be positive).
  if (size == 0 || size > (1 << 20)) return 0;
  mjVFS* vfs = Vfs();
  if (mj_makeEmptyFileVFS(vfs, kFile, static_cast<int>(size)) != 0) {
    hmp::fuzz::Finding("world_loader", "mj_makeEmptyFileVFS failed");
  }
  const int index = mj_findFileVFS(vfs, kFile);
  std::memcpy(vfs->filedata[index], data, size);
  std::array<char, 1024> error{};
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(kFile, vfs, error.data(), static_cast<int>(error.size()));
  } catch (const hmp::sim::SimError&) {
    m = nullptr;
  }
  mj_deleteFileVFS(vfs, kFile);
  if (!m) return 0;
  const hmp::sim::ModelPtr model(m);
  try {
    hmp::sim::LoadWorldModel(model.get());
  } catch (const hmp::sim::WorldLoadError&) {
  } catch (const hmp::sim::SimError&) {  // MuJoCo's own error (mju_error) during kinematics
  } catch (const std::exception& e) {
    hmp::fuzz::Finding("world_loader", std::string("threw a non-WorldLoadError: ") + e.what());
  }
  return 0;
}
