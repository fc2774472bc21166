# Monte Carlo sweeps (docs/sweeps.md): definition and its errors, statistics, records, shards and
# merge byte for byte, thread-count and seed independence, the divesim sweep CLI, and the
# adaptive-vs-fixed comparison on the shipped sweep.
divesim_gtest(test_sweep
  SOURCES test_sweep_definition.cpp test_sweep_statistics.cpp test_sweep_shards.cpp
  LIBS divesim_sweep
  LABELS sweep)
target_include_directories(test_sweep PRIVATE ${PROJECT_SOURCE_DIR}/tests)

divesim_gtest(test_sweep_cli
  SOURCES test_sweep_cli.cpp
  LIBS divesim_sweep
  LABELS sweep cli)
target_include_directories(test_sweep_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_sweep_cli PRIVATE DIVESIM_EXE="$<TARGET_FILE:divesim>")
add_dependencies(test_sweep_cli divesim)

# 160 runs of 600 s (the calm cases of the four adaptive/fixed controllers, all 20 plants).
divesim_gtest(test_shipped_sweep
  SOURCES test_shipped_sweep.cpp
  LIBS divesim_sweep
  TIMEOUT 900
  LABELS sweep slow)
target_include_directories(test_shipped_sweep PRIVATE ${PROJECT_SOURCE_DIR}/tests)
