# Dependency rule (docs/design.md §3): common <- model <- {physics, control, world} <- scenario <- sim
# <- sweep; telemetry on common; render on telemetry and common and GL only, never Bullet; gui on render
# and sim. model and control use only Eigen and the standard library; physics adds Bullet.
foreach(module model physics control sim render gui)
  if(module STREQUAL "render" AND NOT DIVESIM_RENDER)
    continue()
  endif()
  if(module STREQUAL "gui" AND NOT DIVESIM_GUI)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
