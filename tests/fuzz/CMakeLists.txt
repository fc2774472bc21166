# libFuzzer targets for the readers of files a person writes or a tool replays: scenario, vehicle
# and telemetry CSV. Configure with the `fuzz` preset (clang, every target built with
# -fsanitize=fuzzer-no-link,address,undefined); scripts/ci-fuzz.sh runs each for a bounded time,
# seeded from assets/ and tests/fuzz/corpus/. Crashes found become files under
# tests/fuzz/regressions/<target>/, replayed by tests/robustness in every build.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DIVESIM_FUZZ=ON needs clang (libFuzzer): configure with the `fuzz` preset")
endif()

add_library(divesim_fuzz_checks STATIC fuzz_checks.cpp)
target_include_directories(divesim_fuzz_checks PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(divesim_fuzz_checks PUBLIC divesim_sim PRIVATE divesim_warnings)

foreach(target scenario vehicle telemetry)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE divesim_fuzz_checks divesim_warnings)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
