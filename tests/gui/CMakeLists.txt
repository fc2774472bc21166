# The GUI (DIVESIM_GUI builds). The session, script and camera logic need no display; the window test
# runs `divesim gui --script` under a virtual X server (Xvfb) and checks what the run and the screenshot show.
divesim_gtest(test_gui_session
  SOURCES test_live_session.cpp test_gui_script.cpp test_view_camera.cpp
  LIBS divesim_gui
  LABELS gui)
# The cached strip charts and panel draw with GL: an OSMesa context and the renderer tests' telemetry, no display.
divesim_gtest(test_gui_charts
  SOURCES test_strip_chart_view.cpp test_panel_picture.cpp
  LIBS divesim_gui divesim_render_test_support
  LABELS gui)
target_include_directories(test_gui_charts PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/render)

find_program(XVFB_RUN xvfb-run)
add_executable(test_gui_window test_gui_window.cpp)
target_link_libraries(test_gui_window PRIVATE divesim_sim divesim_render_test_support PkgConfig::STB
                                              GTest::gtest GTest::gtest_main divesim_warnings)
target_include_directories(test_gui_window PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/render)
target_compile_definitions(test_gui_window PRIVATE DIVESIM_EXE="$<TARGET_FILE:divesim>"
                                                   DIVESIM_SOURCE_DIR="${DIVESIM_SOURCE_DIR}")
add_dependencies(test_gui_window divesim)
if(XVFB_RUN)
  # One X server for the whole test program; the no-display case unsets DISPLAY for its own child.
  add_test(NAME gui_window_under_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:test_gui_window>)
  set_tests_properties(gui_window_under_xvfb PROPERTIES ENVIRONMENT "DIVESIM_DATA_DIR=${DIVESIM_SOURCE_DIR}"
                       LABELS "gui" TIMEOUT 600)
else()
  divesim_xvfb_missing("the GUI window test (gui_window_under_xvfb)")
endif()
