#pragma once
// Loading MuJoCo models with clear errors, and owning pointers for mjModel/mjData.

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace hmp::sim {

// Any failure of the simulation layer; the message names the file/element and what to fix.
class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// The input (file, keyframe name, ...) is bad: the CLI exits 2 on these.
class InputError : public SimError {
 public:
  using SimError::SimError;
};

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Routes mju_error to a C++ exception (SimError) and counts warnings instead of printing them.
// Idempotent; called by LoadModel.
void InstallMujocoHandlers();

// Compiles an MJCF file. Throws InputError naming the file and quoting MuJoCo's message for a
// missing file, malformed XML or a model MuJoCo rejects.
ModelPtr LoadModel(const std::string& path);

// Same for an MJCF string (tests); `name` is used in messages.
ModelPtr LoadModelFromString(const std::string& xml, const std::string& name = "<string>");

}  // namespace hmp::sim
