// Fuzzes the experience graph reader (planner/egraph/experience_graph_json.cc): every input is a
// graph or an ExperienceGraphError (text that is not JSON is skipped: the JSON parser is
// nlohmann's). A graph read is valid, so it writes and reads back to the same graph: its second
// reading equals its first to rounding (a root's roll, pitch and yaw are re-derived from its
// rotation on each write).

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "planner/egraph/experience_graph.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using hmp::planner::ExperienceGraph;

bool SameGraph(const ExperienceGraph& a, const ExperienceGraph& b) {
  if (a.chunks().size() != b.chunks().size()) return false;
  for (std::size_t c = 0; c < a.chunks().size(); ++c) {
    const auto& x = a.chunks()[c];
    const auto& y = b.chunks()[c];
    if (x.placed != y.placed || x.source != y.source || x.nodes.size() != y.nodes.size()) {
      return false;
    }
    for (std::size_t i = 0; i < x.nodes.size(); ++i) {
      const auto& m = x.nodes[i];
      const auto& n = y.nodes[i];
      if (!m.pose.root.isApprox(n.pose.root, 1e-9) || !m.pose.q.isApprox(n.pose.q, 1e-12) ||
          m.contacts != n.contacts || m.duration != n.duration) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  ExperienceGraph graph;
  try {
    graph = ExperienceGraph::FromJson(j, "<fuzz>");
  } catch (const hmp::planner::ExperienceGraphError&) {
    return 0;
  } catch (const std::exception& e) {
    hmp::fuzz::Finding("experience_graph",
                       std::string("read threw a non-ExperienceGraphError: ") + e.what());
  }
  try {
    const ExperienceGraph once = ExperienceGraph::FromJson(graph.ToJson());
    const ExperienceGraph twice = ExperienceGraph::FromJson(once.ToJson());
    if (!SameGraph(once, twice)) hmp::fuzz::Finding("experience_graph", "write/read is not stable");
  } catch (const std::exception& e) {
    hmp::fuzz::Finding("experience_graph",
                       std::string("a graph it read does not round-trip: ") + e.what());
  }
  return 0;
}
