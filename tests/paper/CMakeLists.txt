# Smoke test of paper/run_experiments.py: the cube flat on the table (its 1-PC seed) to depth 1
# into the build tree, the rows checked against hand-derived counts (check_smoke.py); the
# figures too when matplotlib is importable (Debian's python3 first: python3-matplotlib is
# installed for it), else the script skips them and so does the check.
find_program(CSTATE_PAPER_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CSTATE_PAPER_PYTHON3)
  find_program(CSTATE_PAPER_PYTHON3 python3)
endif()
if(CSTATE_PAPER_PYTHON3)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/smoke")
  add_test(NAME paper_run_experiments_smoke
           COMMAND sh -c "rm -rf \"$1\" && \"$2\" \"$3/paper/run_experiments.py\" --cstate \"$4\" --out \"$1\" --pairs cube_on_table --seeds 1 --seed-names flat --max-depth 1 --figure3 cube_on_table:0 --figure4 cube_on_table:0,1 && \"$2\" \"$3/tests/paper/check_smoke.py\" \"$1\""
                   sh "${out}" "${CSTATE_PAPER_PYTHON3}" "${PROJECT_SOURCE_DIR}" "$<TARGET_FILE:cstate>")
  set_tests_properties(paper_run_experiments_smoke PROPERTIES TIMEOUT 120)
else()
  message(STATUS "python3 not found: the test paper_run_experiments_smoke is not added")
endif()
