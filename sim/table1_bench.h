#pragma once
// The paper's Table I in physics (`hmp bench table1`): every start of a starts file x every goal,
// planned with both phases (80 s phase 1, 180 s tracking, as the paper) and, when tracked,
// executed closed-loop in MuJoCo with a seed per run. One JSON record per run, handed out as soon
// as the run finishes (the CLI appends it to a JSON Lines file, so a killed batch resumes).
//
// A batch is the ordered list of queries goal-major (goals in the given order, starts in file
// order); query k has seed `seed_base + k`, whatever the shard. `--shard I/N` runs the queries
// with k % N == I - 1, so N shards are disjoint and together complete; every record carries the
// batch's key (world, starts, goals, budgets, seed base, number of queries), its index and its
// shard, which is what MergeTable1Shards checks.

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "planner/adaptive/tracking.h"
#include "sim/plan_starts.h"

namespace hmp::sim {

struct Table1Query {
  int index = 0;  // position in the whole batch (not the shard)
  PlanStart start;
  std::string goal;
  std::uint64_t seed = 0;  // execution seed: seed_base + index
};

// The I-th of N disjoint parts (1-based), "I/N".
struct Shard {
  int index = 1, count = 1;
  // Throws InputError for anything but "I/N" with 1 <= I <= N.
  static Shard Parse(const std::string& text);
  std::string ToString() const;
  bool Contains(int query_index) const { return query_index % count == index - 1; }
};

// Goal-major: for each goal, every start in order.
std::vector<Table1Query> Table1Queries(const std::vector<PlanStart>& starts,
                                       const std::vector<std::string>& goals,
                                       std::uint64_t seed_base);

struct Table1Options {
  std::string world = "worlds/facility.xml";
  std::string starts_file = "worlds/facility_starts.yaml";
  std::vector<std::string> goals = {"goal_mid", "goal_top"};
  int sample = 0;                    // > 0: only this many starts, drawn with sample_seed
  unsigned sample_seed = 0;          // (as `hmp bench plan --sample --seed`)
  double time_limit = 80.0;          // s, phase 1 (wall clock, per query)
  double track_time_limit = 180.0;   // s, phase 2
  std::optional<std::int64_t> max_expansions;  // deterministic phase-1 budget (tests)
  bool execute = true;               // false: plan and track only
  // Tracking's options (the time limit is track_time_limit's), and how the batch key states them
  // (the CLI's flags: the E-graph by its file name).
  planner::TrackingOptions tracking;
  nlohmann::json tracking_key = nlohmann::json::object();
  std::uint64_t seed_base = 1;
  int jobs = 1;
  Shard shard;
  std::string source_dir = ".";
  // If set, every tracked path is saved as <paths_dir>/<goal>_<start id>.json (the videos are
  // recorded from these, and a reviewer can execute any run again from them).
  std::string paths_dir;
  // Records already done (a resumed batch): checked against this batch and shard, not run again.
  std::vector<nlohmann::json> done;
  // Called with each new record as soon as its run finishes (serialised, completion order).
  std::function<void(const nlohmann::json&)> on_record;
  // Called after each new record: (new runs done, new runs to do).
  std::function<void(int, int)> progress;
};

// The batch's identity, stored in every record ("batch").
nlohmann::json Table1BatchKey(const Table1Options& options, int num_queries);

// Runs the shard's queries not in `done`; returns all the shard's records (done + new), ordered
// by index. Throws InputError for a world, starts file or goal that cannot be used, or a `done`
// record of another batch, outside the shard, or recorded twice.
std::vector<nlohmann::json> RunTable1(const Table1Options& options);

// Per-goal summary of records (any subset of a batch): counts and rates of plan, track,
// execution and overall success, time statistics, failures by cause.
nlohmann::json Table1Summary(const std::vector<nlohmann::json>& records);

// Checks that the files' records (name, records) are one batch's disjoint and complete shards:
// same batch key, every index 0..queries-1 exactly once, each record inside the shard it names.
// Returns the records ordered by index. Throws InputError naming the file and the problem.
std::vector<nlohmann::json> MergeTable1Shards(
    const std::vector<std::pair<std::string, std::vector<nlohmann::json>>>& files);

// The runs worth watching: every executed run that failed (but not a path refused before
// anything moved), and the `slowest` executed runs with the largest total wall time (plan +
// track + execute) among the successful ones.
std::vector<nlohmann::json> PickTable1Videos(const std::vector<nlohmann::json>& records,
                                             int slowest);

// Executes a picked run again from its saved path (record "path_file") with the same seed, to
// `video` (following camera). Returns {"index","goal","start","video","trajectory_hash_equal"}:
// the run is deterministic, so the video shows exactly the recorded run.
nlohmann::json RecordTable1Video(const nlohmann::json& record, const std::string& world,
                                 const std::string& source_dir, const std::string& video);

}  // namespace hmp::sim
