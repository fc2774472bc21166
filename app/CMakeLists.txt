# The divesim executable: one small file per command; argument parsing and wiring only.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
endif()
