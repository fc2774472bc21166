# Hardening (docs/reliability.md): malformed and physically meaningless inputs, numerical guards, the CLI under
# signals and a failing file system, and the replay of every fuzz seed and saved fuzz crash.
divesim_gtest(test_robustness
  SOURCES test_malformed_inputs.cpp test_numerical_guards.cpp test_fuzz_replay.cpp ../fuzz/fuzz_checks_data.cpp ../fuzz/fuzz_checks_scenario.cpp
          ../fuzz/fuzz_checks_sim.cpp ../fuzz/fuzz_difference.cpp
  LIBS divesim_sim
  LABELS robustness)

divesim_gtest(test_robustness_cli
  SOURCES test_cli_outputs.cpp
  LIBS divesim_sim
  LABELS robustness cli)
target_compile_definitions(test_robustness_cli PRIVATE DIVESIM_EXE="$<TARGET_FILE:divesim>")
add_dependencies(test_robustness_cli divesim)
