#include <iostream>

#include "sim/model_info.h"
#include "tools/hmp/commands.h"

namespace hmp::cli {

Command AddInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Describe a robot model or a world (MJCF)");
  auto path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("MODEL_OR_WORLD", *path, "MJCF file")->required();
  cmd->add_flag("--json", *json, "print JSON instead of text");
  return [path, json]() {
    const nlohmann::json info = sim::ModelInfo(*path);
    if (*json) {
      std::cout << info.dump(2) << "\n";
      return 0;
    }
    std::cout << "file: " << info["file"].get<std::string>() << "\n"
              << "nq " << info["nq"] << ", nv " << info["nv"] << ", nu " << info["nu"] << "\n"
              << "mass: " << info["mass"].get<double>() << " kg\n";
    if (info.contains("standing_height")) {
      std::cout << "standing_height: " << info["standing_height"].get<double>() << " m\n";
    }
    for (const auto& limb : info["limbs"]) {
      std::cout << "limb " << limb["name"].get<std::string>() << ":";
      for (const auto& j : limb["joints"]) std::cout << " " << j.get<std::string>();
      std::cout << "\n";
    }
    if (info.contains("world")) {
      std::cout << "world:";
      for (const auto& [k, v] : info["world"].items()) std::cout << " " << k << "=" << v.dump();
      std::cout << "\n";
    }
    return 0;
  };
}

}  // namespace hmp::cli
