# graph/analytics/ (Python 3 + networkx): each script on two graphs that `cstate gcr` grows
# here first (the fixture analytics_graphs) and on small graphs the driver writes itself.
# Debian's interpreter first: python3-networkx is installed for it (./dev), and another
# python3 may come first on PATH (pyenv) without it.
find_program(CSTATE_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CSTATE_PYTHON3)
  find_program(CSTATE_PYTHON3 python3)
endif()
if(NOT CSTATE_PYTHON3)
  message(STATUS "python3 not found: the analytics tests are not added")
  return()
endif()

set(dir "${CMAKE_CURRENT_BINARY_DIR}")
set(models "${PROJECT_SOURCE_DIR}/datasets/models")
file(STRINGS "${PROJECT_SOURCE_DIR}/datasets/poses/cube_in_corner.pose" corner_pose LIMIT_COUNT 1)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/datasets/poses/cube_in_corner.pose")

# The cube flat on the table, the whole GCR graph (102 states, about 3 s); the cube in the
# corner to depth 1 (38 states, under 1 s).
add_test(NAME analytics_graph_cube_table
         COMMAND $<TARGET_FILE:cstate> gcr "${models}/cube.off" "${models}/table.off" --seed "q=1,0,0,0 t=0,0,0"
                 -o "${dir}/cube_table.json" --graphml "${dir}/cube_table.graphml")
add_test(NAME analytics_graph_corner
         COMMAND $<TARGET_FILE:cstate> gcr "${models}/cube.off" "${models}/corner.off" --seed "${corner_pose}"
                 --max-depth 1 -o "${dir}/corner_d1.json" --graphml "${dir}/corner_d1.graphml")
set_tests_properties(analytics_graph_cube_table analytics_graph_corner PROPERTIES
                     FIXTURES_SETUP analytics_graphs TIMEOUT 120)

foreach(class Degrees Components Paths Regions Compare BadInput)
  string(TOLOWER "${class}" name)
  add_test(NAME analytics_${name}
           COMMAND "${CSTATE_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_analytics.py"
                   --scripts "${PROJECT_SOURCE_DIR}/graph/analytics"
                   --cube-table "${dir}/cube_table.graphml" --corner "${dir}/corner_d1.graphml" ${class})
  # No __pycache__ written into graph/analytics/ by a test run.
  set_tests_properties(analytics_${name} PROPERTIES FIXTURES_REQUIRED analytics_graphs TIMEOUT 120
                       ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
endforeach()
