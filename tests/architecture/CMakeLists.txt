# The layering rules of docs/architecture.md, checked on this build tree's link graph
# (cmake/target_graph.cmake) and on every project #include; and the checker's own tests, which show
# that it fails on each kind of violation.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME architecture.checker_self_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_layering.py)
set_tests_properties(architecture.checker_self_test PROPERTIES LABELS unit)
add_test(NAME architecture.layering
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(architecture.layering PROPERTIES LABELS unit)
