# engine/sim and the actuator model: file formats, scenarios' building blocks, the simulation loop.
divesim_gtest(test_sim
  SOURCES test_toml_reader.cpp test_text_formats.cpp test_actuator.cpp test_telemetry_csv.cpp
          test_atomic_file.cpp test_vehicle_file.cpp test_simulation.cpp test_run_output.cpp
          ../../fuzz/fuzz_difference.cpp
  LIBS divesim_sim
  LABELS unit)
# Closed-loop metrics and metrics.json on synthetic signals.
divesim_gtest(test_metrics SOURCES test_metrics.cpp LIBS divesim_telemetry LABELS unit)
