# cstate::kernel — exact numbers, rigid motions, polyhedra, non-penetration.
# nef.cpp is the one translation unit that instantiates CGAL Nef_polyhedron_3 (~60 s, 2 GB).
add_library(cstate_kernel
  src/number.cpp
  src/vec3.cpp
  src/rotation.cpp
  src/pose.cpp
  src/polyhedron.cpp
  src/polygon2.cpp
  src/self_intersection.cpp
  src/read_polyhedron.cpp
  src/non_penetration.cpp
  src/polynomial.cpp
  src/surface_relation.cpp
  src/nef.cpp
)
add_library(cstate::kernel ALIAS cstate_kernel)
target_include_directories(cstate_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cstate_kernel PUBLIC CGAL::CGAL PRIVATE Boost::boost cstate_warnings)
