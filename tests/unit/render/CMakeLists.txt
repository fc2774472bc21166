# Renderer tests: OSMesa needs no X server. Frame, HUD and plot tests leave their pictures in
# build/<preset>/test_artifacts/render/ for a person to look at.
add_library(divesim_render_test_support STATIC
  synthetic_telemetry.cpp gl_test_context.cpp image_analysis.cpp ffprobe.cpp)
target_link_libraries(divesim_render_test_support PUBLIC divesim_render PRIVATE PkgConfig::STB divesim_warnings)
target_compile_definitions(divesim_render_test_support PRIVATE DIVESIM_BINARY_DIR="${CMAKE_BINARY_DIR}")

divesim_gtest(test_render_maths SOURCES test_render_maths.cpp LIBS divesim_render_test_support divesim_sim LABELS render)
divesim_gtest(test_render_frames SOURCES test_frame_content.cpp LIBS divesim_render_test_support LABELS render
              TIMEOUT 600)
divesim_gtest(test_torpedo_mesh SOURCES test_torpedo_mesh.cpp LIBS divesim_render_test_support divesim_scenario
              LABELS render)
divesim_gtest(test_render_video SOURCES test_video.cpp LIBS divesim_render_test_support LABELS render TIMEOUT 600)
divesim_gtest(test_render_plots SOURCES test_plots.cpp LIBS divesim_render_test_support divesim_sim PkgConfig::STB
              LABELS render TIMEOUT 600)

# The GLFW window path, only in GUI builds: run under a virtual X server so it needs no desktop.
if(DIVESIM_GUI)
  find_program(XVFB_RUN xvfb-run)
  add_executable(test_render_window test_window.cpp)
  target_link_libraries(test_render_window PRIVATE divesim_render_test_support GTest::gtest GTest::gtest_main
                                                   divesim_warnings)
  if(XVFB_RUN)
    add_test(NAME render_window_under_xvfb
             COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24" $<TARGET_FILE:test_render_window>)
    set_tests_properties(render_window_under_xvfb PROPERTIES ENVIRONMENT "DIVESIM_DATA_DIR=${DIVESIM_SOURCE_DIR}"
                         LABELS "render;gui" TIMEOUT 300)
  else()
    divesim_xvfb_missing("the GLFW window test (render_window_under_xvfb)")
  endif()
endif()

# SIGINT/SIGTERM during `divesim render` (the executable, run as a shell job would be).
divesim_gtest(test_render_interrupt SOURCES test_render_interrupt.cpp LIBS divesim_render_test_support divesim_sim
              LABELS "render;cli" TIMEOUT 300)
target_compile_definitions(test_render_interrupt PRIVATE DIVESIM_EXE="$<TARGET_FILE:divesim>")
add_dependencies(test_render_interrupt divesim)

# The sea surface follows the physics' waves (needs sim's wave field for the reference values).
divesim_gtest(test_render_waves SOURCES test_wave_surface.cpp LIBS divesim_render_test_support divesim_sim
              LABELS render TIMEOUT 300)

# A comparison's frames and figures (`divesim compare --render`), and the command itself: the video's
# facts (ffprobe) and its frames' vehicles.
divesim_gtest(test_render_fleet SOURCES test_fleet.cpp LIBS divesim_render_test_support PkgConfig::STB
              LABELS render TIMEOUT 300)
divesim_gtest(test_compare_render SOURCES test_compare_render.cpp LIBS divesim_render_test_support divesim_sim
              PkgConfig::STB LABELS "render;cli" TIMEOUT 300)
target_compile_definitions(test_compare_render PRIVATE DIVESIM_EXE="$<TARGET_FILE:divesim>")
add_dependencies(test_compare_render divesim)
