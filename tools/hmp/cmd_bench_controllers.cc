// `hmp bench-controllers`: every fixture in tests/data/paths over N seeds (sim/execute_run.h).
// --output: one JSON line per run as it finishes (fixture, seed, the run's result with its
// trajectory_hash); --resume: keep that file's records and run only the missing runs.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "sim/execute_run.h"
#include "sim/mujoco_model.h"
#include "tools/hmp/cli_common.h"
#include "tools/hmp/commands.h"
#include "tools/hmp/jsonl_output.h"

namespace hmp::cli {

Command AddBenchControllersCommand(CLI::App& app) {
  struct Args {
    int seeds = 20, jobs = 2;
    bool json = false, resume = false;
    std::string fixtures_dir = "tests/data/paths", source_dir = ".", controller_config, output;
    std::vector<std::string> only;
    std::string latch = "hook";
    RunConditionArgs conditions;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "bench-controllers",
      "Execute every path fixture over N perturbed seeds (pose, friction, gains); success rates");
  cmd->add_option("--seeds", a->seeds, "seeds per fixture (1..N)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--jobs", a->jobs, "worker threads, one Simulation each")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--json", a->json, "print JSON instead of the table");
  cmd->add_option("--fixtures-dir", a->fixtures_dir, "folder of *.json path fixtures")
      ->capture_default_str();
  cmd->add_option("--only", a->only, "fixture names to run (default: all)");
  cmd->add_option("--source-dir", a->source_dir, "project root (models/, worlds/)")
      ->capture_default_str();
  cmd->add_option("--controller-config", a->controller_config, "YAML overrides");
  cmd->add_option("--output", a->output,
                  "JSON Lines, one record per run (fixture, seed, result, trajectory_hash), "
                  "written as each run finishes");
  cmd->add_option("--latch", a->latch,
                  "hook: the hook latch (sim/hook_latch.h); pin: the former two-way pin, declared "
                  "in every record (the ladder controller does not climb on hooks yet)")
      ->check(CLI::IsMember({"hook", "pin"}))
      ->capture_default_str();
  AddRunConditionOptions(cmd, &a->conditions);
  cmd->add_flag("--resume", a->resume,
                "keep the records already in --output (a killed batch) and run only the rest");
  return [a]() {
    namespace fs = std::filesystem;
    sim::BenchOptions options;
    options.seeds = a->seeds;
    options.jobs = a->jobs;
    options.source_dir = a->source_dir;
    options.controller_config = a->controller_config;
    options.latch.hook_shape = a->latch == "hook";
    options.perturb = sim::ParsePerturbClasses(a->conditions.perturb);
    options.estimator = EstimatorFromArgs(a->conditions);
    if (!fs::is_directory(a->fixtures_dir)) {
      throw sim::InputError("fixtures folder " + a->fixtures_dir + " does not exist");
    }
    for (const auto& entry : fs::directory_iterator(a->fixtures_dir)) {
      if (entry.path().extension() != ".json") continue;
      const std::string name = entry.path().stem().string();
      if (!a->only.empty() && std::find(a->only.begin(), a->only.end(), name) == a->only.end()) {
        continue;
      }
      options.fixtures.push_back(entry.path().string());
    }
    std::sort(options.fixtures.begin(), options.fixtures.end());
    if (options.fixtures.empty()) {
      throw sim::InputError("no fixtures (*.json) in " + a->fixtures_dir);
    }
    if (a->resume && a->output.empty()) {
      throw sim::InputError("--resume needs --output (the JSON Lines file of the batch to resume)");
    }
    std::unique_ptr<JsonlWriter> writer;
    if (!a->output.empty()) {
      if (a->resume) {
        options.done = ReadResumableJsonl(a->output, "--output");
        std::fprintf(stderr, "[bench] resuming: %zu runs already in %s\n", options.done.size(),
                     a->output.c_str());
      }
      writer = std::make_unique<JsonlWriter>(a->output, a->resume, "--output");
      options.on_record = [&writer](const nlohmann::json& record) { writer->Append(record); };
    }
    const auto start = std::chrono::steady_clock::now();
    auto progress = [start](int done, int total, const std::string& name) {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double rate = done / std::max(1e-9, wall);
      std::fprintf(stderr, "[bench] %d/%d runs (%s), %.2f runs/s, ETA %.0f s\n", done, total,
                   name.c_str(), rate, (total - done) / std::max(1e-9, rate));
    };
    const auto results = sim::RunBenchControllers(options, progress);
    nlohmann::json doc = {
        {"seeds", a->seeds},
        {"jobs", a->jobs},
        {"latch_model", a->latch},
        {"perturb", options.perturb},
        {"estimator", options.estimator.ToJson()},
        {"fixtures", nlohmann::json::array()}};
    for (const auto& r : results) doc["fixtures"].push_back(r.ToJson());
    if (a->json) {
      std::cout << doc.dump(2) << "\n";
    } else {
      std::string classes;
      for (const auto& c : options.perturb) classes += (classes.empty() ? "" : ",") + c;
      std::printf("perturb: %s; estimator: %s\n", classes.empty() ? "none" : classes.c_str(),
                  sim::ToString(options.estimator.kind));
      std::printf("%-20s %-20s %5s %8s %8s %9s %9s  %s\n", "fixture", "world", "runs", "success",
                  "rt_factor", "sim_s", "err_m", "failures");
      for (const auto& r : results) {
        std::string failures;
        for (const auto& [why, n] : r.reasons) failures += why + ":" + std::to_string(n) + " ";
        std::printf("%-20s %-20s %5d %7.0f%% %8.1fx %9.1f %9.3f  %s\n", r.name.c_str(),
                    r.world.c_str(), r.runs, 100.0 * r.success_rate, r.realtime_factor, r.sim_time,
                    r.error_to_last_waypoint, failures.c_str());
      }
    }
    for (const auto& r : results) {
      if (r.successes != r.runs) return 1;
    }
    return 0;
  };
}

}  // namespace hmp::cli
