#include "sim/table1_bench.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <numeric>
#include <random>
#include <set>
#include <thread>

#include "planner/adaptive/adaptive_planner.h"
#include "planner/path/path_json.h"
#include "sim/execute_run.h"
#include "sim/mujoco_model.h"
#include "sim/plan_query.h"
#include "sim/summary_stats.h"

namespace hmp::sim {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

nlohmann::json StartJson(const PlanStart& s) {
  return {{"id", s.id},
          {"cell", s.cell},
          {"x", s.x},
          {"y", s.y},
          {"yaw", s.yaw},
          {"crawl_zone", s.crawl_zone.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.crawl_zone)}};
}

bool IsInt(const nlohmann::json& r, const char* key) {
  return r.contains(key) && r[key].is_number_integer();
}

// One query, both phases, then physics.
nlohmann::json RunQuery(const planner::AdaptivePlanner& planner, const Table1Options& o,
                        const nlohmann::json& batch, const Table1Query& q) {
  const auto t0 = Clock::now();
  planner::PlanQuery query;
  query.x = q.start.x;
  query.y = q.start.y;
  query.yaw = q.start.yaw;
  query.goal_name = q.goal;
  planner::PlannerOptions po;
  po.phase = planner::PlanPhase::kFull;
  po.time_limit = o.time_limit;
  po.max_expansions = o.max_expansions;
  po.tracking = o.tracking;
  po.tracking.time_limit = o.track_time_limit;
  const planner::PlanResult r = planner.Plan(query, po);

  nlohmann::json rec;
  rec["index"] = q.index;
  rec["shard"] = o.shard.ToString();
  rec["batch"] = batch;
  rec["start"] = StartJson(q.start);
  rec["goal"] = q.goal;
  rec["seed"] = q.seed;
  // Phase 1 succeeded whenever the result got as far as tracking.
  const bool planned = r.ok() || r.status == planner::PlanStatus::kTrackingFailed;
  rec["plan"] = {{"status", planned ? "success" : planner::ToString(r.status)},
                 {"message", planned ? "" : r.message},
                 {"time", r.planning_time},
                 {"cpu_time", r.cpu_time},
                 {"expansions", r.expansions},
                 {"cost", planned ? nlohmann::json(r.cost) : nlohmann::json(nullptr)}};
  if (r.tracking) {
    rec["tracking"] = planner::TrackingStatsJson(*r.tracking);
  } else {
    rec["tracking"] = nullptr;
  }
  rec["modes"] = r.ok() ? nlohmann::json(r.modes) : nlohmann::json::array();
  rec["planning_time"] = r.planning_time;
  rec["track_time"] = r.tracking ? r.tracking->time : 0.0;
  rec["iterations"] = r.iterations;
  rec["hd_regions"] = r.hd_regions.size();
  rec["total_planning_time"] = r.planning_time + (r.tracking ? r.tracking->time : 0.0);
  rec["execution"] = nullptr;
  rec["sim_time"] = 0.0;
  if (!planned) {
    rec["status"] = "plan_failed";
    rec["reason"] = planner::ToString(r.status);
  } else if (!r.ok()) {
    rec["status"] = "tracking_failed";
    rec["reason"] = r.tracking ? planner::ToString(r.tracking->status) : "tracking_failed";
  } else {
    planner::HybridPath path = r.path;
    path.metadata.world_file = o.world;
    if (!o.paths_dir.empty()) {
      const std::string file =
          (std::filesystem::path(o.paths_dir) / (q.goal + "_" + std::to_string(q.start.id) + ".json"))
              .string();
      planner::SavePathFile(file, path);
      rec["path_file"] = file;
    }
    if (!o.execute) {
      rec["status"] = "tracked";
      rec["reason"] = "not_executed";
    } else {
      ExecuteOptions eo;
      eo.world = o.world;
      eo.path = path;
      eo.seed = q.seed;
      eo.source_dir = o.source_dir;
      ExecuteResult ex;
      try {
        ex = RunExecute(eo);
      } catch (const std::exception& e) {  // a bad tracked path must not end the batch
        ex.reason = "error";
        ex.message = e.what();
      }
      nlohmann::json ej = ex.ToJson();
      ej.erase("sweep");  // bulky and per-run noise for this table; hmp execute reports it
      rec["execution"] = ej;
      rec["sim_time"] = ex.sim_time;
      rec["status"] = ex.success ? "success" : "execution_failed";
      rec["reason"] = ex.success ? "" : ex.reason;
    }
  }
  rec["success"] = rec["status"] == "success";
  rec["wall_time"] = Seconds(t0);
  return rec;
}

}  // namespace

