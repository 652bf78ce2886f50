cstate_add_test(test_graph_gcr test_gcr.cpp LIBS cstate::graph cstate::graph_io)
add_subdirectory(analytics)
