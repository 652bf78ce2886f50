cstate_add_test(test_cli test_cli.cpp LIBS cstate::kernel)
add_dependencies(test_cli cstate)
target_compile_definitions(test_cli PRIVATE CSTATE_EXE="$<TARGET_FILE:cstate>")
