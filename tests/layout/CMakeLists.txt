# The tree's structure (cmake/layers.txt, docs/layout.md): every include runs down the
# dependency order, and the check itself catches an upward include.
add_test(NAME layout.include_order
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${UKEMI_SOURCE_DIR})
add_test(NAME layout.check_finds_faults
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.sh)
set_tests_properties(layout.include_order layout.check_finds_faults PROPERTIES LABELS "layout")
# No function in engine/ longer than 80 lines (the run loop is an object: RunLoop).
add_test(NAME layout.engine_functions_short
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/function_length.sh 80 ${UKEMI_SOURCE_DIR}/engine)
add_test(NAME layout.function_length_finds_long
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/function_length_test.sh)
set_tests_properties(layout.engine_functions_short layout.function_length_finds_long
                     PROPERTIES LABELS "layout")
