// Keeps DESIGN.md's module rule: planner/ and controllers/ never include MuJoCo or GL, and each
// planner module includes only modules above it in the dependency order.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::vector<std::pair<fs::path, std::string>> Includes(const std::string& folder) {
  std::vector<std::pair<fs::path, std::string>> found;
  const std::regex include_re(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(HMP_SOURCE_DIR) / folder)) {
    const auto ext = entry.path().extension();
    if (ext != ".h" && ext != ".cc") continue;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      std::smatch m;
      if (std::regex_search(line, m, include_re)) found.emplace_back(entry.path(), m[1]);
    }
  }
  return found;
}

bool IsForbiddenGraphicsOrPhysics(const std::string& header) {
  return header.rfind("mujoco/", 0) == 0 || header == "mujoco.h" || header.rfind("GL/", 0) == 0 ||
         header.rfind("GLFW/", 0) == 0 || header.rfind("EGL/", 0) == 0;
}

TEST(ModuleBoundaries, PlannerAndControllersAreFreeOfMujocoAndGl) {
  for (const char* folder : {"planner", "controllers"}) {
    for (const auto& [file, header] : Includes(folder)) {
      EXPECT_FALSE(IsForbiddenGraphicsOrPhysics(header)) << file << " includes <" << header << ">";
    }
  }
}

TEST(ModuleBoundaries, ProjectIncludesFollowTheDependencyOrder) {
  // A module may include itself and the modules listed for it (DESIGN.md's table).
  const std::map<std::string, std::set<std::string>> allowed = {
      {"planner/path", {"planner/path"}},
      {"planner/kinematics", {"planner/path", "planner/kinematics"}},
      {"planner", {"planner"}},  // the planner's own sub-folders, path and kinematics
      {"controllers", {"controllers", "planner/path", "planner/kinematics"}},
  };
  auto module_of = [](const std::string& relative) -> std::string {
    for (const char* m : {"planner/path", "planner/kinematics", "planner", "controllers"}) {
      if (relative.rfind(m, 0) == 0) return m;
    }
    return "";
  };
  for (const char* folder : {"planner", "controllers"}) {
    for (const auto& [file, header] : Includes(folder)) {
      if (header.find('/') == std::string::npos || header.find(".h") == std::string::npos) continue;
      const std::string target_module = module_of(header);
      const bool project_header = header.rfind("planner/", 0) == 0 ||
                                  header.rfind("controllers/", 0) == 0 ||
                                  header.rfind("sim/", 0) == 0 || header.rfind("tools/", 0) == 0;
      if (!project_header) continue;
      const std::string source_module =
          module_of(fs::relative(file, HMP_SOURCE_DIR).generic_string());
      ASSERT_FALSE(source_module.empty()) << file;
      bool ok = false;
      for (const auto& a : allowed.at(source_module)) ok = ok || header.rfind(a, 0) == 0;
      EXPECT_TRUE(ok) << file << " (module " << source_module << ") includes " << header;
    }
  }
}

}  // namespace
