cmake_minimum_required(VERSION 3.16)
project(hmp VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter)

# Reliability builds, each in its own build folder (README, "Reliability"):
#   HMP_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on everything we compile (MuJoCo,
#                 yaml-cpp and the other system libraries stay uninstrumented); a UB report aborts.
#   HMP_FUZZ:     libFuzzer targets in tests/fuzz (needs clang); implies the sanitizers and adds
#                 coverage instrumentation. tools/fuzz builds and runs them.
option(HMP_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(HMP_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(HMP_SANITIZE OR HMP_FUZZ)
  set(HMP_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
                          -fno-omit-frame-pointer)
  add_compile_options(${HMP_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()
if(HMP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HMP_FUZZ needs clang (libFuzzer): -DCMAKE_C_COMPILER=clang "
                        "-DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(fcl REQUIRED)
# Debian's mujoco CMake package names include folders that no package ships (libqhull_r), so
# find the library and header directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(hmp_mujoco INTERFACE)
target_include_directories(hmp_mujoco INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(hmp_mujoco INTERFACE ${MUJOCO_LIBRARY})
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)

include(cmake/hmp_module.cmake)

add_subdirectory(planner)
add_subdirectory(controllers)
add_subdirectory(sim)
add_subdirectory(tools)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(HMP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
