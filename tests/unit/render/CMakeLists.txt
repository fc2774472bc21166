# Renderer tests: OSMesa needs no X server. Frame, HUD and plot tests leave their pictures in
# build/<preset>/test_artifacts/render/ for a person to look at.
add_library(divesim_render_test_support STATIC
  synthetic_telemetry.cpp gl_test_context.cpp image_analysis.cpp ffprobe.cpp)
target_link_libraries(divesim_render_test_support PUBLIC divesim_render PRIVATE divesim_warnings)
target_compile_definitions(divesim_render_test_support PRIVATE DIVESIM_BINARY_DIR="${CMAKE_BINARY_DIR}")

divesim_gtest(test_render_maths SOURCES test_render_maths.cpp LIBS divesim_render_test_support LABELS render)
divesim_gtest(test_render_frames SOURCES test_frame_content.cpp LIBS divesim_render_test_support LABELS render
              TIMEOUT 600)
divesim_gtest(test_render_video SOURCES test_video.cpp LIBS divesim_render_test_support LABELS render TIMEOUT 600)
divesim_gtest(test_render_plots SOURCES test_plots.cpp LIBS divesim_render_test_support PkgConfig::STB
              LABELS render TIMEOUT 600)
