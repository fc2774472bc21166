# One interface target carries the project's warning set, so third-party headers stay untouched.
add_library(divesim_warnings INTERFACE)
target_compile_options(divesim_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Wunused -Woverloaded-virtual -Wconversion -Wsign-conversion -Wnull-dereference
  -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
option(DIVESIM_WERROR "Treat warnings as errors" OFF)
if(DIVESIM_WERROR)
  target_compile_options(divesim_warnings INTERFACE -Werror)
endif()
