#include "sim/controller_tuner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "planner/path/number_check.h"
#include "sim/mujoco_model.h"
#include "sim/tune_evaluator.h"

namespace hmp::sim {
namespace {

using Params = std::vector<std::pair<std::string, double>>;

std::vector<std::string> SplitColons(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ':')) parts.push_back(part);
  return parts;
}

TuneParam ParamFromParts(const std::vector<std::string>& parts, const std::string& text,
                         const std::string& form) {
  TuneParam p;
  p.name = parts[0];
  const controllers::ParamInfo* info = controllers::FindParam(p.name);
  if (info == nullptr || !info->IsNumber()) {
    throw InputError("'" + text + "': " + p.name +
                     (info == nullptr ? " is not a controller parameter"
                                      : " is a switch, a count or a list, not a real number") +
                     " (`hmp config dump` lists them as section.key; form " + form + ")");
  }
  try {
    p.lo = ParseChecked(parts[1], info->lo, info->hi, p.name + " LO", info->unit);
    p.hi = ParseChecked(parts[2], info->lo, info->hi, p.name + " HI", info->unit);
  } catch (const NumberRangeError& e) {
    throw InputError("'" + text + "': " + e.what() + " (the parameter's range)");
  }
  if (!(p.lo < p.hi)) throw InputError("'" + text + "': LO must be below HI");
  return p;
}

nlohmann::json ParamsJson(const Params& params) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : params) j[name] = value;
  return j;
}

bool SameParams(const nlohmann::json& recorded, const Params& params) {
  if (!recorded.is_object() || recorded.size() != params.size()) return false;
  for (const auto& [name, value] : params) {
    if (!recorded.contains(name) || !recorded[name].is_number()) return false;
    const double r = recorded[name].get<double>();
    if (std::abs(r - value) > 1e-9 * std::max(1.0, std::abs(value))) return false;
  }
  return true;
}

std::vector<std::uint64_t> SeedRange(std::uint64_t first, int count) {
  std::vector<std::uint64_t> seeds;
  for (int i = 0; i < count; ++i) seeds.push_back(first + static_cast<std::uint64_t>(i));
  return seeds;
}

// One tuning run: the evaluator, the records (new and resumed), the best so far, the progress.
class TuneRun {
 public:
  explicit TuneRun(const TuneOptions& options)
      : options_(options),
        evaluator_(MakeEvaluatorOptions(options)),
        base_(LoadBase(options.base_config)),
        tuning_seeds_(SeedRange(options.first_seed, options.seeds)) {
    setup_ = MakeSetup();
    SortResumed();
    total_ = options.sweeps.empty() ? options.budget : 0;
    for (const SweepSpec& s : options.sweeps) total_ += s.points;
  }

  const controllers::ControllerConfigSet& base() const { return base_; }

  // The objective of `params` (the others as the base config): replayed from the next resumed
  // record, or evaluated in physics and recorded.
  double Evaluate(const Params& params, const std::string& sweep) {
    const int index = next_index_++;
    nlohmann::json record;
    bool resumed = false;
    if (index < static_cast<int>(resumed_.size())) {
      record = resumed_[index];
      CheckReplay(record, index, params, sweep);
      resumed = true;
      ++result_.resumed;
    } else {
      const auto t0 = Clock::now();
      const std::vector<nlohmann::json> runs =
          evaluator_.Run(ConfigsFor(params), tuning_seeds_, "eval_" + std::to_string(index));
      const TuneScore score = ScoreRuns(runs, options_.weights);
      record = {{"kind", "evaluation"},
                {"index", index},
                {"sweep", sweep.empty() ? nlohmann::json() : nlohmann::json(sweep)},
                {"params", ParamsJson(params)},
                {"objective", score.objective},
                {"score", score.ToJson()},
                {"runs", runs},
                {"wall_time", Seconds(Clock::now() - t0)},
                {"setup", setup_}};
      new_wall_ += record["wall_time"].get<double>();
      ++new_count_;
      if (options_.on_record) options_.on_record(record);
    }
    const double objective = record["objective"].get<double>();
    ++result_.evaluations;
    if (result_.best.is_null() || objective < result_.best["objective"].get<double>()) {
      result_.best = record;
      best_params_ = params;
    }
    Progress(objective, (resumed ? "resumed evaluation " : "evaluation ") + std::to_string(index));
    return objective;
  }

  // Scores the base and the best configurations on the validation seeds.
  void Validate() {
    if (options_.validation_seeds <= 0 || result_.best.is_null()) return;
    const std::vector<std::uint64_t> seeds = SeedRange(1, options_.validation_seeds);
    Params base_params;
    for (const auto& [name, value] : best_params_) {
      base_params.emplace_back(name, controllers::GetNumber(base_, name));
    }
    const nlohmann::json base = ValidationRecord("base", base_params, seeds);
    nlohmann::json best;
    if (SameParams(base["params"], best_params_)) {  // the base is the best: same runs
      best = base;
      best["label"] = "best";
    } else {
      best = ValidationRecord("best", best_params_, seeds);
    }
    result_.validation = {base, best};
  }

