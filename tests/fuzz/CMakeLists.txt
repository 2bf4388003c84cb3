# libFuzzer targets (HMP_FUZZ=ON, clang): built and run by tools/fuzz TARGET SECONDS.
# Each fuzz_<name>.cc is one target, with its seed corpus in corpus/<name>/. A target compiles
# only the sources it reads (not all of hmp_sim), so the fuzz build stays small for CI.
set(P ${PROJECT_SOURCE_DIR})
function(hmp_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cc ${ARG_SOURCES})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_DEPS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

hmp_fuzz_target(path_json DEPS hmp_path)
hmp_fuzz_target(controller_config DEPS hmp_controllers)
hmp_fuzz_target(starts_yaml SOURCES ${P}/sim/plan_starts.cc DEPS hmp_mujoco yaml-cpp)
hmp_fuzz_target(world_loader
  SOURCES ${P}/sim/world_loader.cc ${P}/sim/mujoco_model.cc ${P}/planner/world/world_model.cc
  DEPS hmp_mujoco Eigen3::Eigen spdlog::spdlog)
hmp_fuzz_target(experience_graph
  SOURCES ${P}/planner/egraph/experience_graph_json.cc ${P}/planner/fullbody/whole_body_motion.cc
  DEPS hmp_kinematics nlohmann_json::nlohmann_json)
