file(GLOB HMP_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/hmp/*.cc)
add_executable(hmp ${HMP_CLI_SOURCES})
target_link_libraries(hmp PRIVATE hmp_sim CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)
