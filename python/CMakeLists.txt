# The Python module divesim (docs/python.md): a package folder python/divesim in the build tree (the
# pure-Python part copied beside the compiled _core), importable with PYTHONPATH=<build>/python, and
# installed into <prefix>/lib/python3/dist-packages, where Debian's python3 looks.
pybind11_add_module(divesim_python MODULE NO_EXTRAS
  module.cpp
  py_controller.cpp
  py_scenario.cpp
  py_telemetry.cpp
  py_simulation.cpp
  py_sweep.cpp)
set_target_properties(divesim_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/divesim)
target_include_directories(divesim_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(divesim_python PRIVATE divesim_sweep divesim_sim divesim_warnings)

set(DIVESIM_PYTHON_FILES __init__.py __init__.pyi _controller.py _env.py _render.py py.typed)
foreach(f ${DIVESIM_PYTHON_FILES})
  configure_file(divesim/${f} ${CMAKE_CURRENT_BINARY_DIR}/divesim/${f} COPYONLY)
  install(FILES divesim/${f} DESTINATION lib/python3/dist-packages/divesim)
endforeach()
install(TARGETS divesim_python LIBRARY DESTINATION lib/python3/dist-packages/divesim)

# The tests (pytest from Debian, python/tests) and the examples (examples/python), one ctest each.
if(DIVESIM_TESTS AND DIVESIM_PYTHON_TESTS)
  set(_pytests run scenario controller simulation threads sweep env examples linearize)
  foreach(t ${_pytests})
    add_test(NAME python_${t}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${t}.py)
    set_tests_properties(python_${t} PROPERTIES LABELS "python" TIMEOUT 300
                         ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};DIVESIM_CLI=$<TARGET_FILE:divesim>;DIVESIM_DATA_DIR=${DIVESIM_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
  if(DIVESIM_RENDER)
    add_test(NAME python_render
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_render.py)
    set_tests_properties(python_render PROPERTIES LABELS "python;render" TIMEOUT 300
                         ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};DIVESIM_CLI=$<TARGET_FILE:divesim>;DIVESIM_DATA_DIR=${DIVESIM_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endif()
endif()
