#pragma once
// Tracking options shared by the commands that plan both phases (plan, run, bench table1): the
// full-body search and its experience graph.

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "planner/adaptive/tracking.h"
#include "planner/egraph/experience_graph.h"
#include "sim/mujoco_model.h"
#include "tools/hmp/cli_common.h"

namespace hmp::cli {

struct TrackingArgs {
  bool fullbody_search = false;
  bool no_stepping_generator = false;
  std::string egraph;
  double epsilon_e = planner::ExperienceOptions{}.epsilon;
  bool no_snap_motions = false;
};

inline void AddTrackingOptions(CLI::App* cmd, TrackingArgs* t) {
  cmd->add_flag("--fullbody-search", t->fullbody_search,
                "where no stepping motion is valid, search full-body steps (docs/planner.md)");
  cmd->add_flag("--no-stepping-generator", t->no_stepping_generator,
                "footsteps that need full-body motion go straight to the full-body search "
                "(implies --fullbody-search; comparisons)");
  cmd->add_option("--egraph", t->egraph,
                  "experience graph (hmp egraph build) for the full-body search (implies "
                  "--fullbody-search)");
  cmd->add_option("--epsilon-e", t->epsilon_e,
                  "E-graph heuristic: inflation of moves off the graph (>= 1)")
      ->check(FiniteRange(1.0, 1e3))
      ->capture_default_str();
  cmd->add_flag("--no-snap-motions", t->no_snap_motions,
                "with --egraph: no snap motions onto the graph (ablation)");
}

// Into `tracking`; throws sim::InputError naming --egraph when its file cannot be used.
inline void ApplyTrackingArgs(const TrackingArgs& t, planner::TrackingOptions* tracking) {
  tracking->fullbody_search = t.fullbody_search || t.no_stepping_generator || !t.egraph.empty();
  tracking->stepping_generator = !t.no_stepping_generator;
  tracking->experience_options.epsilon = t.epsilon_e;
  tracking->experience_options.snap_motions = !t.no_snap_motions;
  if (t.egraph.empty()) return;
  try {
    tracking->experience =
        std::make_shared<const planner::ExperienceGraph>(planner::ExperienceGraph::Load(t.egraph));
  } catch (const planner::ExperienceGraphError& e) {
    throw sim::InputError(std::string("--egraph ") + e.what());
  }
}

// The options as bench records and batch keys state them.
inline nlohmann::json TrackingArgsJson(const TrackingArgs& t) {
  return {{"fullbody_search", t.fullbody_search || t.no_stepping_generator || !t.egraph.empty()},
          {"stepping_generator", !t.no_stepping_generator},
          {"egraph", t.egraph},
          {"epsilon_e", t.epsilon_e},
          {"snap_motions", !t.no_snap_motions}};
}

}  // namespace hmp::cli
