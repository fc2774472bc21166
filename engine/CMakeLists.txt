# One folder per job, one CMake target per folder, dependencies one way (docs/design.md §3):
#   common <- model <- {physics, control, world} <- scenario <- sim <- sweep
#   telemetry <- common;  render <- {telemetry, common};  gui <- {render, sim}
add_subdirectory(common)
add_subdirectory(model)
add_subdirectory(physics)
add_subdirectory(control)
add_subdirectory(world)
add_subdirectory(telemetry)
add_subdirectory(scenario)
add_subdirectory(sim)
add_subdirectory(sweep)
if(DIVESIM_RENDER)
  add_subdirectory(render)
endif()
if(DIVESIM_GUI)
  add_subdirectory(gui)
endif()
