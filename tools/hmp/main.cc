// hmp: the command-line front end. Thin: every command is a library call in sim/ or planner/.

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <map>
#include <string>

#include "sim/mujoco_model.h"
#include "tools/hmp/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"hmp: multi-modal humanoid mobility planner and MuJoCo testbed"};
  app.require_subcommand(1);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")->capture_default_str();
  std::map<CLI::App*, hmp::cli::Command> commands;
  for (auto add : {hmp::cli::AddInfoCommand, hmp::cli::AddRenderCommand, hmp::cli::AddSimCommand,
                   hmp::cli::AddExecuteCommand, hmp::cli::AddBenchControllersCommand,
                   hmp::cli::AddPlanCommand, hmp::cli::AddBenchPlanCommand,
                   hmp::cli::AddTuneCommand, hmp::cli::AddRunCommand}) {
    const size_t before = app.get_subcommands({}).size();
    hmp::cli::Command run = add(app);
    commands[app.get_subcommands({})[before]] = run;
  }
  std::vector<std::pair<CLI::App*, hmp::cli::Command>> nested;  // after their parents
  hmp::cli::AddBenchTable1Commands(app, &nested);
  hmp::cli::AddConfigCommands(app, &nested);
  hmp::cli::AddEgraphCommands(app, &nested);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  spdlog::set_default_logger(spdlog::stderr_color_mt("hmp"));  // results own stdout
  spdlog::set_level(spdlog::level::from_str(log_level));
  spdlog::set_pattern("[%l] %v");
  for (auto& [sub, run] : nested) {
    if (sub->parsed()) commands = {{sub, run}};
  }
  for (auto& [sub, run] : commands) {
    if (!sub->parsed()) continue;
    // "bench table1", not "table1", for a nested command.
    std::string name = sub->get_name();
    if (sub->get_parent() != nullptr && sub->get_parent() != &app) {
      name = sub->get_parent()->get_name() + " " + name;
    }
    try {
      return run();
    } catch (const hmp::sim::InputError& e) {
      std::fprintf(stderr, "hmp %s: error: %s\n", name.c_str(), e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "hmp %s: error: %s\n", name.c_str(), e.what());
      return 3;
    }
  }
  return 2;
}
