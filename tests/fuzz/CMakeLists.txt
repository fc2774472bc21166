# libFuzzer targets for the readers of files a person writes or a tool replays (scenario, vehicle
# and telemetry CSV) and for the simulation an accepted scenario runs (sim). The `asan` preset builds
# them (clang, ASan + UBSan, every target compiled with libFuzzer's edge counters,
# -fsanitize-coverage=inline-8bit-counters,pc-table; the readers also with comparison tracing, below);
# scripts/ci-fuzz.sh runs each for a bounded time, seeded from tests/fuzz/corpus/<target>/ and
# tests/fuzz/regressions/<target>/, both replayed by tests/robustness in every build.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DIVESIM_FUZZ=ON needs clang (libFuzzer): configure with the `asan` preset")
endif()

# Comparison tracing lets libFuzzer solve the readers' comparisons (keys, enums, numbers). Only the
# readers get it: it calls back on every integer comparison, which in the simulation's libraries
# would slow every sanitizer test that simulates.
target_compile_options(divesim_common PRIVATE -fsanitize-coverage=trace-cmp)
target_compile_options(divesim_scenario PRIVATE -fsanitize-coverage=trace-cmp)
target_compile_options(divesim_telemetry PRIVATE -fsanitize-coverage=trace-cmp)

# The checks are split by library so the data-file targets need no physics (quicker to build).
add_library(divesim_fuzz_checks_data STATIC fuzz_checks_data.cpp fuzz_difference.cpp)
target_include_directories(divesim_fuzz_checks_data PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(divesim_fuzz_checks_data PUBLIC divesim_scenario divesim_telemetry PRIVATE divesim_warnings)
add_library(divesim_fuzz_checks_scenario STATIC fuzz_checks_scenario.cpp fuzz_checks_sim.cpp)
target_include_directories(divesim_fuzz_checks_scenario PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(divesim_fuzz_checks_scenario PUBLIC divesim_sim divesim_fuzz_checks_data PRIVATE divesim_warnings)

foreach(target scenario vehicle telemetry sim)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  if(target STREQUAL "scenario" OR target STREQUAL "sim")
    target_link_libraries(fuzz_${target} PRIVATE divesim_fuzz_checks_scenario divesim_warnings)
  else()
    target_link_libraries(fuzz_${target} PRIVATE divesim_fuzz_checks_data divesim_warnings)
  endif()
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
