#pragma once
// The one configuration schema of every controller, and its one YAML reader.
//
// Each parameter is declared once, in config_schema.cc: its section and key, its range, unit and
// a one-line meaning; its default is the member initialiser of the controller's config struct
// (WalkingConfig{} and so on), which the schema reads, never repeats. `hmp config dump` prints the
// schema as YAML, `hmp config check F.yaml` reports every problem of a file.
//
// A file is a YAML map of sections (walking, crawl, ladder, joint_trajectory, stand, servo), each
// a map of that section's keys; a missing section or key keeps its default. Unknown sections,
// unknown keys, values of the wrong type and values outside their range are errors naming the file
// and the key: a typo is never silently ignored. Values shared by several controllers live in
// section `servo` (the servo gains that walking, crawl and joint_trajectory feed forward with).

#include <array>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "controllers/crawl_controller.h"
#include "controllers/joint_trajectory_controller.h"
#include "controllers/ladder_controller.h"
#include "controllers/servo_model.h"
#include "controllers/stand_controller.h"
#include "controllers/walking_controller.h"

namespace hmp::controllers {

// The values shared by several controllers (controllers/servo_model.h).
struct ServoConfig {
  std::array<double, 7> kp = kModelServoKp;  // N m/rad per limb joint
};

// Every controller's configuration: what one config file describes.
struct ControllerConfigSet {
  WalkingConfig walking;
  CrawlConfig crawl;
  LadderConfig ladder;
  JointTrajectoryConfig joint_trajectory;
  StandConfig stand;
  ServoConfig servo;
};

// Where one parameter's value lives in a ControllerConfigSet, by type: a number, a count, a
// switch or one value per limb joint.
using ParamRef = std::variant<double*, int*, bool*, std::array<double, 7>*>;

struct ParamInfo {
  const char* section;  // "walking"
  const char* key;      // "feedforward_scale"
  double lo, hi;        // inclusive range (of every element of a per-joint list); unused: switch
  const char* unit;     // "m", "s", "rad", "1/s", "" (dimensionless)
  const char* meaning;  // one line
  ParamRef (*ref)(ControllerConfigSet&);

  std::string Name() const { return std::string(section) + "." + key; }  // "walking.lift_height"
  bool IsNumber() const;  // a real number (what `hmp tune` can search over)
};

// Every parameter, section by section in the order of SectionNames().
const std::vector<ParamInfo>& ParamSchema();
const std::vector<std::string>& SectionNames();
// The parameter named "section.key", or nullptr.
const ParamInfo* FindParam(const std::string& name);

// A number parameter's value in `configs`; throws std::invalid_argument for a name that is not a
// number parameter (naming it and saying why).
double GetNumber(const ControllerConfigSet& configs, const std::string& name);
// Sets a number parameter after checking its range; throws std::invalid_argument naming it.
void SetNumber(ControllerConfigSet* configs, const std::string& name, double value);

// The problems of a config file, one message each ("F: walking.com_kp = -1: must be ...").
struct ConfigReport {
  ControllerConfigSet configs;  // defaults overridden by every valid value of the file
  std::vector<std::string> problems;
  bool ok() const { return problems.empty(); }
};

// Reads `path` and reports every problem (a file that cannot be read or parsed is one problem).
ConfigReport CheckConfigFile(const std::string& path);

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The configuration `path` describes; throws ConfigError listing every problem. An empty path
// gives the defaults.
ControllerConfigSet LoadConfigFile(const std::string& path);

// `configs` as a config file that LoadConfigFile reads back to the same values. With
// `with_schema`, every key carries a comment with its unit, range and meaning.
std::string DumpConfigYaml(const ControllerConfigSet& configs, bool with_schema = true);

}  // namespace hmp::controllers
