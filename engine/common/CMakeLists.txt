# Helpers every layer shares, on the standard library only: atomic output files, input errors with
# their location, number formats, units (header only), "did you mean" suggestions, finding data files
# and files named relative to another, reading text files, JSON values.
add_library(divesim_common STATIC
  atomic_file.cpp
  input_error.cpp
  json_string.cpp
  number_format.cpp
  paths.cpp
  suggest.cpp
  text_file.cpp)
target_include_directories(divesim_common PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_compile_definitions(divesim_common PRIVATE DIVESIM_SOURCE_DIR="${DIVESIM_SOURCE_DIR}")
target_link_libraries(divesim_common PRIVATE divesim_warnings)