Shard Shard::Parse(const std::string& text) {
  Shard s;
  const size_t slash = text.find('/');
  bool ok = slash != std::string::npos;
  if (ok) {
    try {
      size_t used_i = 0, used_n = 0;
      const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
      s.index = std::stoi(a, &used_i);
      s.count = std::stoi(b, &used_n);
      ok = used_i == a.size() && used_n == b.size() && s.count >= 1 && s.index >= 1 &&
           s.index <= s.count;
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok) {
    throw InputError("--shard '" + text + "': expected I/N with 1 <= I <= N (e.g. 1/4)");
  }
  return s;
}

std::string Shard::ToString() const { return std::to_string(index) + "/" + std::to_string(count); }

std::vector<Table1Query> Table1Queries(const std::vector<PlanStart>& starts,
                                       const std::vector<std::string>& goals,
                                       std::uint64_t seed_base) {
  std::vector<Table1Query> out;
  for (const auto& g : goals) {
    for (const auto& s : starts) {
      Table1Query q;
      q.index = static_cast<int>(out.size());
      q.start = s;
      q.goal = g;
      q.seed = seed_base + static_cast<std::uint64_t>(q.index);
      out.push_back(q);
    }
  }
  return out;
}

nlohmann::json Table1BatchKey(const Table1Options& o, int num_queries) {
  return {{"world", o.world},
          {"starts", o.starts_file},
          {"goals", o.goals},
          {"sample", o.sample},
          {"sample_seed", o.sample_seed},
          {"time_limit", o.time_limit},
          {"track_time_limit", o.track_time_limit},
          {"max_expansions",
           o.max_expansions ? nlohmann::json(*o.max_expansions) : nlohmann::json(nullptr)},
          {"execute", o.execute},
          {"tracking", o.tracking_key},
          {"seed_base", o.seed_base},
          {"queries", num_queries}};
}

std::vector<nlohmann::json> RunTable1(const Table1Options& o) {
  if (o.goals.empty()) throw InputError("--goals: no goal given");
  std::vector<PlanStart> starts;
  try {
    starts = LoadStartsFile(o.starts_file);
  } catch (const std::exception& e) {
    throw InputError(std::string("--starts ") + e.what());
  }
  if (o.sample > 0 && o.sample < static_cast<int>(starts.size())) {
    std::mt19937 rng(o.sample_seed);
    std::shuffle(starts.begin(), starts.end(), rng);
    starts.resize(o.sample);
    std::sort(starts.begin(), starts.end(),
              [](const PlanStart& l, const PlanStart& r) { return l.id < r.id; });
  }
  PlanningWorld world;
  try {
    world = LoadPlanningWorld(o.world, o.source_dir);
  } catch (const std::exception& e) {
    throw InputError(std::string("world ") + o.world + ": " + e.what());
  }
  for (const auto& g : o.goals) {
    if (!world.world.goals.count(g)) {
      std::string known;
      for (const auto& [name, pos] : world.world.goals) known += (known.empty() ? "" : ", ") + name;
      throw InputError("unknown goal '" + g + "' in " + o.world + " (it has: " + known + ")");
    }
  }
  if (!o.paths_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.paths_dir, ec);
    if (ec) throw InputError("cannot create " + o.paths_dir + ": " + ec.message());
  }
  const std::vector<Table1Query> all = Table1Queries(starts, o.goals, o.seed_base);
  const nlohmann::json batch = Table1BatchKey(o, static_cast<int>(all.size()));

  std::map<int, nlohmann::json> records;
  for (const nlohmann::json& r : o.done) {
    if (!IsInt(r, "index") || !r.contains("batch")) {
      throw InputError("--resume: a record without \"index\" and \"batch\" (not hmp bench table1's?): " +
                       r.dump().substr(0, 200));
    }
    const int k = r["index"].get<int>();
    if (r["batch"] != batch) {
      throw InputError("the record of query " + std::to_string(k) +
                       " is of another batch (world, starts, goals, budgets, --seed): " +
                       r["batch"].dump() + " vs this batch's " + batch.dump());
    }
    if (k < 0 || k >= static_cast<int>(all.size()) || !o.shard.Contains(k)) {
      throw InputError("--resume: the record of query " + std::to_string(k) + " is not in shard " +
                       o.shard.ToString());
    }
    if (!records.emplace(k, r).second) {
      throw InputError("--resume: query " + std::to_string(k) + " is recorded twice");
    }
  }
  std::vector<Table1Query> todo;
  for (const auto& q : all) {
    if (o.shard.Contains(q.index) && !records.count(q.index)) todo.push_back(q);
  }

  if (!todo.empty()) {
    const planner::AdaptivePlanner planner(world.world, world.robot.get());
    for (const auto& g : o.goals) {  // the shared grids, once, before the threads
      planner::GoalRegion region;
      region.position = world.world.goals.at(g);
      planner.GoalGrids(region);
    }
    std::mutex mutex;
    std::atomic<size_t> next{0};
    int finished = 0;
    std::exception_ptr error;
    auto worker = [&]() {
      for (;;) {
        const size_t i = next.fetch_add(1);
        if (i >= todo.size()) return;
        nlohmann::json rec;
        try {
          rec = RunQuery(planner, o, batch, todo[i]);
        } catch (...) {
          std::lock_guard<std::mutex> lock(mutex);
          if (!error) error = std::current_exception();
          next = todo.size();
          return;
        }
        std::lock_guard<std::mutex> lock(mutex);
        if (o.on_record) o.on_record(rec);
        records[todo[i].index] = rec;
        ++finished;
        if (o.progress) o.progress(finished, static_cast<int>(todo.size()));
      }
    };
    std::vector<std::thread> threads;
    for (int t = 0; t < std::max(1, o.jobs); ++t) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    if (error) std::rethrow_exception(error);
  }
  std::vector<nlohmann::json> out;
  for (auto& [k, r] : records) out.push_back(std::move(r));
  return out;
}

