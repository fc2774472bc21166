# The executable as a process: the simulation commands load no graphics library (the renderer and the
# window are in the divesim-graphics module, loaded by render and gui only), and render still works.
add_test(NAME cli_core_loads_no_graphics
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/core_loads_no_graphics.sh $<TARGET_FILE:divesim> ${DIVESIM_SOURCE_DIR}
                 $<BOOL:${DIVESIM_RENDER}> $<BOOL:${DIVESIM_GUI}>)
set_tests_properties(cli_core_loads_no_graphics PROPERTIES LABELS cli TIMEOUT 300)
