# Monte Carlo sweeps (`divesim sweep`, docs/sweeps.md): definition, runs on std::threads, per-run
# records, summary and envelopes, shards and their merge.
add_library(divesim_sweep STATIC
  definition.cpp
  plan.cpp
  run.cpp
  records.cpp
  summary.cpp
  output.cpp)
target_include_directories(divesim_sweep PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(divesim_sweep PUBLIC divesim_sim Threads::Threads PRIVATE divesim_warnings)
