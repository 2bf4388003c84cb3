// hmp bench table1: the paper's Table I in physics (sim/table1_bench.h): plan (both phases) and
// execute every start x goal, one JSON line per run as it finishes, resumable, shardable.
// hmp bench merge: checks that shard files are one batch's disjoint and complete parts and joins
// them.

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "sim/mujoco_model.h"
#include "sim/table1_bench.h"
#include "tools/hmp/commands.h"
#include "tools/hmp/tracking_args.h"
#include "tools/hmp/jsonl_output.h"

namespace hmp::cli {
namespace {

struct Table1Args {
  std::string world = "worlds/facility.xml";
  std::string starts = "worlds/facility_starts.yaml";
  std::string goals = "goal_mid,goal_top";
  double time_limit = 80.0, track_time_limit = 180.0;
  std::int64_t max_expansions = 0;
  std::int64_t seed = 1;
  int sample = 0;
  unsigned sample_seed = 0;
  int jobs = 1;
  std::string shard = "1/1";
  std::string output;
  bool resume = false, json = false, no_execute = false;
  int videos = -1;
  std::string video_dir;
  std::string source_dir = ".";
  TrackingArgs tracking;
};

std::string Now() {
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return date;
}

void PrintSummary(const nlohmann::json& summary) {
  std::printf("%-10s %7s %7s %7s %7s %8s %10s %10s %10s\n", "goal", "runs", "plan%", "track%",
              "exec%", "overall%", "plan_s", "track_s", "total_s");
  for (const auto& [goal, s] : summary["per_goal"].items()) {
    std::printf("%-10s %7d %7.1f %7.1f %7.1f %8.1f %10.3f %10.3f %10.3f\n", goal.c_str(),
                s["queries"].get<int>(), 100 * s["plan_rate"].get<double>(),
                100 * s["track_rate"].get<double>(), 100 * s["execution_rate"].get<double>(),
                100 * s["overall_rate"].get<double>(), s["planning_time"].value("mean", NAN),
                s["track_time"].value("mean", NAN),
                s["total_planning_time_success"].value("mean", NAN));
    for (const auto& [cause, n] : s["failures"].items()) {
      std::printf("    %4d  %s\n", n.get<int>(), cause.c_str());
    }
  }
}

}  // namespace

void AddBenchTable1Commands(CLI::App& app, std::vector<std::pair<CLI::App*, Command>>* out) {
  CLI::App* bench = app.get_subcommand("bench");
  auto* cmd = bench->add_subcommand(
      "table1", "Table I in physics: plan (both phases) and execute every start x goal");
  auto a = std::make_shared<Table1Args>();
  cmd->add_option("--world", a->world, "world MJCF")->capture_default_str();
  cmd->add_option("--starts", a->starts, "starts YAML (worlds/facility_starts.yaml format)")
      ->capture_default_str();
  cmd->add_option("--goals", a->goals, "comma-separated goal sites")->capture_default_str();
  cmd->add_option("--sample", a->sample, "only N starts, drawn with --sample-seed (0: all)")
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--sample-seed", a->sample_seed, "seed for --sample")->capture_default_str();
  cmd->add_option("--time-limit", a->time_limit, "phase-1 limit per query (s)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--track-time-limit", a->track_time_limit, "tracking limit per query (s)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--max-expansions", a->max_expansions,
                  "phase-1 expansion budget per query (deterministic; 0: none)")
      ->check(CLI::Range(static_cast<std::int64_t>(0), static_cast<std::int64_t>(1) << 50));
  cmd->add_option("--seed", a->seed, "query k executes with seed SEED + k")
      ->check(CLI::Range(static_cast<std::int64_t>(0), static_cast<std::int64_t>(1) << 50))
      ->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "worker threads (one query each)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--shard", a->shard, "run only the I-th of N disjoint parts (I/N, 1-based)")
      ->capture_default_str();
  cmd->add_option("--output", a->output, "JSON Lines, one record per run")->required();
  cmd->add_flag("--resume", a->resume,
                "keep the records already in --output (a killed batch) and run only the rest");
  cmd->add_flag("--no-execute", a->no_execute, "plan and track only");
  AddTrackingOptions(cmd, &a->tracking);
  cmd->add_option("--videos", a->videos,
                  "afterwards, record the K slowest executed runs and every failed execution "
                  "(following camera) into --video-dir")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--video-dir", a->video_dir,
                  "videos and the tracked paths they replay (default: OUTPUT.d/)");
  cmd->add_flag("--json", a->json, "print the summary as JSON");
  cmd->add_option("--source-dir", a->source_dir, "project root (models/)")->capture_default_str();
  out->emplace_back(cmd, [a]() -> int {
    sim::Table1Options o;
    o.world = a->world;
    o.starts_file = a->starts;
    o.goals.clear();
    {
      std::stringstream in(a->goals);
      std::string g;
      while (std::getline(in, g, ',')) {
        if (!g.empty()) o.goals.push_back(g);
      }
    }
    o.sample = a->sample;
    o.sample_seed = a->sample_seed;
    o.time_limit = a->time_limit;
    o.track_time_limit = a->track_time_limit;
    if (a->max_expansions > 0) o.max_expansions = a->max_expansions;
    o.execute = !a->no_execute;
    ApplyTrackingArgs(a->tracking, &o.tracking);
    o.tracking_key = TrackingArgsJson(a->tracking);
    o.seed_base = static_cast<std::uint64_t>(a->seed);
    o.jobs = a->jobs;
    o.shard = sim::Shard::Parse(a->shard);
    o.source_dir = a->source_dir;
    const std::string video_dir = a->video_dir.empty() ? a->output + ".d" : a->video_dir;
    if (a->videos >= 0) o.paths_dir = (std::filesystem::path(video_dir) / "paths").string();
    if (a->resume) {
      o.done = ReadResumableJsonl(a->output, "--output");
      std::fprintf(stderr, "resuming: %zu runs already in %s\n", o.done.size(), a->output.c_str());
    }
    // Opened at the first record (or at the end): bad input found by RunTable1 before any run
    // leaves --output as it was.
    std::unique_ptr<JsonlWriter> writer;
    auto open_writer = [&]() {
      if (!writer) writer = std::make_unique<JsonlWriter>(a->output, a->resume, "--output");
    };
    o.on_record = [&](const nlohmann::json& r) {
      open_writer();
      writer->Append(r);
    };
    const auto t0 = std::chrono::steady_clock::now();
    o.progress = [t0](int done, int total) {
      const double el =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double rate = done / std::max(el, 1e-9);
      std::fprintf(stderr, "\r[%d/%d] %.3f runs/s, %.0f s elapsed, ETA %.0f s   ", done, total,
                   rate, el, (total - done) / std::max(rate, 1e-9));
      std::fflush(stderr);
    };
    const std::vector<nlohmann::json> records = sim::RunTable1(o);
    open_writer();
    std::fprintf(stderr, "\n");
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nlohmann::json summary = sim::Table1Summary(records);
    summary["shard"] = o.shard.ToString();
    summary["wall_time"] = wall;
    summary["jobs"] = a->jobs;
    summary["date"] = Now();
    summary["output"] = a->output;
    summary["hardware_concurrency"] = std::thread::hardware_concurrency();
    if (a->videos >= 0) {
      nlohmann::json videos = nlohmann::json::array();
      for (const auto& r : sim::PickTable1Videos(records, a->videos)) {
        const std::string file =
            (std::filesystem::path(video_dir) /
             (r["goal"].get<std::string>() + "_" + std::to_string(r["start"]["id"].get<int>()) +
              ".mp4"))
                .string();
        std::fprintf(stderr, "recording %s\n", file.c_str());
        videos.push_back(sim::RecordTable1Video(r, a->world, a->source_dir, file));
      }
      summary["videos"] = videos;
    }
    if (a->json) {
      std::cout << summary.dump(2) << "\n";
    } else {
      PrintSummary(summary);
      std::printf("wall %.1f s, %d jobs, shard %s, output %s\n", wall, a->jobs,
                  o.shard.ToString().c_str(), a->output.c_str());
    }
    bool all_ok = true;
    for (const auto& r : records) all_ok = all_ok && r["success"].get<bool>();
    return all_ok ? 0 : 1;
  });

  auto* merge = bench->add_subcommand(
      "merge", "Checks that table1 shard files are disjoint and complete, and joins them");
  auto files = std::make_shared<std::vector<std::string>>();
  auto merged = std::make_shared<std::string>();
  merge->add_option("FILES", *files, "shard JSON Lines files")->required();
  merge->add_option("--out", *merged, "merged JSON Lines (ordered by query index)")->required();
  out->emplace_back(merge, [files, merged]() -> int {
    std::vector<std::pair<std::string, std::vector<nlohmann::json>>> inputs;
    for (const auto& f : *files) {
      if (!std::filesystem::exists(f)) throw sim::InputError(f + ": no such file");
      std::ifstream probe(f, std::ios::binary | std::ios::ate);
      const auto size = probe.tellg();
      if (size > 0) {
        probe.seekg(-1, std::ios::end);
        char last = 0;
        probe.get(last);
        if (last != '\n') {
          throw sim::InputError(f + ": its last line is unfinished (a shard still running or "
                                "killed? resume it with --resume)");
        }
      }
      inputs.emplace_back(f, ReadResumableJsonl(f, "FILES"));
    }
    const std::vector<nlohmann::json> records = sim::MergeTable1Shards(inputs);
    if (std::filesystem::exists(*merged)) std::filesystem::remove(*merged);
    JsonlWriter writer(*merged, false, "--out");
    for (const auto& r : records) writer.Append(r);
    nlohmann::json summary = sim::Table1Summary(records);
    std::fprintf(stderr, "merged %zu records from %zu files into %s\n", records.size(),
                 files->size(), merged->c_str());
    PrintSummary(summary);
    return 0;
  });
}

}  // namespace hmp::cli
