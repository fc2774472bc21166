# The Python module's dependencies: Debian's python3 (/usr/bin/python3, which sees Debian's NumPy and
# SciPy; a python3 earlier on PATH, e.g. pyenv's, does not) with its headers, and pybind11. On CI
# (environment CI=true) a missing one is a configure error, so the Python tests cannot silently
# vanish; elsewhere the module is left out with a message.
#
# The engine's static libraries are linked into the module, a shared object: with DIVESIM_PYTHON they
# are compiled as position-independent code. -fno-semantic-interposition keeps the code what it is
# in an executable (calls within a library are not routed through the PLT), so the simulation runs
# at the same speed and gives the same bytes.
if(NOT DIVESIM_PYTHON)
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for and tested with")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "DIVESIM_PYTHON: python3-dev or pybind11-dev not found on CI (CI=true); "
                        "scripts/setup-debian.sh installs them")
  endif()
  message(WARNING "DIVESIM_PYTHON: python3-dev or pybind11-dev not found; the Python module is not built "
                  "(scripts/setup-debian.sh installs them)")
  set(DIVESIM_PYTHON OFF)
  return()
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-fno-semantic-interposition)
endif()

# The Python tests need Debian's pytest, NumPy, SciPy and Matplotlib; without them (off CI) they are
# not registered, and the census does not expect the python label.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy, scipy, matplotlib"
                RESULT_VARIABLE _divesim_python_test_modules OUTPUT_QUIET ERROR_QUIET)
if(_divesim_python_test_modules EQUAL 0)
  set(DIVESIM_PYTHON_TESTS ON)
elseif("$ENV{CI}" STREQUAL "true")
  message(FATAL_ERROR "DIVESIM_PYTHON: ${Python3_EXECUTABLE} cannot import pytest, numpy, scipy and matplotlib "
                      "on CI (CI=true); scripts/setup-debian.sh installs them")
else()
  message(WARNING "DIVESIM_PYTHON: ${Python3_EXECUTABLE} cannot import pytest, numpy, scipy and matplotlib; "
                  "the Python tests are not registered")
  set(DIVESIM_PYTHON_TESTS OFF)
endif()
