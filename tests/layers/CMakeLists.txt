# No library includes the headers of a library it does not link (check_layers.py says why).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME library_layers_no_upward_include
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR}/libraries)
set_tests_properties(library_layers_no_upward_include PROPERTIES LABELS "unit"
  PASS_REGULAR_EXPRESSION "layers ok")
