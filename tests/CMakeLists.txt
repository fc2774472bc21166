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
    # CMake 3.25's discovery script splits every property value at ';', so a test of several labels
    # kept only the first. A file ctest includes after the discovered tests sets the whole list.
    list(LENGTH A_LABELS _label_count)
    if(_label_count GREATER 1)
      set(_labels_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
      file(WRITE "${_labels_file}"
           "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${A_LABELS}\")\nendif()\n")
      set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_labels_file}")
    endif()
  endif()
endfunction()

# The window tests run under a virtual X server (xvfb-run) and are registered only when it is found.
# On CI (environment CI=true) its absence is a configure error, since the suite would silently be
# smaller; elsewhere a warning (scripts/ci-test-census.sh then reports the unregistered tests).
function(divesim_xvfb_missing what)
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "xvfb-run not found on CI (CI=true): ${what} would not be registered "
                        "(apt-get install xvfb xauth)")
  endif()
  message(WARNING "xvfb-run not found: ${what} is built but not run (apt-get install xvfb xauth)")
endfunction()

foreach(dir unit/common unit/model unit/physics unit/control unit/sim unit/world unit/render scenario snapshot gui robustness sweep cli)
  # Tests of pictures need the renderer; the window tests need GLFW too.
  if(dir STREQUAL "unit/render" AND NOT DIVESIM_RENDER)
    continue()
  endif()
  if(dir STREQUAL "gui" AND NOT DIVESIM_GUI)
    continue()
  endif()
  add_subdirectory(${dir})
endforeach()
# libFuzzer programs (clang only; the `asan` preset), not tests: scripts/ci-fuzz.sh runs them.
if(DIVESIM_FUZZ)
  add_subdirectory(fuzz)
endif()
if(DIVESIM_BENCH)
  add_subdirectory(bench)
endif()

# The installed program (scripts/test-install.sh): cmake --install into a temporary prefix, a copy
# of the prefix alone used from another folder, and the .deb built by CPack and inspected.
# Not in sanitizer builds: it traces the program with strace, under which LeakSanitizer cannot run.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME install_and_package COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/test-install.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(install_and_package PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS "install;slurm")
endif()
