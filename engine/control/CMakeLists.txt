# Controllers and the actuator model: Eigen, the standard library and divesim_common (design.md §3),
# plus fuzzylite (kept out of the public headers) for the fuzzy rule base.
add_library(divesim_control STATIC
  actuator.cpp
  backstepping.cpp
  backstepping_adaptive.cpp
  cascade.cpp
  fuzzy_depth.cpp
  fuzzy_fast_inference.cpp
  lyapunov.cpp
  mrac_lyapunov.cpp
  mrac_mit.cpp
  parameter_table.cpp
  pitch_command_limit.cpp
  pitch_model.cpp
  pitch_pid.cpp
  pitch_pid_law.cpp
  pid_depth.cpp
  pid_loops.cpp
  registry.cpp
  second_order_filter.cpp
  speed_hold.cpp
  speed_schedule.cpp
)
target_include_directories(divesim_control PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(divesim_control PUBLIC Eigen3::Eigen divesim_common divesim_model PRIVATE PkgConfig::FUZZYLITE divesim_warnings)
