# The divesim executable (build/<preset>/app/divesim). A new command is one file in this list and
# one register_<command>(app) line in main.cpp.
add_executable(divesim
  main.cpp
  cli_support.cpp
  interrupt.cpp
  simulate.cpp
  cmd_run.cpp
  cmd_scenarios.cpp
  cmd_compare.cpp
  cmd_controllers.cpp
  metrics_report.cpp
  cmd_sweep.cpp
)
target_include_directories(divesim PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(divesim PRIVATE DIVESIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(divesim PRIVATE divesim_sim divesim_sweep CLI11::CLI11 divesim_warnings)
if(DIVESIM_RENDER)  # divesim render: OSMesa video and figures
  target_sources(divesim PRIVATE cmd_render.cpp)
  target_link_libraries(divesim PRIVATE divesim_render divesim_sweep_figures)  # + sweep's envelope figures
  target_compile_definitions(divesim PRIVATE DIVESIM_HAVE_RENDER=1)
endif()
if(DIVESIM_GUI)  # divesim gui: the live window
  target_sources(divesim PRIVATE cmd_gui.cpp)
  target_link_libraries(divesim PRIVATE divesim_gui)
  target_compile_definitions(divesim PRIVATE DIVESIM_HAVE_GUI=1)
endif()
