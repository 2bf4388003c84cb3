#include "tests/support/test_paths.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <atomic>
#include <filesystem>
#include <mutex>

namespace hmp::test {
namespace {

std::atomic<int> g_warnings{0};

void CountWarning(const char* msg) {
  ++g_warnings;
  ADD_FAILURE() << "MuJoCo warning: " << msg;
}

}  // namespace

std::string SourcePath(const std::string& relative) {
  return std::string(HMP_SOURCE_DIR) + "/" + relative;
}

std::string OutputPath(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(HMP_BINARY_DIR) / "test_out";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

int MujocoWarningCount() { return g_warnings.load(); }

MujocoWarningGuard::MujocoWarningGuard() : start_count_(g_warnings.load()) {
  mju_user_warning = CountWarning;
}

MujocoWarningGuard::~MujocoWarningGuard() = default;

int MujocoWarningGuard::NewWarnings() const { return g_warnings.load() - start_count_; }

}  // namespace hmp::test
