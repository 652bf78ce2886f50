# Google Benchmark targets (only with -DCSTATE_BUILD_BENCHMARKS=ON; not part of ctest).
find_package(benchmark REQUIRED)

add_executable(cstate_bench_kernel bench_kernel.cpp)
target_link_libraries(cstate_bench_kernel PRIVATE cstate::kernel benchmark::benchmark cstate_warnings)
target_compile_definitions(cstate_bench_kernel PRIVATE CSTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(cstate_bench_contact bench_contact.cpp)
target_link_libraries(cstate_bench_contact PRIVATE cstate::contact benchmark::benchmark cstate_warnings)
target_compile_definitions(cstate_bench_contact PRIVATE CSTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(cstate_bench_kernel_load bench_kernel_load.cpp)
target_link_libraries(cstate_bench_kernel_load PRIVATE cstate::kernel benchmark::benchmark cstate_warnings)

add_executable(cstate_bench_sampling bench_sampling.cpp)
target_link_libraries(cstate_bench_sampling PRIVATE cstate::contact benchmark::benchmark cstate_warnings)
target_compile_definitions(cstate_bench_sampling PRIVATE CSTATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(cstate_bench_polynomial bench_polynomial.cpp)
target_link_libraries(cstate_bench_polynomial PRIVATE cstate::kernel benchmark::benchmark cstate_warnings)
