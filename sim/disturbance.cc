#include "sim/disturbance.h"

#include <algorithm>
#include <random>
#include <cctype>
#include <cmath>
#include <sstream>

#include "planner/path/number_check.h"

namespace hmp::sim {

nlohmann::json Push::ToJson() const {
  return {{"time", time}, {"duration", duration}, {"force", {force.x(), force.y(), force.z()}}};
}

Push ParsePush(const std::string& given) {
  const auto fail = [&](const std::string& why) {
    return InputError("--push '" + given + "': " + why +
                      "; expected T:FX,FY,FZ:D or T,FX,FY,FZ,D (s, N, s), e.g. 12.5:100,0,0:0.2");
  };
  // `hmp run` writes all five with commas: the same fields.
  std::string text = given;
  if (text.find(':') == std::string::npos && std::count(text.begin(), text.end(), ',') == 4) {
    const size_t first = text.find(','), last = text.rfind(',');
    text[first] = ':';
    text[last] = ':';
  }
  // T:FX,FY,FZ:D, each number through the one checker (planner/path/number_check.h).
  std::vector<std::string> fields;
  std::string field;
  for (const char c : text) {
    if (c == ':' || c == ',') {
      fields.push_back(field);
      field.clear();
    } else if (!std::isspace(static_cast<unsigned char>(c))) {
      field += c;
    }
  }
  fields.push_back(field);
  const size_t first_colon = text.find(':');
  const size_t last_colon = text.rfind(':');
  if (fields.size() != 5 || first_colon == std::string::npos || first_colon == last_colon ||
      std::count(text.begin(), text.end(), ':') != 2 ||
      std::count(text.begin(), text.end(), ',') != 2 ||
      text.find(',') < first_colon || text.rfind(',') > last_colon) {
    throw fail("not of the form");
  }
  Push push;
  try {
    push.time = ParseChecked(fields[0], 0.0, 1e6, "time T (numbers must be finite)", "s");
    for (int k = 0; k < 3; ++k) {
      push.force[k] =
          ParseChecked(fields[1 + k], -5000.0, 5000.0, "force (numbers must be finite)", "N");
    }
    push.duration = ParseChecked(fields[4], 0.0, 10.0, "duration D (numbers must be finite)", "s");
  } catch (const NumberRangeError& e) {
    throw fail(e.what());
  }
  if (push.duration <= 0) throw fail("the duration must be in (0, 10] s");
  if (push.force.norm() > 5000) throw fail("the force must be at most 5000 N");
  return push;
}

const std::vector<std::string>& PerturbClassNames() {
  static const std::vector<std::string> names = {"pose",     "friction", "gain",   "mass",
                                                 "latency1", "latency2", "push50", "push100",
                                                 "push150"};
  return names;
}

std::vector<std::string> DefaultPerturbClasses() { return {"pose", "friction", "gain"}; }

std::vector<std::string> ParsePerturbClasses(const std::string& text, const std::string& option) {
  std::string accepted;
  for (const auto& n : PerturbClassNames()) accepted += (accepted.empty() ? "" : ", ") + n;
  std::vector<std::string> named;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    item.erase(std::remove_if(item.begin(), item.end(), ::isspace), item.end());
    if (item.empty() || item == "none") continue;
    if (std::find(PerturbClassNames().begin(), PerturbClassNames().end(), item) ==
        PerturbClassNames().end()) {
      throw InputError(option + " '" + text + "': unknown class '" + item + "'; accepted: none, " +
                       accepted + " (comma-separated)");
    }
    named.push_back(item);
  }
  std::vector<std::string> classes;
  for (const auto& n : PerturbClassNames()) {
    if (std::find(named.begin(), named.end(), n) != named.end()) classes.push_back(n);
  }
  const auto count = [&](const char* prefix) {
    return std::count_if(classes.begin(), classes.end(),
                         [&](const std::string& c) { return c.rfind(prefix, 0) == 0; });
  };
  if (count("latency") > 1 || count("push") > 1) {
    throw InputError(option + " '" + text + "': at most one latency and one push class");
  }
  return classes;
}

bool HasClass(const std::vector<std::string>& classes, const std::string& name) {
  return std::find(classes.begin(), classes.end(), name) != classes.end();
}

double PushForceOf(const std::vector<std::string>& classes) {
  for (const auto& c : classes) {
    if (c.rfind("push", 0) == 0) return std::stod(c.substr(4));
  }
  return 0.0;
}

int LatencyTicksOf(const std::vector<std::string>& classes) {
  for (const auto& c : classes) {
    if (c.rfind("latency", 0) == 0) return std::stoi(c.substr(7));
  }
  return 0;
}

std::uint64_t ClassSeed(std::uint64_t seed, const std::string& name) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a of the name, mixed with the seed
  for (const char c : name) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return h ^ (seed * 0x9E3779B97F4A7C15ULL);
}

std::vector<Push> DrawPushes(std::uint64_t seed, double force, double until) {
  std::mt19937_64 rng(ClassSeed(seed, "push"));
  std::uniform_real_distribution<double> first(2.0, 12.0), gap(5.0, 15.0), heading(-M_PI, M_PI);
  std::vector<Push> pushes;
  for (double t = first(rng); t < until; t += gap(rng)) {
    const double a = heading(rng);
    Push p;
    p.time = t;
    p.duration = 0.2;
    p.force = Eigen::Vector3d(force * std::cos(a), force * std::sin(a), 0.0);
    pushes.push_back(p);
  }
  return pushes;
}

std::vector<double> DrawMassScales(std::uint64_t seed, int bodies) {
  std::mt19937_64 rng(ClassSeed(seed, "mass"));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> scales(bodies);
  for (double& s : scales) s = 1.0 + 0.1 * unit(rng);
  return scales;
}

void ApplyPushes(const std::vector<Push>& pushes, Simulation* sim) {
  if (pushes.empty()) return;
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const Push& p : pushes) {
    if (sim->time() >= p.time && sim->time() < p.time + p.duration) total += p.force;
  }
  double* wrench = sim->data()->xfrc_applied + 6 * sim->robot().root_body;
  for (int i = 0; i < 3; ++i) {
    wrench[i] = total[i];
    wrench[3 + i] = 0.0;
  }
}

}  // namespace hmp::sim