nlohmann::json Table1Summary(const std::vector<nlohmann::json>& records) {
  std::vector<std::string> goals;
  std::map<std::string, std::vector<const nlohmann::json*>> by_goal;
  for (const auto& r : records) {
    const std::string g = r.value("goal", "");
    if (!by_goal.count(g)) goals.push_back(g);
    by_goal[g].push_back(&r);
  }
  nlohmann::json per_goal = nlohmann::json::object();
  for (const auto& g : goals) {
    const auto& rs = by_goal[g];
    int planned = 0, tracked = 0, executed = 0, ok = 0;
    std::vector<double> plan_t, track_t, total_t, sim_t, wall_t;
    std::map<std::string, int> causes;
    for (const nlohmann::json* r : rs) {
      const std::string status = (*r)["status"];
      if ((*r)["plan"]["status"] == "success") {
        ++planned;
        plan_t.push_back((*r)["planning_time"].get<double>());
      }
      if ((*r)["tracking"].is_object()) track_t.push_back((*r)["track_time"].get<double>());
      if ((*r)["tracking"].is_object() && (*r)["tracking"]["status"] == "success") ++tracked;
      if ((*r)["execution"].is_object()) {
        ++executed;
        sim_t.push_back((*r)["sim_time"].get<double>());
      }
      if (status == "success") {
        ++ok;
        total_t.push_back((*r)["total_planning_time"].get<double>());
      } else {
        causes[status + ":" + (*r)["reason"].get<std::string>()]++;
      }
      wall_t.push_back((*r)["wall_time"].get<double>());
    }
    const double n = rs.size();
    auto rate = [](int a, double b) { return b > 0 ? a / b : 0.0; };
    per_goal[g] = {{"queries", rs.size()},
                   {"planned", planned},
                   {"tracked", tracked},
                   {"executed", executed},
                   {"success", ok},
                   {"plan_rate", rate(planned, n)},
                   {"track_rate", rate(tracked, planned)},  // of the planned, as the paper
                   {"execution_rate", rate(ok, executed)},  // of the executed
                   {"overall_rate", rate(ok, n)},
                   {"planning_time", SummaryStats(plan_t)},
                   {"track_time", SummaryStats(track_t)},
                   {"total_planning_time_success", SummaryStats(total_t)},
                   {"sim_time", SummaryStats(sim_t)},
                   {"wall_time", SummaryStats(wall_t)},
                   {"failures", causes}};
  }
  return {{"runs", records.size()}, {"per_goal", per_goal}};
}

