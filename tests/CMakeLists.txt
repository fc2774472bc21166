# Every GoogleTest executable goes through divesim_gtest so tests find the source tree's assets.
function(divesim_gtest name)
  # ONE_PROCESS: the whole program is one ctest test instead of one per TEST, for suites whose shared
  # set-up (SetUpTestSuite) costs far more than their checks and would otherwise be redone per test.
  cmake_parse_arguments(A "ONE_PROCESS" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 300)
  endif()
  # gtest_discover_tests takes PROPERTIES as a flat list: escape the separators of a multi-label list.
  string(REPLACE ";" "\\;" _labels "${A_LABELS}")
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS} GTest::gtest GTest::gtest_main divesim_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
  target_compile_definitions(${name} PRIVATE DIVESIM_SOURCE_DIR="${DIVESIM_SOURCE_DIR}"
                                             DIVESIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(A_ONE_PROCESS)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "DIVESIM_DATA_DIR=${DIVESIM_SOURCE_DIR}"
                                            TIMEOUT ${A_TIMEOUT} LABELS "${A_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "DIVESIM_DATA_DIR=${DIVESIM_SOURCE_DIR}" TIMEOUT ${A_TIMEOUT} LABELS "${_labels}")
  endif()
endfunction()

foreach(dir unit/common unit/model unit/physics unit/control unit/sim unit/world unit/render scenario snapshot gui robustness sweep)
  # Tests of pictures need the renderer; the window tests need GLFW too.
  if(dir STREQUAL "unit/render" AND NOT DIVESIM_RENDER)
    continue()
  endif()
  if(dir STREQUAL "gui" AND NOT DIVESIM_GUI)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# libFuzzer programs (clang only; the `fuzz` preset), not tests: scripts/ci-fuzz.sh runs them.
if(DIVESIM_FUZZ)
  add_subdirectory(fuzz)
endif()
if(DIVESIM_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
