// hmp bench plan: phase 1 over many starts x goals (the paper's Table I protocol), one JSON line
// per query as it finishes, a summary at the end, progress on stderr. --resume keeps the records
// already in --output (a killed batch) and plans only the missing queries.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <mutex>
#include <numeric>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "sim/summary_stats.h"
#include "planner/adaptive/adaptive_planner.h"
#include "sim/mujoco_model.h"
#include "sim/plan_query.h"
#include "sim/plan_starts.h"
#include "tools/hmp/cli_common.h"
#include "tools/hmp/commands.h"
#include "tools/hmp/jsonl_output.h"
#include "tools/hmp/plan_output.h"

namespace hmp::cli {
namespace {

struct BenchArgs {
  std::string world = "worlds/facility.xml";
  std::string starts = "worlds/facility_starts.yaml";
  std::string goals = "goal_mid,goal_top";
  int sample = 0;
  unsigned seed = 0;
  double time_limit = 80.0;
  double w1 = 5.0, w2 = 10.0;
  int jobs = 1;
  std::string output;
  bool json = false;
  bool resume = false;
  std::string source_dir = ".";
};

using Start = sim::PlanStart;

struct Job {
  Start start;
  std::string goal;
};

}  // namespace

Command AddBenchPlanCommand(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "Benchmarks (bench plan: phase-1 planning)");
  bench->require_subcommand(1);
  auto* cmd = bench->add_subcommand("plan", "Phase-1 planning over starts x goals (Table I)");
  auto a = std::make_shared<BenchArgs>();
  cmd->add_option("--world", a->world, "world MJCF")->capture_default_str();
  cmd->add_option("--starts", a->starts, "starts YAML (worlds/facility_starts.yaml format)")
      ->capture_default_str();
  cmd->add_option("--goals", a->goals, "comma-separated goal sites")->capture_default_str();
  cmd->add_option("--sample", a->sample, "plan only N starts drawn with --seed (0: all)")
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--seed", a->seed, "seed for --sample")->capture_default_str();
  cmd->add_option("--time-limit", a->time_limit, "per-query search limit (s)")
      ->check(FiniteRange(0.0, 1e6, "s"))
      ->capture_default_str();
  cmd->add_option("--w1", a->w1, "MR-MHA* w1")->check(FiniteRange(1.0, 1e6))->capture_default_str();
  cmd->add_option("--w2", a->w2, "MR-MHA* w2")->check(FiniteRange(1.0, 1e6))->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "worker threads, each with its own graph and search")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--output", a->output, "JSON Lines, one per query")->required();
  cmd->add_flag("--json", a->json, "print the summary as JSON");
  cmd->add_flag("--resume", a->resume,
                "keep the records already in --output (a killed batch) and plan only the rest");
  cmd->add_option("--source-dir", a->source_dir, "project root (models/)")->capture_default_str();
  return [a]() -> int {
    std::vector<Start> starts;
    try {
      starts = sim::LoadStartsFile(a->starts);
    } catch (const std::exception& e) {
      throw sim::InputError(std::string("--starts ") + e.what());
    }
    if (a->sample > 0 && a->sample < static_cast<int>(starts.size())) {
      std::mt19937 rng(a->seed);
      std::shuffle(starts.begin(), starts.end(), rng);
      starts.resize(a->sample);
      std::sort(starts.begin(), starts.end(), [](const Start& l, const Start& r) { return l.id < r.id; });
    }
    std::vector<std::string> goals;
    {
      std::stringstream in(a->goals);
      std::string g;
      while (std::getline(in, g, ',')) if (!g.empty()) goals.push_back(g);
    }
    sim::PlanningWorld world;
    try {
      world = sim::LoadPlanningWorld(a->world, a->source_dir);
    } catch (const std::exception& e) {
      throw sim::InputError(std::string("world ") + a->world + ": " + e.what());
    }
    for (const auto& g : goals) {
      if (!world.world.goals.count(g)) throw sim::InputError("unknown goal '" + g + "' in " + a->world);
    }
    // Every start inside the world (its bounds grown by 1 m, as the planner's own query check),
    // before any query runs: a bad file is bad input (exit 2), not a column of invalid_start.
    {
      const Eigen::AlignedBox3d bounds = world.world.Bounds();
      for (const Start& s : starts) {
        const std::string where = "--starts " + a->starts + ": start id " + std::to_string(s.id);
        try {
          CheckRange(s.x, bounds.min().x() - 1.0, bounds.max().x() + 1.0, where + " x", "m");
          CheckRange(s.y, bounds.min().y() - 1.0, bounds.max().y() + 1.0, where + " y", "m");
          CheckRange(s.yaw, -1e3, 1e3, where + " yaw", "rad");
        } catch (const NumberRangeError& e) {
          throw sim::InputError(std::string(e.what()) + " (inside the world " + a->world + ")");
        }
      }
    }
    const auto setup_start = std::chrono::steady_clock::now();
    const planner::AdaptivePlanner planner(world.world, world.robot.get());
    nlohmann::json grid_seconds = nlohmann::json::object();
    for (const auto& g : goals) {
      planner::GoalRegion region;
      region.position = world.world.goals.at(g);
      double s = 0.0;
      planner.GoalGrids(region, &s);
      grid_seconds[g] = s;
    }
    const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - setup_start).count();

    std::vector<Job> all_jobs;
    for (const auto& g : goals) for (const auto& s : starts) all_jobs.push_back({s, g});
    std::map<std::string, std::vector<nlohmann::json>> records;
    std::vector<Job> jobs;  // the queries still to plan
    {
      std::set<std::pair<std::string, int>> wanted, resumed;
      for (const Job& j : all_jobs) wanted.insert({j.goal, j.start.id});
      if (a->resume) {
        for (nlohmann::json& r : ReadResumableJsonl(a->output, "--output")) {
          const bool keyed = r.contains("goal") && r["goal"].is_string() && r.contains("start") &&
                             r["start"].is_object() && r["start"].contains("id") &&
                             r["start"]["id"].is_number_integer();
          if (!keyed) {
            throw sim::InputError("--output " + a->output +
                                  ": a record without \"goal\" and \"start\".\"id\": " +
                                  r.dump().substr(0, 200));
          }
          const std::pair<std::string, int> key{r["goal"].get<std::string>(),
                                                r["start"]["id"].get<int>()};
          if (!wanted.count(key)) {
            throw sim::InputError("--output " + a->output + ": the record for start " +
                                  std::to_string(key.second) + " goal " + key.first +
                                  " is not a query of this batch (same --starts, --goals, "
                                  "--sample and --seed?)");
          }
          if (!resumed.insert(key).second) {
            throw sim::InputError("--output " + a->output + ": start " +
                                  std::to_string(key.second) + " goal " + key.first +
                                  " is recorded twice");
          }
          records[key.first].push_back(std::move(r));
        }
        std::fprintf(stderr, "resuming: %zu of %zu queries already in %s\n", resumed.size(),
                     all_jobs.size(), a->output.c_str());
      }
      for (const Job& j : all_jobs) {
        if (!resumed.count({j.goal, j.start.id})) jobs.push_back(j);
      }
    }
    JsonlWriter out(a->output, a->resume, "--output");
    std::mutex mutex;
    std::atomic<size_t> next{0};
    size_t done = 0;
    const auto t0 = std::chrono::steady_clock::now();
    auto worker = [&]() {
      for (;;) {
        const size_t i = next.fetch_add(1);
        if (i >= jobs.size()) return;
        const Job& job = jobs[i];
        planner::PlanQuery q;
        q.x = job.start.x;
        q.y = job.start.y;
        q.yaw = job.start.yaw;
        q.goal_name = job.goal;
        planner::PlannerOptions o;
        o.time_limit = a->time_limit;
        o.w1 = a->w1;
        o.w2 = a->w2;
        const planner::PlanResult r = planner.Plan(q, o);
        nlohmann::json j = PlanResultJson(r);
        j["start"] = {{"id", job.start.id}, {"cell", job.start.cell}, {"x", job.start.x},
                      {"y", job.start.y},   {"yaw", job.start.yaw},
                      {"crawl_zone", job.start.crawl_zone.empty() ? nlohmann::json(nullptr)
                                                                 : nlohmann::json(job.start.crawl_zone)}};
        j["goal"] = job.goal;
        std::lock_guard<std::mutex> lock(mutex);
        out.Append(j);
        records[job.goal].push_back(j);
        ++done;
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double rate = done / std::max(el, 1e-9);
        std::fprintf(stderr, "\r[%zu/%zu] %.1f queries/s, ETA %.0f s   ", done, jobs.size(), rate,
                     (jobs.size() - done) / std::max(rate, 1e-9));
        std::fflush(stderr);
      }
    };
    std::vector<std::thread> threads;
    for (int t = 0; t < a->jobs; ++t) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    std::fprintf(stderr, "\n");
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    char date[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    nlohmann::json summary = {{"world", a->world}, {"starts", a->starts}, {"queries", all_jobs.size()},
                              {"resumed", all_jobs.size() - jobs.size()},
                              {"time_limit", a->time_limit}, {"w1", a->w1}, {"w2", a->w2},
                              {"jobs", a->jobs}, {"wall_time", wall}, {"setup_time", setup},
                              {"heuristic_grid_seconds", grid_seconds}, {"date", date},
                              {"hardware_concurrency", std::thread::hardware_concurrency()}};
    nlohmann::json per_goal = nlohmann::json::object();
    bool all_ok = true;
    for (const auto& g : goals) {
      const auto& rs = records[g];
      std::vector<double> times, ok_times, expansions, cpu;
      std::map<std::string, int> statuses;
      nlohmann::json failures = nlohmann::json::array();
      for (const auto& r : rs) {
        times.push_back(r["planning_time"].get<double>());
        cpu.push_back(r["cpu_time"].get<double>());
        expansions.push_back(r["expansions"].get<double>());
        statuses[r["status"].get<std::string>()]++;
        if (r["status"] == "success") {
          ok_times.push_back(r["planning_time"].get<double>());
        } else {
          failures.push_back({{"start", r["start"]["id"]}, {"status", r["status"]}});
        }
      }
      all_ok = all_ok && failures.empty();
      per_goal[g] = {{"queries", rs.size()},
                     {"success", ok_times.size()},
                     {"success_rate", rs.empty() ? 0.0 : double(ok_times.size()) / rs.size()},
                     {"statuses", statuses},
                     {"planning_time_all", sim::SummaryStats(times)},
                     {"planning_time_success", sim::SummaryStats(ok_times)},
                     {"cpu_time_all", sim::SummaryStats(cpu)},
                     {"expansions", sim::SummaryStats(expansions)},
                     {"failures", failures}};
    }
    summary["per_goal"] = per_goal;
    if (a->json) {
      std::cout << summary.dump(2) << "\n";
    } else {
      std::printf("%-10s %8s %9s %9s %9s %9s %11s %9s %9s\n", "goal", "queries", "success%",
                  "median_s", "p95_s", "mean_s", "mean_exp", "cpu_med", "cpu_p95");
      for (const auto& g : goals) {
        const auto& s = per_goal[g];
        const auto& t = s["planning_time_all"];
        const auto& cpu_stats = s["cpu_time_all"];
        std::printf("%-10s %8d %9.1f %9.3f %9.3f %9.3f %11.0f %9.3f %9.3f\n", g.c_str(),
                    s["queries"].get<int>(), 100.0 * s["success_rate"].get<double>(),
                    t.value("median", NAN), t.value("p95", NAN), t.value("mean", NAN),
                    s["expansions"].value("mean", NAN), cpu_stats.value("median", NAN),
                    cpu_stats.value("p95", NAN));
      }
      std::printf("wall %.1f s, setup %.2f s, %d jobs, output %s\n", wall, setup, a->jobs,
                  a->output.c_str());
    }
    return all_ok ? 0 : 1;
  };
}

}  // namespace hmp::cli
