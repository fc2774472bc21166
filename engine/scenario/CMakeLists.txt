# The scenario and vehicle file formats: the checked TOML reader and the writer, one file per
# section, the Scenario structs they fill, and the shipped scenarios by name.
add_library(divesim_scenario STATIC
  toml_reader.cpp
  toml_writer.cpp
  vehicle_file.cpp
  vehicle_file_writer.cpp
  vehicle_shape.cpp
  scenario_file.cpp
  scenario_vehicle.cpp
  scenario_physics.cpp
  scenario_initial.cpp
  scenario_actuators.cpp
  scenario_schedule.cpp
  scenario_control.cpp
  scenario_reference.cpp
  scenario_environment.cpp
  scenario_sensors.cpp
  scenario_uncertainty.cpp
  scenario_disturbance_checks.cpp
  shipped_scenarios.cpp)
target_include_directories(divesim_scenario PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(divesim_scenario
  PUBLIC divesim_common divesim_model divesim_control divesim_physics divesim_world
         Eigen3::Eigen tomlplusplus::tomlplusplus
  PRIVATE divesim_warnings)