  TuneResult Result() {
    result_.best_configs = ConfigsFor(best_params_);
    return result_;
  }

 private:
  using Clock = std::chrono::steady_clock;
  static double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

  static EvaluatorOptions MakeEvaluatorOptions(const TuneOptions& o) {
    if (o.fixtures.empty()) throw InputError("--fixtures: no fixture to tune on");
    if (o.params.empty() == o.sweeps.empty()) {
      throw InputError("give either --params (a search) or --sweep (one-parameter grids)");
    }
    if (o.seeds < 1) throw InputError("--seeds must be at least 1");
    EvaluatorOptions e;
    e.fixtures = o.fixtures;
    e.source_dir = o.source_dir;
    e.perturb = o.perturb;
    e.latch = o.latch;
    e.estimator = o.estimator;
    e.jobs = o.jobs;
    e.on_run = o.on_run;
    return e;
  }

  static controllers::ControllerConfigSet LoadBase(const std::string& file) {
    try {
      return controllers::LoadConfigFile(file);
    } catch (const controllers::ConfigError& e) {
      throw InputError(e.what());
    }
  }

  controllers::ControllerConfigSet ConfigsFor(const Params& params) const {
    controllers::ControllerConfigSet c = base_;
    for (const auto& [name, value] : params) controllers::SetNumber(&c, name, value);
    return c;
  }

  nlohmann::json MakeSetup() const {
    nlohmann::json params = nlohmann::json::array();
    for (const TuneParam& p : options_.params) {
      params.push_back({{"name", p.name}, {"lo", p.lo}, {"hi", p.hi}});
    }
    nlohmann::json sweeps = nlohmann::json::array();
    for (const SweepSpec& s : options_.sweeps) {
      sweeps.push_back(
          {{"name", s.param.name}, {"lo", s.param.lo}, {"hi", s.param.hi}, {"points", s.points}});
    }
    return {{"fixtures", evaluator_.fixture_names()},
            {"seeds", tuning_seeds_},
            {"perturb", options_.perturb},
            {"estimator", options_.estimator.ToJson()},
            {"latch_model", options_.latch.hook_shape ? "hook" : "pin"},
            {"weights", options_.weights.ToJson()},
            {"optimizer", options_.sweeps.empty() ? ToString(options_.optimizer) : "sweep"},
            {"params", params},
            {"sweeps", sweeps},
            {"base_config", options_.base_config}};
  }

  // The resumed records: evaluations in index order (0, 1, ... without gaps), validations by
  // label; all of this setup.
  void SortResumed() {
    for (const nlohmann::json& r : options_.done) {
      if (!r.contains("setup") || r["setup"] != setup_) {
        throw InputError(
            "--resume: a record was made by another tuning setup (same --fixtures, "
            "--params/--sweep, --seeds, --optimizer, --weights, --perturb?): " +
            r.value("setup", nlohmann::json()).dump().substr(0, 300));
      }
      const std::string kind = r.value("kind", std::string());
      if (kind == "validation") {
        validation_done_[r.value("label", std::string())] = r;
      } else if (kind == "evaluation") {
        resumed_.push_back(r);
      } else {
        throw InputError("--resume: a record of unknown kind '" + kind + "'");
      }
    }
    for (size_t i = 0; i < resumed_.size(); ++i) {
      if (!resumed_[i].contains("index") || resumed_[i]["index"] != static_cast<int>(i) ||
          !resumed_[i].contains("objective")) {
        throw InputError("--resume: evaluation record " + std::to_string(i) +
                         " is missing or out of order (records must be evaluations 0, 1, ...)");
      }
    }
  }

  void CheckReplay(const nlohmann::json& record, int index, const Params& params,
                   const std::string& sweep) const {
    const nlohmann::json recorded_sweep = sweep.empty() ? nlohmann::json() : nlohmann::json(sweep);
    if (!SameParams(record["params"], params) ||
        record.value("sweep", nlohmann::json()) != recorded_sweep) {
      throw InputError("--resume: evaluation " + std::to_string(index) + " was recorded at " +
                       record["params"].dump() + ", this run asks for " +
                       ParamsJson(params).dump() + " (the search is not the same one)");
    }
  }

