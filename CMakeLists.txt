cmake_minimum_required(VERSION 3.25)
project(DiveSim VERSION 0.1.0 DESCRIPTION "Adaptive depth control simulator for the INFANTE AUV" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DIVESIM_RENDER "Offscreen rendering with OSMesa (render command, plots, videos)" ON)
option(DIVESIM_GUI "Interactive window with GLFW (gui command); needs DIVESIM_RENDER" ON)
option(DIVESIM_TESTS "Build the GoogleTest suite" ON)
option(DIVESIM_BENCH "Build the Google Benchmark programs under tests/bench" ON)
option(DIVESIM_FUZZ "Build libFuzzer targets (needs clang; the asan preset builds them)" OFF)
# The tests labelled slow (the shipped sweep's 160 runs of 600 s, tests/sweep). Off in the sanitizer
# preset: there they would re-run, many times slower, the sweep code that the sweep tests already run
# under the sanitizers (docs/reliability.md).
option(DIVESIM_SLOW_TESTS "Register the tests labelled slow" ON)
# The Python module (python/, docs/python.md). Off in the sanitizer presets: a sanitized extension
# cannot be loaded into Debian's unsanitized python3.
option(DIVESIM_PYTHON "Build the Python module divesim (pybind11, Debian's python3)" ON)
# Unity builds: each target's sources compiled in batches of 16 per translation unit. Most of a
# compile here is parsing and instantiating the same headers (CLI11 alone is 8.5 s, Eigen, toml++ and
# GoogleTest ~2.3 s each) again in every file; batching does that once per batch, which is what lets
# CI build both the release and the sanitizer suite (docs/reliability.md, "Sanitizers and CI").
# Files therefore keep their file-local names distinct within a target.
option(DIVESIM_UNITY_BUILD "Compile each target's sources in batches (faster full builds)" ON)
if(DIVESIM_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)
endif()
if(DIVESIM_GUI AND NOT DIVESIM_RENDER)
  message(FATAL_ERROR "DIVESIM_GUI=ON needs DIVESIM_RENDER=ON (the window uses the same renderer)")
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DivesimWarnings)
include(DivesimDependencies)
include(DivesimPython)

# Where the executable finds assets/ and shaders/ when run from the build tree (see engine/sim/paths.hpp).
set(DIVESIM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(engine)
add_subdirectory(app)

if(DIVESIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DIVESIM_PYTHON)
  add_subdirectory(python)
endif()

include(DivesimInstall)
