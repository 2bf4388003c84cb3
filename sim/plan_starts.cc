#include "sim/plan_starts.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/mujoco_model.h"

namespace hmp::sim {
namespace {

[[noreturn]] void Fail(const std::string& source, const std::string& field,
                       const std::string& problem) {
  throw InputError(source + ": " + (field.empty() ? "" : field + ": ") + problem);
}

std::string Article(const std::string& kind) { return kind[0] == 'i' ? "an " : "a "; }

template <typename T>
T Scalar(const YAML::Node& entry, const char* key, const std::string& source,
         const std::string& where, const char* kind) {
  const YAML::Node n = entry[key];
  if (!n) Fail(source, where + "." + key, std::string("missing required field (") + kind + ")");
  if (!n.IsScalar()) Fail(source, where + "." + key, std::string("not ") + Article(kind) + kind);
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    Fail(source, where + "." + key, std::string("not ") + Article(kind) + kind + ": '" + n.Scalar() + "'");
  }
}

double Finite(const YAML::Node& entry, const char* key, const std::string& source,
              const std::string& where) {
  const double v = Scalar<double>(entry, key, source, where, "number");
  if (!std::isfinite(v)) Fail(source, where + "." + key, "not a finite number");
  return v;
}

}  // namespace

std::vector<PlanStart> ParseStartsYaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    Fail(source, "", std::string("not YAML: ") + e.what());
  }
  if (!root.IsMap() || !root["starts"]) Fail(source, "", "needs a `starts:` list");
  const YAML::Node list = root["starts"];
  if (!list.IsSequence()) Fail(source, "starts", "not a list");
  std::vector<PlanStart> starts;
  std::set<int> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string where = "starts[" + std::to_string(i) + "]";
    if (!n.IsMap()) Fail(source, where, "not a map {id, x, y, yaw, ...}");
    PlanStart s;
    s.id = Scalar<int>(n, "id", source, where, "integer");
    if (s.id < 0) Fail(source, where + ".id", "negative");
    if (!ids.insert(s.id).second) Fail(source, where + ".id", std::to_string(s.id) + " given twice");
    s.cell = n["cell"] ? Scalar<int>(n, "cell", source, where, "integer") : s.id;
    if (s.cell < 0) Fail(source, where + ".cell", "negative");
    s.x = Finite(n, "x", source, where);
    s.y = Finite(n, "y", source, where);
    s.yaw = Finite(n, "yaw", source, where);
    if (n["crawl_zone"] && !n["crawl_zone"].IsNull()) {
      s.crawl_zone = Scalar<std::string>(n, "crawl_zone", source, where, "string");
    }
    starts.push_back(s);
  }
  if (starts.empty()) Fail(source, "starts", "no starts");
  return starts;
}

std::vector<PlanStart> LoadStartsFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  return ParseStartsYaml(text.str(), path);
}

}  // namespace hmp::sim
