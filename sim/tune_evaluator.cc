#include "sim/tune_evaluator.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "planner/path/path_json.h"
#include "sim/execute_run.h"
#include "sim/mujoco_model.h"

namespace hmp::sim {
namespace {

// What the tuner keeps of a run: enough to score it and to find it again (seed, hash).
nlohmann::json RunSummary(const std::string& fixture, std::uint64_t seed, const ExecuteResult& r) {
  return {{"fixture", fixture},
          {"seed", seed},
          {"success", r.success},
          {"reason", r.reason},
          {"sim_time", r.sim_time},
          {"peak_joint_torque", r.peak_joint_torque},
          {"error_to_last_waypoint", r.error_to_last_waypoint},
          {"wall_time", r.wall_time},
          {"trajectory_hash", r.trajectory_hash}};
}

}  // namespace

TuneEvaluator::TuneEvaluator(EvaluatorOptions options) : options_(std::move(options)) {
  namespace fs = std::filesystem;
  for (const std::string& file : options_.fixtures) {
    planner::HybridPath path;
    try {
      path = planner::LoadPathFile(file);
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
    if (path.metadata.world_file.empty()) {
      throw InputError(file + ": metadata.world_file is empty: tuning needs the fixture's world");
    }
    paths_.push_back(std::move(path));
    names_.push_back(fs::path(file).stem().string());
  }
  if (options_.scratch_dir.empty()) {
    // One folder per process: concurrent tunes (parallel tests) never share a file.
    options_.scratch_dir =
        (fs::temp_directory_path() / ("hmp_tune_" + std::to_string(::getpid()))).string();
  }
  fs::create_directories(options_.scratch_dir);
}

TuneEvaluator::~TuneEvaluator() {
  std::error_code ignored;  // a folder someone else put files in stays
  std::filesystem::remove(options_.scratch_dir, ignored);
}

std::vector<nlohmann::json> TuneEvaluator::Run(const controllers::ControllerConfigSet& configs,
                                               const std::vector<std::uint64_t>& seeds,
                                               const std::string& label) const {
  namespace fs = std::filesystem;
  const std::string config_file = (fs::path(options_.scratch_dir) / (label + ".yaml")).string();
  {
    std::ofstream out(config_file);
    out << controllers::DumpConfigYaml(configs, /*with_schema=*/false);
    if (!out) throw InputError("cannot write the evaluation's config file " + config_file);
  }
  ExecuteOptions base;
  base.source_dir = options_.source_dir;
  base.controller_config = config_file;
  base.latch = options_.latch;
  base.perturb = options_.perturb;
  base.estimator = options_.estimator;
  const size_t n = paths_.size() * seeds.size();
  std::vector<nlohmann::json> runs(n);
  std::atomic<size_t> next{0};
  int done = 0;
  std::mutex mutex;
  auto worker = [&]() {
    for (size_t i = next.fetch_add(1); i < n; i = next.fetch_add(1)) {
      const size_t f = i / seeds.size();
      const std::uint64_t seed = seeds[i % seeds.size()];
      const ExecuteResult result = RunBatchExecute(
          base, (fs::path(options_.source_dir) / paths_[f].metadata.world_file).string(),
          paths_[f], seed);
      runs[i] = RunSummary(names_[f], seed, result);  // each worker writes its own slots
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (options_.on_run) options_.on_run(label, done, static_cast<int>(n));
    }
  };
  std::vector<std::thread> threads;
  const int workers = std::max(1, std::min<int>(options_.jobs, static_cast<int>(n)));
  for (int t = 0; t < workers; ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  fs::remove(config_file);
  return runs;
}

}  // namespace hmp::sim
