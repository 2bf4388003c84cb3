#pragma once
// Paths to the project's models, worlds and fixtures, and a MuJoCo warning guard for tests.

#include <string>

namespace hmp::test {

std::string SourcePath(const std::string& relative);  // e.g. "worlds/facility.xml"
std::string OutputPath(const std::string& name);      // a scratch file under build/test_out/

// Fails the current test if MuJoCo printed a warning since construction (and on destruction).
class MujocoWarningGuard {
 public:
  MujocoWarningGuard();
  ~MujocoWarningGuard();
  int NewWarnings() const;

 private:
  int start_count_;
};

int MujocoWarningCount();

}  // namespace hmp::test