std::vector<nlohmann::json> MergeTable1Shards(
    const std::vector<std::pair<std::string, std::vector<nlohmann::json>>>& files) {
  if (files.empty()) throw InputError("bench merge: no input file");
  nlohmann::json batch;
  std::string batch_file;
  std::map<int, std::string> seen;  // index -> file
  std::vector<nlohmann::json> out;
  for (const auto& [file, records] : files) {
    for (const auto& r : records) {
      if (!IsInt(r, "index") || !r.contains("batch") || !r.contains("shard") ||
          !r["shard"].is_string()) {
        throw InputError(file + ": a record without \"index\", \"shard\" and \"batch\" (not hmp "
                         "bench table1's?): " + r.dump().substr(0, 200));
      }
      const int k = r["index"].get<int>();
      if (batch.is_null()) {
        batch = r["batch"];
        batch_file = file;
        if (!batch.contains("queries") || !batch["queries"].is_number_integer()) {
          throw InputError(file + ": batch key without \"queries\": " + batch.dump());
        }
      } else if (r["batch"] != batch) {
        throw InputError(file + ": query " + std::to_string(k) + " is of another batch than " +
                         batch_file + "'s (" + r["batch"].dump() + " vs " + batch.dump() + ")");
      }
      const Shard shard = Shard::Parse(r["shard"].get<std::string>());
      if (!shard.Contains(k)) {
        throw InputError(file + ": query " + std::to_string(k) + " is not part of shard " +
                         shard.ToString() + " that it names");
      }
      const auto [it, inserted] = seen.emplace(k, file);
      if (!inserted) {
        throw InputError("shards overlap: query " + std::to_string(k) + " (start " +
                         r["start"].value("id", nlohmann::json(-1)).dump() + ", " +
                         r.value("goal", std::string("?")) + ") is in " + it->second + " and " +
                         file);
      }
      out.push_back(r);
    }
  }
  const int total = batch["queries"].get<int>();
  std::vector<int> missing;
  for (int k = 0; k < total; ++k) {
    if (!seen.count(k)) missing.push_back(k);
  }
  for (const auto& [k, f] : seen) {
    if (k < 0 || k >= total) {
      throw InputError(f + ": query index " + std::to_string(k) + " outside the batch's 0.." +
                       std::to_string(total - 1));
    }
  }
  if (!missing.empty()) {
    std::string list;
    for (size_t i = 0; i < missing.size() && i < 20; ++i) {
      list += (i ? "," : "") + std::to_string(missing[i]);
    }
    if (missing.size() > 20) list += ",...";
    throw InputError("incomplete: " + std::to_string(missing.size()) + " of " +
                     std::to_string(total) + " queries missing (indices " + list +
                     "); a shard not run or not finished? (resume it with --resume)");
  }
  std::sort(out.begin(), out.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a["index"].get<int>() < b["index"].get<int>();
  });
  return out;
}

std::vector<nlohmann::json> PickTable1Videos(const std::vector<nlohmann::json>& records,
                                             int slowest) {
  std::vector<nlohmann::json> picked, rest;
  for (const auto& r : records) {
    if (!r["execution"].is_object() || !r.contains("path_file")) continue;
    // A path refused before anything moved has nothing to watch.
    if (r["execution"].value("rejected", false)) continue;
    (r["success"].get<bool>() ? rest : picked).push_back(r);
  }
  std::stable_sort(rest.begin(), rest.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a["wall_time"].get<double>() > b["wall_time"].get<double>();
  });
  for (int i = 0; i < slowest && i < static_cast<int>(rest.size()); ++i) picked.push_back(rest[i]);
  return picked;
}

nlohmann::json RecordTable1Video(const nlohmann::json& record, const std::string& world,
                                 const std::string& source_dir, const std::string& video) {
  ExecuteOptions eo;
  eo.world = world;
  eo.path_file = record["path_file"].get<std::string>();
  eo.seed = record["seed"].get<std::uint64_t>();
  eo.source_dir = source_dir;
  RecorderOptions rec;
  rec.video_path = video;
  rec.camera = CameraSpec::Parse("follow");
  eo.recording = rec;
  const ExecuteResult ex = RunExecute(eo);
  return {{"index", record["index"]},
          {"goal", record["goal"]},
          {"start", record["start"]["id"]},
          {"video", video},
          {"success", ex.success},
          {"frames", ex.frames},
          {"trajectory_hash_equal",
           ex.trajectory_hash == record["execution"].value("trajectory_hash", std::string())}};
}

}  // namespace hmp::sim
