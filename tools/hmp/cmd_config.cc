// `hmp config dump` and `hmp config check F.yaml`: the controllers' one config schema
// (controllers/config_schema.h) as YAML, and every problem of a config file.

#include <cstdio>
#include <iostream>
#include <memory>

#include "controllers/config_schema.h"
#include "sim/mujoco_model.h"
#include "tools/hmp/commands.h"

namespace hmp::cli {

void AddConfigCommands(CLI::App& app, std::vector<std::pair<CLI::App*, Command>>* out) {
  auto* config = app.add_subcommand(
      "config", "Controller configuration: the schema of every parameter, checks of files");
  config->require_subcommand(1);

  auto file = std::make_shared<std::string>();
  auto* dump = config->add_subcommand(
      "dump",
      "Print every controller parameter as YAML (value  # unit, range: meaning); loadable by "
      "--controller-config");
  dump->add_option("--from", *file, "show this config file's values (default: the defaults)");
  out->emplace_back(dump, [file]() {
    controllers::ControllerConfigSet configs;
    if (!file->empty()) {
      try {
        configs = controllers::LoadConfigFile(*file);
      } catch (const controllers::ConfigError& e) {
        throw sim::InputError(e.what());
      }
    }
    std::cout << controllers::DumpConfigYaml(configs);
    return 0;
  });

  auto checked = std::make_shared<std::string>();
  auto* check = config->add_subcommand(
      "check", "Check a controller config file: every unknown key and out-of-range value (exit 2)");
  check->add_option("file", *checked, "YAML config file")->required();
  out->emplace_back(check, [checked]() {
    const controllers::ConfigReport report = controllers::CheckConfigFile(*checked);
    for (const std::string& problem : report.problems) {
      std::fprintf(stderr, "%s\n", problem.c_str());
    }
    if (!report.ok()) {
      std::fprintf(stderr, "%s: %zu problem%s\n", checked->c_str(), report.problems.size(),
                   report.problems.size() == 1 ? "" : "s");
      return 2;
    }
    std::printf("%s: ok\n", checked->c_str());
    return 0;
  });
}

}  // namespace hmp::cli
