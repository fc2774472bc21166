# Monte Carlo sweeps (docs/sweeps.md): definition and its errors, statistics, records, shards and
# merge byte for byte, thread-count and seed independence, the divesim sweep CLI, and the
# adaptive-vs-fixed comparison on the shipped sweep.
divesim_gtest(test_sweep
  SOURCES test_sweep_definition.cpp test_sweep_statistics.cpp test_sweep_shards.cpp
  LIBS divesim_sweep
  LABELS sweep)

divesim_gtest(test_sweep_cli
  SOURCES test_sweep_cli.cpp
  LIBS divesim_sweep
  LABELS sweep cli)
target_compile_definitions(test_sweep_cli PRIVATE DIVESIM_EXE="$<TARGET_FILE:divesim>")
add_dependencies(test_sweep_cli divesim)

# 160 runs of 600 s (the calm cases of the four adaptive/fixed controllers, all 20 plants), shared by
# its three tests: one process, so they are run once. Not in the sanitizer preset (DIVESIM_SLOW_TESTS).
if(DIVESIM_SLOW_TESTS)
  divesim_gtest(test_shipped_sweep ONE_PROCESS
    SOURCES test_shipped_sweep.cpp
    LIBS divesim_sweep
    TIMEOUT 900
    LABELS sweep slow)
endif()

# The Slurm batch scripts for real: a throwaway single-node cluster (slurm-wlm, munge), a job array
# of 3 shards and the merge job, compared byte for byte with a single run. Skipped (exit 77) without
# the packages or root.
add_test(NAME slurm_job_array
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm/test-local.sh $<TARGET_FILE:divesim>
                 ${PROJECT_SOURCE_DIR}/tests/sweep/data/small_sweep.toml 3)
set_tests_properties(slurm_job_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE
                     LABELS "sweep;slurm" ENVIRONMENT "DIVESIM_DATA_DIR=${DIVESIM_SOURCE_DIR}")

# The envelope figures (envelope_depth.png, envelope_pitch.png): only in builds that render.
if(DIVESIM_RENDER)
  divesim_gtest(test_sweep_figures
    SOURCES test_sweep_figures.cpp
    LIBS divesim_sweep_figures divesim_render_test_support PkgConfig::STB
    LABELS sweep render)
  target_compile_definitions(test_sweep_figures PRIVATE DIVESIM_EXE="$<TARGET_FILE:divesim>")
  add_dependencies(test_sweep_figures divesim)
endif()
