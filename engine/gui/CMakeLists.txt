# divesim_gui: the interactive window (divesim gui). Built only with DIVESIM_GUI=ON; draws with the
# renderer's GLFW context and scene (one code path with the videos) and runs the simulation live.
add_library(divesim_gui STATIC
  live_session.cpp
  gui_script.cpp
  run_pace.cpp
  view_camera.cpp
  session_scene.cpp
  window_input.cpp
  parameter_panel.cpp
  strip_charts.cpp
  strip_chart_view.cpp
  side_panel.cpp
  panel_picture.cpp
  gui_app.cpp)
target_include_directories(divesim_gui PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(divesim_gui PUBLIC divesim_render divesim_run_video divesim_sim glfw PRIVATE divesim_warnings)
set_target_properties(divesim_gui PROPERTIES POSITION_INDEPENDENT_CODE ON)  # in the divesim-graphics module too
