# Scenario files end to end: error paths, the shipped scenarios (thesis chapter 2), the divesim CLI.
divesim_gtest(test_scenarios
  SOURCES test_scenario_errors.cpp test_shipped_scenarios.cpp ../fuzz/fuzz_difference.cpp
  LIBS divesim_sim
  LABELS scenario)

divesim_gtest(test_cli
  SOURCES test_cli.cpp
  LIBS divesim_sim
  LABELS scenario cli)
target_compile_definitions(test_cli PRIVATE DIVESIM_EXE="$<TARGET_FILE:divesim>")
if(DIVESIM_RENDER)  # divesim render is part of this build: check its run files too
  target_compile_definitions(test_cli PRIVATE DIVESIM_TEST_RENDER=1)
endif()
add_dependencies(test_cli divesim)

# Closed loop: the issue-3 scenarios against the bands of docs/model.md, [control]/[reference] errors.
divesim_gtest(test_closed_loop
  SOURCES test_closed_loop_scenarios.cpp
  LIBS divesim_sim
  TIMEOUT 600
  LABELS scenario control)

divesim_gtest(test_closed_loop_cli
  SOURCES test_closed_loop_cli.cpp
  LIBS divesim_scenario divesim_telemetry
  LABELS scenario cli control)
target_compile_definitions(test_closed_loop_cli PRIVATE DIVESIM_EXE="$<TARGET_FILE:divesim>")
add_dependencies(test_closed_loop_cli divesim)

# REMUS 100 scenarios: the MSS references through the Simulation, closed-loop depth steps, the
# component_buildup vehicle file and its family-specific scenario keys.
divesim_gtest(test_remus_scenarios
  SOURCES test_remus_scenarios.cpp
  LIBS divesim_sim
  TIMEOUT 600
  LABELS scenario remus)

# divesim linearize: the trim, transfer functions and margins in linearization.json.
divesim_gtest(test_linearize_cli
  SOURCES test_linearize_cli.cpp
  LIBS divesim_sim
  LABELS scenario cli)
target_compile_definitions(test_linearize_cli PRIVATE DIVESIM_EXE="$<TARGET_FILE:divesim>")
if(DIVESIM_RENDER)
  target_compile_definitions(test_linearize_cli PRIVATE DIVESIM_TEST_RENDER=1)
endif()
add_dependencies(test_linearize_cli divesim)
