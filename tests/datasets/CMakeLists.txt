cstate_add_test(test_datasets test_datasets.cpp LIBS cstate::contact nlohmann_json::nlohmann_json)

# The generator is deterministic: regenerating into the build tree reproduces the committed
# models and manifest byte for byte (and writes nothing else).
# Debian's interpreter first: python3-networkx is installed for it (./dev), and another
# python3 may come first on PATH (pyenv) without it.
find_program(CSTATE_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CSTATE_PYTHON3)
  find_program(CSTATE_PYTHON3 python3)
endif()
if(CSTATE_PYTHON3)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/regenerated")
  add_test(NAME datasets_generator_is_deterministic
           COMMAND sh -c "rm -rf \"$1\" && \"$2\" \"$3/datasets/tools/make_datasets.py\" --out \"$1\" --quiet && diff -r \"$1/models\" \"$3/datasets/models\" && cmp \"$1/manifest.json\" \"$3/datasets/manifest.json\""
                   sh "${out}" "${CSTATE_PYTHON3}" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(datasets_generator_is_deterministic PROPERTIES TIMEOUT 300)
else()
  message(STATUS "python3 not found: the test datasets_generator_is_deterministic is not added")
endif()
