divesim_gtest(test_model
  SOURCES test_hydrodynamics.cpp test_linearization.cpp test_kinematics.cpp test_component_buildup.cpp
  LIBS divesim_model divesim_scenario
  LABELS unit)
