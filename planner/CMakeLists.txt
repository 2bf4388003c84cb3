# Module order follows DESIGN.md: each target uses only the ones above it. No MuJoCo, no GL.
hmp_module(hmp_path DIRS planner/path
  DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
hmp_module(hmp_kinematics DIRS planner/kinematics
  DEPS hmp_path urdfdom::urdfdom_model fcl Eigen3::Eigen)
hmp_module(hmp_planner
  DIRS planner/world planner/search planner/reps planner/heuristics planner/fullbody planner/adaptive
       planner/egraph planner/interleave
  DEPS hmp_kinematics hmp_path spdlog::spdlog yaml-cpp)
