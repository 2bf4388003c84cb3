// hmp egraph build DEMO.json... --out E.json: experience graphs from demonstrations
// (planner/egraph/experience_graph.h): the full-body segments of fixtures or of tracked paths that
// executed in physics (hmp execute --save-demo), cut into contact-relative chunks.

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "planner/egraph/experience_graph.h"
#include "planner/path/path_json.h"
#include "sim/mujoco_model.h"
#include "sim/plan_query.h"
#include "tools/hmp/commands.h"

namespace hmp::cli {

void AddEgraphCommands(CLI::App& app, std::vector<std::pair<CLI::App*, Command>>* out) {
  auto* egraph = app.add_subcommand("egraph", "Experience graphs for the full-body search");
  egraph->require_subcommand(1);
  struct Args {
    std::vector<std::string> demos;
    std::string out, world;
    std::string source_dir = ".";
  };
  auto a = std::make_shared<Args>();
  auto* build = egraph->add_subcommand(
      "build", "Collapse demonstrations (hybrid paths with full-body segments) into an E-graph");
  build->add_option("DEMO", a->demos, "hybrid path JSON files")->required();
  build->add_option("--out", a->out, "E-graph JSON to write")->required();
  build->add_option("--world", a->world,
                    "the demonstrations' world (default: each file's own \"world\")");
  build->add_option("--source-dir", a->source_dir, "project root (models/, worlds/)")
      ->capture_default_str();
  out->emplace_back(build, [a]() {
    planner::ExperienceGraph graph;
    for (const std::string& file : a->demos) {
      planner::HybridPath demo;
      try {
        demo = planner::LoadPathFile(file);
      } catch (const planner::PathFormatError& e) {
        throw sim::InputError(e.what());
      }
      std::string world = a->world.empty() ? demo.metadata.world_file : a->world;
      if (world.empty()) {
        throw sim::InputError(file + ": no \"world\" in the path: give --world");
      }
      if (std::filesystem::path(world).is_relative() && !std::filesystem::exists(world)) {
        world = (std::filesystem::path(a->source_dir) / world).string();
      }
      const sim::PlanningWorld w = sim::LoadPlanningWorld(world, a->source_dir);
      if (!w.robot) throw sim::InputError("no robot URDF under --source-dir " + a->source_dir);
      const int chunks = graph.AddDemonstration(demo, w.world, *w.robot, file);
      std::printf("%s (%s): %d chunks\n", file.c_str(), world.c_str(), chunks);
    }
    if (graph.empty()) {
      throw sim::InputError("no limb placement in any demonstration's full-body segments");
    }
    graph.Save(a->out);
    std::printf("%zu chunks, %d nodes: %s\n", graph.chunks().size(), graph.NumNodes(),
                a->out.c_str());
    return 0;
  });
}

}  // namespace hmp::cli
