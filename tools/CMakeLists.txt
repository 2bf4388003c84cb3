file(GLOB HMP_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/hmp/*.cc)
add_executable(hmp ${HMP_CLI_SOURCES})
target_link_libraries(hmp PRIVATE hmp_sim CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)

# Fixture generators: one executable per tools/fixtures/*.cc (they write tests/data/paths/*.json
# with the project's kinematics, so fixtures are computed, never typed by hand).
file(GLOB HMP_FIXTURE_TOOLS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/fixtures/*.cc)
foreach(src IN LISTS HMP_FIXTURE_TOOLS)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE hmp_sim CLI11::CLI11)
endforeach()

# Micro-benchmarks (Google Benchmark, Debian's libbenchmark-dev): build/bin/hmp_benchmarks.
find_package(benchmark REQUIRED)
add_executable(hmp_benchmarks ${PROJECT_SOURCE_DIR}/tools/bench/micro/hmp_benchmarks.cc)
target_link_libraries(hmp_benchmarks PRIVATE hmp_sim benchmark::benchmark)
target_compile_definitions(hmp_benchmarks PRIVATE HMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
