# The divesim executable (build/<preset>/app/divesim) and, in builds with rendering, the
# divesim-graphics module beside it (app/graphics_module.hpp). A new command is one file in this list
# and one register_<command>(app) line in main.cpp; a command that needs GL goes into the module.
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
  cmd_linearize.cpp
)
target_include_directories(divesim PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(divesim PRIVATE DIVESIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(divesim PRIVATE divesim_sim divesim_sweep CLI11::CLI11 divesim_warnings)

if(DIVESIM_RENDER)
  # --- divesim-graphics: render, gui and the sweep's envelope figures, loaded by divesim with dlopen ----
  # The executable links no GL library; the module carries the renderer, the window and their GL, GLFW
  # and OSMesa dependencies. The module's own sources compile as an object library so they get every
  # usage requirement of the libraries they call; the module is then linked from objects only (those
  # sources and the graphics libraries'), never from the core's static libraries: the core's symbols
  # come from the executable at dlopen time, one copy of each registry and global.
  add_library(divesim_graphics_commands OBJECT graphics_module.cpp cmd_render.cpp compare_render.cpp)
  target_include_directories(divesim_graphics_commands PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(divesim_graphics_commands PRIVATE DIVESIM_VERSION="${PROJECT_VERSION}")
  target_link_libraries(divesim_graphics_commands PRIVATE divesim_render divesim_run_video divesim_sweep_figures CLI11::CLI11
                                                          divesim_warnings)
  set(_graphics_objects $<TARGET_OBJECTS:divesim_graphics_commands> $<TARGET_OBJECTS:divesim_sweep_figures>
                        $<TARGET_OBJECTS:divesim_run_video>
                        $<TARGET_OBJECTS:divesim_render> $<TARGET_OBJECTS:divesim_imgui_gl3>
                        $<TARGET_OBJECTS:divesim_glad>)
  # The libraries of those objects that are not part of the core (the core links none of them).
  set(_graphics_libraries PkgConfig::OSMESA PkgConfig::IMGUI PkgConfig::STB Threads::Threads)
  if(DIVESIM_GUI)
    target_sources(divesim_graphics_commands PRIVATE cmd_gui.cpp)
    target_link_libraries(divesim_graphics_commands PRIVATE divesim_gui)
    list(APPEND _graphics_objects $<TARGET_OBJECTS:divesim_gui>)
    list(APPEND _graphics_libraries glfw)
  endif()
  set_target_properties(divesim_graphics_commands PROPERTIES POSITION_INDEPENDENT_CODE ON)

  add_library(divesim-graphics MODULE ${_graphics_objects})
  target_link_libraries(divesim-graphics PRIVATE ${_graphics_libraries})
  # divesim-graphics.so beside the executable, where divesim looks first.
  set_target_properties(divesim-graphics PROPERTIES PREFIX "" LINKER_LANGUAGE CXX
                                                    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  install(TARGETS divesim-graphics LIBRARY DESTINATION lib/divesim)  # kGraphicsModuleInstallDir

  # The executable exports its symbols for the module (ENABLE_EXPORTS: -rdynamic) and holds every
  # object of the core libraries, not only those its own commands use, so that whatever the module
  # calls is there: one --whole-archive group with each archive once, ahead of the objects (a link
  # option) so no archive was searched before. CMake's WHOLE_ARCHIVE feature would repeat archives
  # where it orders the transitive dependencies, defining their objects twice. The archives stay
  # ordinary link dependencies too (divesim_sim, divesim_sweep above), which relinks on a change.
  target_sources(divesim PRIVATE graphics_loader.cpp)
  set(_core_archives)
  foreach(_lib divesim_common divesim_model divesim_physics divesim_control divesim_world divesim_telemetry
               divesim_scenario divesim_sim divesim_sweep)
    list(APPEND _core_archives $<TARGET_FILE:${_lib}>)
  endforeach()
  list(JOIN _core_archives " " _core_archives)
  target_link_options(divesim PRIVATE "SHELL:-Wl,--whole-archive ${_core_archives} -Wl,--no-whole-archive")
  target_link_libraries(divesim PRIVATE ${CMAKE_DL_LIBS})
  set_target_properties(divesim PROPERTIES ENABLE_EXPORTS ON)
  target_compile_definitions(divesim PRIVATE DIVESIM_HAVE_RENDER=1 $<$<BOOL:${DIVESIM_GUI}>:DIVESIM_HAVE_GUI=1>)
  target_compile_definitions(divesim_graphics_commands PRIVATE $<$<BOOL:${DIVESIM_GUI}>:DIVESIM_HAVE_GUI=1>)
  # Building divesim builds its module: every test that runs divesim can run `divesim render`.
  add_dependencies(divesim divesim-graphics)
endif()
