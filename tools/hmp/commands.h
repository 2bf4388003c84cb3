#pragma once
// Subcommands of the hmp CLI. Each registers its options on the app and returns the callback
// that runs it; the callback returns the process exit code (0 ok, 1 no plan / failed, 2 bad input).

#include <CLI/CLI.hpp>
#include <functional>
#include <utility>
#include <vector>

namespace hmp::cli {

using Command = std::function<int()>;

Command AddInfoCommand(CLI::App& app);
Command AddRenderCommand(CLI::App& app);
Command AddSimCommand(CLI::App& app);
Command AddExecuteCommand(CLI::App& app);
Command AddBenchControllersCommand(CLI::App& app);
Command AddPlanCommand(CLI::App& app);
Command AddBenchPlanCommand(CLI::App& app);
Command AddRunCommand(CLI::App& app);
// Subcommands under an existing one ("bench table1", "bench merge"): each appended as (its app,
// its callback); main runs a parsed nested command instead of its parent's callback.
void AddBenchTable1Commands(CLI::App& app, std::vector<std::pair<CLI::App*, Command>>* out);
// "config dump", "config check" (controllers/config_schema.h).
void AddConfigCommands(CLI::App& app, std::vector<std::pair<CLI::App*, Command>>* out);
// "egraph build" (planner/egraph/experience_graph.h).
void AddEgraphCommands(CLI::App& app, std::vector<std::pair<CLI::App*, Command>>* out);
// "tune" (sim/controller_tuner.h).
Command AddTuneCommand(CLI::App& app);

}  // namespace hmp::cli
