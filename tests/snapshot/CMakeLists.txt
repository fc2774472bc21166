# Snapshot regression suite (docs/snapshots.md): golden telemetry, metrics and frames of every shipped
# scenario under golden/, compared with stated tolerances; the determinism contract; and the generator that
# regenerates the goldens on purpose (target update-goldens).

# --- Telemetry and metrics: needs only the simulation ---------------------------------------------------
add_library(divesim_snapshot_support STATIC
  snapshot_paths.cpp snapshot_run.cpp tolerance.cpp telemetry_diff.cpp metrics_table.cpp failure_report.cpp)
target_include_directories(divesim_snapshot_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(divesim_snapshot_support PUBLIC divesim_sim PRIVATE divesim_warnings)
target_compile_definitions(divesim_snapshot_support PRIVATE DIVESIM_SOURCE_DIR="${DIVESIM_SOURCE_DIR}"
                                                            DIVESIM_BINARY_DIR="${CMAKE_BINARY_DIR}")

divesim_gtest(test_snapshot_comparators SOURCES test_comparators.cpp LIBS divesim_snapshot_support
              LABELS snapshot)
divesim_gtest(test_snapshot_telemetry SOURCES test_telemetry_goldens.cpp scenario_params.cpp
              LIBS divesim_snapshot_support LABELS snapshot TIMEOUT 240)

# --- Frames: the render module with OSMesa (this directory guards its own image parts) ------------------
if(DIVESIM_RENDER)
  add_library(divesim_snapshot_frames STATIC image_diff.cpp golden_frames.cpp frame_artifacts.cpp)
  target_link_libraries(divesim_snapshot_frames PUBLIC divesim_snapshot_support divesim_render divesim_run_video
                                                PRIVATE PkgConfig::STB divesim_warnings)

  divesim_gtest(test_snapshot_image_diff SOURCES test_image_diff.cpp LIBS divesim_snapshot_frames LABELS snapshot)
  divesim_gtest(test_snapshot_frames SOURCES test_frame_goldens.cpp scenario_params.cpp
                LIBS divesim_snapshot_frames LABELS snapshot render TIMEOUT 240)
  divesim_gtest(test_snapshot_inventory SOURCES test_golden_inventory.cpp LIBS divesim_snapshot_frames
                LABELS snapshot)
  target_compile_definitions(test_snapshot_inventory PRIVATE DIVESIM_SNAPSHOT_FRAMES=1)
  # `divesim render` as a process draws the goldens too (docs/snapshots.md, "The goldens are the CLI's").
  divesim_gtest(test_snapshot_cli_frames SOURCES test_cli_frames.cpp LIBS divesim_snapshot_frames
                LABELS snapshot render cli TIMEOUT 300)
  target_compile_definitions(test_snapshot_cli_frames PRIVATE DIVESIM_EXE="$<TARGET_FILE:divesim>")

  # The deliberate update: `cmake --build <build> --target update-goldens` (scripts/update-goldens.sh wraps it).
  add_executable(divesim_update_goldens update_goldens.cpp)
  target_link_libraries(divesim_update_goldens PRIVATE divesim_snapshot_frames divesim_warnings)
  target_compile_definitions(divesim_update_goldens PRIVATE DIVESIM_SOURCE_DIR="${DIVESIM_SOURCE_DIR}")
  add_custom_target(update-goldens
    COMMAND ${CMAKE_COMMAND} -E env DIVESIM_DATA_DIR=${DIVESIM_SOURCE_DIR} $<TARGET_FILE:divesim_update_goldens>
    DEPENDS divesim_update_goldens
    WORKING_DIRECTORY ${DIVESIM_SOURCE_DIR}
    COMMENT "Regenerating the snapshot goldens in tests/snapshot/golden (review git diff before committing)"
    USES_TERMINAL VERBATIM)
else()
  divesim_gtest(test_snapshot_inventory SOURCES test_golden_inventory.cpp LIBS divesim_snapshot_support
                LABELS snapshot)
endif()
