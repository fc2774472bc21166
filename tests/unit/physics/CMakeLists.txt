# Physics: Bullet configuration, force module vs RK4, contacts, open-loop directions. The vehicle is
# the shipped assets/vehicles/infante.toml (tests/support/infante.hpp, through divesim_scenario).
divesim_gtest(test_physics
  SOURCES
    test_bullet_world.cpp
    test_compensated_wrench.cpp
    test_free_spin.cpp
    test_plant_agreement.cpp
    test_open_loop.cpp
    test_seabed.cpp
    test_lean_dynamics_world.cpp
    test_plant_factory.cpp
    test_thesis_tf_plant.cpp
    test_vehicle_model_plants.cpp
  LIBS divesim_physics divesim_scenario PkgConfig::BULLET
  LABELS unit)
target_include_directories(test_physics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# REMUS 100 (component build-up model) against Fossen's MSS trajectories in tests/data/remus100.
divesim_gtest(test_remus_validation
  SOURCES test_remus_validation.cpp
  LIBS divesim_physics PkgConfig::BULLET
  LABELS unit)
target_include_directories(test_remus_validation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
