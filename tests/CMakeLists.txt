include(GoogleTest)
# Where the tests find models, worlds and fixtures.
set(HMP_TEST_DEFS HMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HMP_BINARY_DIR="${PROJECT_BINARY_DIR}")

file(GLOB SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cc)
add_library(hmp_test_support STATIC ${SUPPORT_SOURCES})
target_include_directories(hmp_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hmp_test_support PUBLIC hmp_sim GTest::gtest)
target_compile_definitions(hmp_test_support PUBLIC ${HMP_TEST_DEFS})

# One executable per label folder; every test in it carries that label.
# unit: no MuJoCo (links only planner/controllers); sim, render, slow: MuJoCo.
function(hmp_test_folder label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(hmp_${label}_tests ${sources})
  target_compile_definitions(hmp_${label}_tests PRIVATE ${HMP_TEST_DEFS})
  if(label STREQUAL "unit")
    target_link_libraries(hmp_${label}_tests PRIVATE hmp_controllers hmp_planner GTest::gtest_main)
  else()
    target_link_libraries(hmp_${label}_tests PRIVATE hmp_test_support GTest::gtest_main)
  endif()
  gtest_discover_tests(hmp_${label}_tests
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS ${label}
    DISCOVERY_TIMEOUT 60)
endfunction()

foreach(label unit sim render slow)
  hmp_test_folder(${label})
endforeach()

# CLI tests: bad input must give a message and exit 2 (see tests/cli/cli_test.sh).
add_test(NAME cli_bad_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:hmp> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_bad_input PROPERTIES LABELS sim)
add_test(NAME execute_cli_bad_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/execute_cli_test.sh $<TARGET_FILE:hmp> ${PROJECT_SOURCE_DIR})
set_tests_properties(execute_cli_bad_input PROPERTIES LABELS sim)
# Numeric input checks of every subcommand, table-driven (tests/cli/numeric_input_test.sh).
add_test(NAME cli_numeric_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/numeric_input_test.sh $<TARGET_FILE:hmp> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_numeric_input PROPERTIES LABELS sim)
# Determinism (trajectory_hash across processes and --jobs) and --resume of killed batches.
add_test(NAME cli_determinism_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism_resume_test.sh $<TARGET_FILE:hmp> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_determinism_resume PROPERTIES LABELS sim)
# hmp bench table1 / bench merge on a 4-query flat-world sample: shards, merge, resume, videos.
add_test(NAME cli_bench_table1
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/table1_test.sh $<TARGET_FILE:hmp> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_bench_table1 PROPERTIES LABELS sim)
# hmp run: bad input, a sequential and an interleaved flat run, a fall that is not replanned.
add_test(NAME cli_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_test.sh $<TARGET_FILE:hmp> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_run PROPERTIES LABELS sim)
# Opt-in (./tools/test -L slurm; excluded otherwise): a private single-node Slurm on localhost
# runs tools/slurm/table1.sbatch over 4 queries (2 array tasks + the dependent merge). Installs
# slurm-wlm and munge when missing.
add_test(NAME slurm_table1_array
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:hmp> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_table1_array PROPERTIES LABELS slurm TIMEOUT 1800)
# hmp tune on tiny budgets (records, best.yaml, sweep grid, resume) and hmp config dump/check.
add_test(NAME cli_tune
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/tune_test.sh $<TARGET_FILE:hmp> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_tune PROPERTIES LABELS sim)
