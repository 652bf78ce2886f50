# Google Benchmark targets (only with -DCSTATE_BUILD_BENCHMARKS=ON; not part of ctest).
find_package(benchmark REQUIRED)

add_executable(cstate_bench_kernel bench_kernel.cpp)
target_link_libraries(cstate_bench_kernel PRIVATE cstate::kernel benchmark::benchmark cstate_allocator cstate_warnings)
target_compile_definitions(cstate_bench_kernel PRIVATE CSTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(cstate_bench_contact bench_contact.cpp)
target_link_libraries(cstate_bench_contact PRIVATE cstate::contact benchmark::benchmark cstate_allocator cstate_warnings)
target_compile_definitions(cstate_bench_contact PRIVATE CSTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(cstate_bench_kernel_load bench_kernel_load.cpp)
target_link_libraries(cstate_bench_kernel_load PRIVATE cstate::kernel benchmark::benchmark cstate_allocator cstate_warnings)

add_executable(cstate_bench_sampling bench_sampling.cpp)
target_link_libraries(cstate_bench_sampling PRIVATE cstate::contact benchmark::benchmark cstate_allocator cstate_warnings)
target_compile_definitions(cstate_bench_sampling PRIVATE CSTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(cstate_bench_polynomial bench_polynomial.cpp)
target_link_libraries(cstate_bench_polynomial PRIVATE cstate::kernel benchmark::benchmark cstate_allocator cstate_warnings)

# Motions: certify per segment (side by side with FCL's continuousCollide when FCL is
# found), relax per hypothesis. FCL (Debian libfcl-dev, installed by `./dev bench`) is a peer
# for these benchmarks only, never a dependency of the libraries or the tests.
add_executable(cstate_bench_motion bench_motion.cpp)
target_link_libraries(cstate_bench_motion PRIVATE cstate::contact benchmark::benchmark cstate_allocator cstate_warnings)
target_compile_definitions(cstate_bench_motion PRIVATE CSTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# fcl's config needs the Eigen3::Eigen target; CGAL's FindEigen3 module (on the module path)
# does not define it, so ask Eigen's own package config first.
find_package(Eigen3 3.3 QUIET NO_MODULE)
find_package(fcl 0.7 QUIET)
if(fcl_FOUND)
  target_link_libraries(cstate_bench_motion PRIVATE fcl)
  target_compile_definitions(cstate_bench_motion PRIVATE CSTATE_HAVE_FCL=1)
else()
  message(STATUS "FCL (libfcl-dev) not found: cstate_bench_motion skips its FCL continuousCollide benchmarks")
endif()

# GCR growth per node (1-, 2-, 3-PC seeds), split into pruning, motion search and joining.
add_executable(cstate_bench_gcr bench_gcr.cpp)
target_link_libraries(cstate_bench_gcr PRIVATE cstate::graph benchmark::benchmark cstate_allocator cstate_warnings)
target_compile_definitions(cstate_bench_gcr PRIVATE CSTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
