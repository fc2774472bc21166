# Dependency rule (design.md §3): model and control use only Eigen and the standard library;
# physics adds Bullet; sim adds toml++; render uses sim's data types and GL, never Bullet.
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
