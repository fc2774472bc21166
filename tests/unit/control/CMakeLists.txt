# Controllers on their own: tables and filters, the fuzzy rule base, and each controller in closed
# loop on the linearised INFANTE dive plane (dive_plane_rig.hpp).
divesim_gtest(test_control
  SOURCES
    test_tables_filters.cpp
    test_fuzzy_depth.cpp
    test_mrac.cpp
    test_backstepping.cpp
    test_pid.cpp
    test_cascade_registry.cpp
    test_speed_hold.cpp
    test_pid_loops.cpp
  LIBS divesim_control divesim_scenario divesim_model
  LABELS unit control)
target_include_directories(test_control PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
