# Two libraries, so that what only reads and writes files never links the physics:
#   divesim_sim_data  paths, the checked TOML reader/writer, vehicle files, telemetry + CSV, atomic
#                     outputs (the renderer and `render --from telemetry.csv` need only this);
#   divesim_sim       scenarios, command sources and the simulation loop (adds physics and control).
add_library(divesim_sim_data STATIC
  paths.cpp
  input_error.cpp
  number_format.cpp
  suggest.cpp
  toml_reader.cpp
  toml_writer.cpp
  vehicle_file.cpp
  telemetry_csv.cpp
  metrics.cpp
  run_summary.cpp
  atomic_file.cpp)
target_include_directories(divesim_sim_data PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_compile_definitions(divesim_sim_data PRIVATE DIVESIM_SOURCE_DIR="${DIVESIM_SOURCE_DIR}")
target_link_libraries(divesim_sim_data PUBLIC divesim_model Eigen3::Eigen tomlplusplus::tomlplusplus
                                       PRIVATE divesim_warnings)

add_library(divesim_sim STATIC
  scenario_file.cpp
  scenario_vehicle.cpp
  scenario_physics.cpp
  scenario_initial.cpp
  scenario_actuators.cpp
  scenario_schedule.cpp
  scenario_control.cpp
  scenario_reference.cpp
  reference_profile.cpp
  closed_loop_source.cpp
  scenario_environment.cpp
  scenario_sensors.cpp
  scenario_uncertainty.cpp
  scenario_disturbance_checks.cpp
  surroundings.cpp
  command_source.cpp
  schedule_source.cpp
  simulation.cpp)
target_link_libraries(divesim_sim PUBLIC divesim_sim_data divesim_physics divesim_control divesim_env
                                  PRIVATE divesim_warnings)

# Monte Carlo sweeps (`divesim sweep`, docs/sweeps.md): definition, runs on std::threads, per-run
# records, summary and envelopes, shards and their merge.
add_library(divesim_sweep STATIC
  sweep_definition.cpp
  sweep_plan.cpp
  sweep_run.cpp
  sweep_records.cpp
  sweep_summary.cpp
  sweep_output.cpp)
target_link_libraries(divesim_sweep PUBLIC divesim_sim Threads::Threads PRIVATE divesim_warnings)

# Currents, waves, sensors, estimators and model uncertainty (their own target, pure maths).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/env/CMakeLists.txt)
  add_subdirectory(env)
endif()
