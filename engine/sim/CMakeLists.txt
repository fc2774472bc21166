# The run loop: command sources (schedule or controller), reference profiles, the surroundings
# (environment, sensors, estimator) and the simulation that steps the plant and records telemetry.
add_library(divesim_sim STATIC
  reference_profile.cpp
  closed_loop_source.cpp
  command_source.cpp
  schedule_source.cpp
  surroundings.cpp
  simulation.cpp
  run_output.cpp
  linear_analysis.cpp)
target_include_directories(divesim_sim PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(divesim_sim PUBLIC divesim_scenario divesim_telemetry divesim_physics divesim_control divesim_world
                                  PRIVATE divesim_warnings)
