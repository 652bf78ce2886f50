include(GoogleTest)

# cstate_add_test(NAME src... [LIBS libs...]): one executable per feature, registered with
# ctest through gtest_discover_tests. Tests find data through CSTATE_SOURCE_DIR.
function(cstate_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main cstate_allocator cstate_warnings)
  target_compile_definitions(${name} PRIVATE CSTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             CSTATE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
endfunction()

add_subdirectory(kernel)
add_subdirectory(contact)
add_subdirectory(contact/io)
add_subdirectory(graph)
add_subdirectory(app)
add_subdirectory(datasets)
add_subdirectory(stress)
add_subdirectory(paper)
