# The divesim executable: one small file per command; argument parsing and wiring only.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
