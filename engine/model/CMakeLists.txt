add_library(divesim_model STATIC
  hydrodynamics.cpp
  kinematics.cpp
  linearization.cpp
  transfer_function.cpp
  loop_margins.cpp
  spheroid.cpp
  cross_flow.cpp
  buildup_forces.cpp
  component_buildup.cpp
  remus100.cpp)
target_include_directories(divesim_model PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(divesim_model PUBLIC Eigen3::Eigen PRIVATE divesim_warnings)
