// Fuzzes the controller YAML configs (controllers/*_controller.h FromYamlFile, the files of
// controllers/config/ and `--controller-config`): every controller reads the same document, and
// may refuse it only with std::runtime_error (the readers' documented error, which YAML::Exception
// also is). The readers take a file, so each input is written to one scratch file first.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "controllers/crawl_controller.h"
#include "controllers/joint_trajectory_controller.h"
#include "controllers/ladder_controller.h"
#include "controllers/stand_controller.h"
#include "controllers/walking_controller.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

const std::string& ScratchFile() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    static std::string p = std::string(dir ? dir : "/tmp") + "/hmp_fuzz_controller_config_" +
                           std::to_string(::getpid()) + ".yaml";
    std::atexit([] { std::remove(p.c_str()); });  // libFuzzer ends with exit()
    return p;
  }();
  return path;
}

template <typename Read>
void Try(const char* what, Read read) {
  try {
    read();
  } catch (const std::runtime_error&) {
  } catch (const std::exception& e) {
    hmp::fuzz::Finding("controller_config",
                       std::string(what) + " threw a non-runtime_error: " + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = ScratchFile();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) hmp::fuzz::Finding("controller_config", "cannot write " + path);
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  namespace c = hmp::controllers;
  Try("WalkingConfig", [&] { c::WalkingConfig::FromYamlFile(path); });
  Try("CrawlConfig", [&] { c::CrawlConfig::FromYamlFile(path); });
  Try("LadderConfig", [&] { c::LadderConfig::FromYamlFile(path); });
  Try("JointTrajectoryConfig", [&] { c::JointTrajectoryConfig::FromYamlFile(path); });
  Try("StandConfig", [&] { c::StandConfig::FromYamlFile(path); });
  return 0;
}
