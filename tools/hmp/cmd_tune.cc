// `hmp tune`: controller parameters searched against perturbed executions in physics
// (sim/controller_tuner.h). --output: one JSON line per evaluation as it finishes; --resume
// replays that file and evaluates only the rest; --best: the best configuration as a config file
// that --controller-config (controllers/config_schema.h) reads.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "sim/controller_tuner.h"
#include "sim/disturbance.h"
#include "tools/hmp/cli_common.h"
#include "tools/hmp/commands.h"
#include "tools/hmp/jsonl_output.h"

namespace hmp::cli {
namespace {

struct TuneArgs {
  std::vector<std::string> fixtures, params, sweeps;
  std::string fixtures_dir = "tests/data/paths", source_dir = ".", controller_config;
  std::string optimizer = "bobyqa", output, best, weights = "time=1,torque=1,error=1";
  std::string latch = "hook";
  int seeds = 10, validation_seeds = 20, budget = 60, jobs = 2;
  std::uint64_t first_seed = 1001;
  bool resume = false;
  RunConditionArgs conditions;
};

std::string FixtureFile(const TuneArgs& a, const std::string& name) {
  const std::string file = (std::filesystem::path(a.fixtures_dir) / (name + ".json")).string();
  if (!std::filesystem::exists(file)) {
    throw sim::InputError("--fixtures " + name + ": no " + file + " (names of --fixtures-dir " +
                          a.fixtures_dir + ")");
  }
  return file;
}

void PrintProgress(const sim::TuneProgress& p) {
  std::fprintf(
      stderr, "[tune] %d/%d %s: objective %.4f (best %.4f at #%d), %.1f s/evaluation, ETA %.0f s\n",
      p.done, p.total, p.what.c_str(), p.objective, p.best, p.best_index, p.seconds_per_evaluation,
      p.eta);
}

// The validations are long (2 x fixtures x V runs): their runs are counted as they finish.
void PrintRun(const std::string& label, int done, int total) {
  if (label.rfind("validation", 0) != 0 || (done % 10 != 0 && done != total)) return;
  std::fprintf(stderr, "[tune] %s: %d/%d runs\n", label.c_str(), done, total);
}

// The validation side by side: per fixture, base vs best success and mean execution time.
void PrintValidation(const std::vector<nlohmann::json>& validation) {
  if (validation.size() != 2) return;
  const nlohmann::json& base = validation[0]["fixtures"];
  const nlohmann::json& best = validation[1]["fixtures"];
  std::printf("validation on seeds 1..%zu (not tuned on):\n", validation[0]["seeds"].size());
  std::printf("%-20s %14s %14s %12s %12s\n", "fixture", "base success", "best success",
              "base time s", "best time s");
  for (auto it = base.begin(); it != base.end(); ++it) {
    const nlohmann::json& b = it.value();
    const nlohmann::json& t = best[it.key()];
    std::printf("%-20s %8d/%-5d %8d/%-5d %12.1f %12.1f\n", it.key().c_str(),
                b["successes"].get<int>(), b["runs"].get<int>(), t["successes"].get<int>(),
                t["runs"].get<int>(), b["mean_sim_time"].get<double>(),
                t["mean_sim_time"].get<double>());
  }
}

}  // namespace

Command AddTuneCommand(CLI::App& app) {
  auto a = std::make_shared<TuneArgs>();
  auto* cmd = app.add_subcommand(
      "tune",
      "Search controller parameters against perturbed executions (NLopt bobyqa, cobyla, "
      "neldermead, or a grid; --sweep: one parameter at a time)");
  cmd->add_option("--fixtures", a->fixtures, "fixture names in --fixtures-dir, comma-separated")
      ->delimiter(',')
      ->required();
  cmd->add_option("--params", a->params,
                  "section.key:LO:HI, comma-separated: the parameters searched (hmp config dump)")
      ->delimiter(',');
  cmd->add_option("--sweep", a->sweeps,
                  "section.key:LO:HI:N: that parameter on N points, the others fixed (repeatable)");
  cmd->add_option("--optimizer", a->optimizer, "bobyqa, cobyla, neldermead or grid")
      ->check(CLI::IsMember({"bobyqa", "cobyla", "neldermead", "grid"}))
      ->capture_default_str();
  cmd->add_option("--budget", a->budget, "evaluations of the search")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--seeds", a->seeds, "tuning seeds per fixture, fixed for the whole run")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--first-seed", a->first_seed,
                  "first tuning seed (seeds first..first+N-1; keep them clear of 1..V)")
      ->check(CLI::Range(static_cast<std::uint64_t>(1), static_cast<std::uint64_t>(1) << 62))
      ->capture_default_str();
  cmd->add_option("--validation-seeds", a->validation_seeds,
                  "score base and best on seeds 1..V at the end (hmp bench-controllers' seeds); 0: "
                  "no validation")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--weights", a->weights,
                  "secondary terms after success (sim/tune_objective.h): time=W,torque=W,error=W")
      ->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "worker threads, one Simulation each")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--output", a->output, "JSON Lines, one record per evaluation as it finishes")
      ->required();
  cmd->add_flag("--resume", a->resume,
                "replay the records already in --output and evaluate only the rest");
  cmd->add_option("--best", a->best, "write the best configuration here (a controller config)");
  cmd->add_option("--controller-config", a->controller_config,
                  "base configuration: the start of the search and every value not tuned");
  cmd->add_option("--fixtures-dir", a->fixtures_dir, "folder of *.json path fixtures")
      ->capture_default_str();
  cmd->add_option("--source-dir", a->source_dir, "project root (models/, worlds/)")
      ->capture_default_str();
  cmd->add_option("--latch", a->latch, "hook or the declared pin (sim/hook_latch.h)")
      ->check(CLI::IsMember({"hook", "pin"}))
      ->capture_default_str();
  AddRunConditionOptions(cmd, &a->conditions);
  return [a]() {
    sim::TuneOptions o;
    for (const std::string& name : a->fixtures) o.fixtures.push_back(FixtureFile(*a, name));
    for (const std::string& p : a->params) o.params.push_back(sim::ParseTuneParam(p));
    for (const std::string& s : a->sweeps) o.sweeps.push_back(sim::ParseSweep(s));
    o.optimizer = sim::ParseOptimizer(a->optimizer);
    o.budget = a->budget;
    o.seeds = a->seeds;
    o.first_seed = a->first_seed;
    if (a->validation_seeds > 0 &&
        a->first_seed <= static_cast<std::uint64_t>(a->validation_seeds)) {
      throw sim::InputError("--first-seed " + std::to_string(a->first_seed) +
                            " overlaps the validation seeds 1.." +
                            std::to_string(a->validation_seeds) + ": tune and validate apart");
    }
    o.validation_seeds = a->validation_seeds;
    o.weights = sim::ParseWeights(a->weights);
    o.base_config = a->controller_config;
    o.jobs = a->jobs;
    o.source_dir = a->source_dir;
    o.perturb = sim::ParsePerturbClasses(a->conditions.perturb);
    o.estimator = EstimatorFromArgs(a->conditions);
    o.latch.hook_shape = a->latch == "hook";
    if (a->resume) o.done = ReadResumableJsonl(a->output, "--output");
    JsonlWriter writer(a->output, a->resume, "--output");
    o.on_record = [&writer](const nlohmann::json& record) { writer.Append(record); };
    o.on_progress = PrintProgress;
    o.on_run = PrintRun;
    const sim::TuneResult result = sim::RunTune(o);
    if (!a->best.empty()) {
      std::ofstream out(a->best);
      out << "# hmp tune: best of " << result.evaluations << " evaluations (record "
          << result.best.value("index", -1) << " of " << a->output << ")\n"
          << controllers::DumpConfigYaml(result.best_configs);
      if (!out) throw sim::InputError("--best " + a->best + ": cannot write");
    }
    std::printf("best: evaluation %d of %d, objective %.4f, params %s\n",
                result.best.value("index", -1), result.evaluations,
                result.best.value("objective", 0.0), result.best["params"].dump().c_str());
    PrintValidation(result.validation);
    return 0;
  };
}

}  // namespace hmp::cli
