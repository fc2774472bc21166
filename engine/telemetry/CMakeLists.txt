# A run's record: the samples, their CSV form (written and read back), the closed-loop metrics and
# the run summary. What the renderer needs of a run, without the simulation.
add_library(divesim_telemetry STATIC
  telemetry_csv.cpp
  metrics.cpp
  run_summary.cpp)
target_include_directories(divesim_telemetry PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(divesim_telemetry PUBLIC divesim_common PRIVATE Threads::Threads divesim_warnings)
