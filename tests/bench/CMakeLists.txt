# Google Benchmark programs: speed figures for the README, never run by ctest (no wall-clock
# assertions in tests). Run e.g. ./build/<dir>/tests/bench/bench_physics.
# To add a benchmark: divesim_benchmark(bench_<module> SOURCES bench_<module>.cpp LIBS <targets>).
function(divesim_benchmark name)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS} benchmark::benchmark benchmark::benchmark_main divesim_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR}/tests)
endfunction()

divesim_benchmark(bench_physics SOURCES bench_physics.cpp LIBS divesim_physics divesim_scenario PkgConfig::BULLET)
if(DIVESIM_RENDER)
  divesim_benchmark(bench_render SOURCES bench_render.cpp ${PROJECT_SOURCE_DIR}/tests/unit/render/synthetic_telemetry.cpp
                    LIBS divesim_render)
endif()
divesim_benchmark(bench_sim SOURCES bench_sim.cpp LIBS divesim_sim)
divesim_benchmark(bench_env SOURCES bench_env.cpp LIBS divesim_world divesim_scenario)
divesim_benchmark(bench_control SOURCES bench_control.cpp LIBS divesim_sim divesim_control)
