#include "sim/mujoco_model.h"

#include <spdlog/spdlog.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>

namespace hmp::sim {
namespace {

void ThrowOnMujocoError(const char* msg) { throw SimError(std::string("MuJoCo error: ") + msg); }

void LogMujocoWarning(const char* msg) { spdlog::debug("MuJoCo warning: {}", msg); }

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = ThrowOnMujocoError;
    mju_user_warning = LogMujocoWarning;
  });
}

ModelPtr LoadModel(const std::string& path) {
  InstallMujocoHandlers();
  if (!std::filesystem::exists(path)) {
    throw InputError("model file not found: " + path);
  }
  if (!std::ifstream(path).good()) {
    throw InputError("model file not readable: " + path);
  }
  std::array<char, 2048> error{};
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
  if (m == nullptr) {
    throw InputError("cannot load MJCF " + path + ": " + error.data());
  }
  return ModelPtr(m);
}

ModelPtr LoadModelFromString(const std::string& xml, const std::string& name) {
  InstallMujocoHandlers();
  // mj_loadXML reads files (or a VFS); a temporary file keeps this simple and 2.2-compatible.
  namespace fs = std::filesystem;
  fs::path tmp = fs::temp_directory_path() /
                 ("hmp_model_" + std::to_string(std::hash<std::string>{}(xml)) + ".xml");
  {
    std::ofstream out(tmp);
    out << xml;
  }
  std::array<char, 2048> error{};
  mjModel* m = mj_loadXML(tmp.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
  fs::remove(tmp);
  if (m == nullptr) {
    throw InputError("cannot load MJCF " + name + ": " + error.data());
  }
  return ModelPtr(m);
}

}  // namespace hmp::sim
