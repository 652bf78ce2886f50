# The stress suite over the degenerate scenes (test_stress.cpp; datasets/README.md,
# "Degenerate scenes").
cstate_add_test(test_stress test_stress.cpp LIBS cstate::graph cstate::contact_io nlohmann_json::nlohmann_json)

# The generator is deterministic: regenerating into the build tree reproduces the committed
# models and manifest byte for byte (and writes nothing else).
find_program(CSTATE_PYTHON3 python3)
if(CSTATE_PYTHON3)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/regenerated")
  add_test(NAME degenerate_generator_is_deterministic
           COMMAND sh -c "rm -rf \"$1\" && \"$2\" \"$3/datasets/tools/make_degenerate.py\" --out \"$1\" --quiet && diff -r \"$1\" \"$3/datasets/degenerate\""
                   sh "${out}" "${CSTATE_PYTHON3}" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(degenerate_generator_is_deterministic PROPERTIES TIMEOUT 300)
else()
  message(STATUS "python3 not found: the test degenerate_generator_is_deterministic is not added")
endif()