  nlohmann::json ValidationRecord(const std::string& label, const Params& params,
                                  const std::vector<std::uint64_t>& seeds) {
    auto found = validation_done_.find(label);
    if (found != validation_done_.end() && SameParams(found->second["params"], params) &&
        found->second.value("seeds", nlohmann::json()) == nlohmann::json(seeds)) {
      return found->second;
    }
    const auto t0 = Clock::now();
    const std::vector<nlohmann::json> runs =
        evaluator_.Run(ConfigsFor(params), seeds, "validation_" + label);
    nlohmann::json fixtures = nlohmann::json::object();
    for (const std::string& name : evaluator_.fixture_names()) {
      std::vector<nlohmann::json> of_fixture;
      for (const auto& r : runs) {
        if (r["fixture"] == name) of_fixture.push_back(r);
      }
      fixtures[name] = ScoreRuns(of_fixture, options_.weights).ToJson();
    }
    const TuneScore score = ScoreRuns(runs, options_.weights);
    nlohmann::json record = {{"kind", "validation"},
                             {"label", label},
                             {"params", ParamsJson(params)},
                             {"seeds", seeds},
                             {"score", score.ToJson()},
                             {"objective", score.objective},
                             {"fixtures", fixtures},
                             {"runs", runs},
                             {"wall_time", Seconds(Clock::now() - t0)},
                             {"setup", setup_}};
    if (options_.on_record) options_.on_record(record);
    Progress(score.objective, "validation " + label);
    return record;
  }

  void Progress(double objective, const std::string& what) const {
    if (!options_.on_progress) return;
    TuneProgress p;
    p.done = result_.evaluations;
    p.total = std::max(total_, p.done);
    p.resumed = result_.resumed;
    p.objective = objective;
    p.best = result_.best.value("objective", 0.0);
    p.best_index = result_.best.value("index", -1);
    const double per_eval = new_count_ > 0 ? new_wall_ / new_count_ : 0.0;
    p.eta = per_eval * (p.total - p.done);
    p.seconds_per_evaluation = per_eval;
    p.what = what;
    options_.on_progress(p);
  }

  const TuneOptions& options_;
  TuneEvaluator evaluator_;
  controllers::ControllerConfigSet base_;
  std::vector<std::uint64_t> tuning_seeds_;
  nlohmann::json setup_;
  std::vector<nlohmann::json> resumed_;
  std::map<std::string, nlohmann::json> validation_done_;
  int next_index_ = 0;
  int total_ = 0;
  int new_count_ = 0;
  double new_wall_ = 0.0;
  Params best_params_;
  TuneResult result_;
};

}  // namespace

TuneParam ParseTuneParam(const std::string& text) {
  const std::vector<std::string> parts = SplitColons(text);
  if (parts.size() != 3) {
    throw InputError("'" + text +
                     "': expected section.key:LO:HI, e.g. "
                     "walking.feedforward_scale:0.5:1.0");
  }
  return ParamFromParts(parts, text, "section.key:LO:HI");
}

SweepSpec ParseSweep(const std::string& text) {
  const std::vector<std::string> parts = SplitColons(text);
  if (parts.size() != 4) {
    throw InputError("--sweep '" + text +
                     "': expected section.key:LO:HI:N, e.g. "
                     "walking.feedforward_scale:0.5:1.0:6");
  }
  SweepSpec s;
  s.param = ParamFromParts(parts, "--sweep " + text, "section.key:LO:HI:N");
  try {
    s.points = static_cast<int>(ParseChecked(parts[3], 1, 1000, "--sweep N"));
  } catch (const NumberRangeError& e) {
    throw InputError(e.what());
  }
  if (std::to_string(s.points) != parts[3]) {
    throw InputError("--sweep '" + text + "': N must be a whole number of points");
  }
  return s;
}

TuneResult RunTune(const TuneOptions& options) {
  TuneRun run(options);
  if (!options.sweeps.empty()) {
    for (const SweepSpec& s : options.sweeps) {
      for (const double u : Linspace(s.points)) {
        run.Evaluate({{s.param.name, s.param.lo + u * (s.param.hi - s.param.lo)}}, s.param.name);
      }
    }
  } else {
    std::vector<double> x0;
    for (const TuneParam& p : options.params) {
      const double base = controllers::GetNumber(run.base(), p.name);
      x0.push_back(std::clamp((base - p.lo) / (p.hi - p.lo), 0.0, 1.0));
    }
    Minimise(options.optimizer, x0, options.budget, [&](const std::vector<double>& x) {
      Params params;
      for (size_t k = 0; k < x.size(); ++k) {
        const TuneParam& p = options.params[k];
        // NLopt keeps x in the box; the clamp guards the last ulp.
        params.emplace_back(p.name, std::clamp(p.lo + x[k] * (p.hi - p.lo), p.lo, p.hi));
      }
      return run.Evaluate(params, "");
    });
  }
  run.Validate();
  return run.Result();
}

}  // namespace hmp::sim
