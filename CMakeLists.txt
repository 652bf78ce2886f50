cmake_minimum_required(VERSION 3.25)
project(cstate VERSION 0.1.0 LANGUAGES CXX)

# Release unless the caller asks otherwise (single-config generators only).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CSTATE_BUILD_TESTS "Build the test suite" ON)
option(CSTATE_BUILD_BENCHMARKS "Build the Google Benchmark targets (not part of the test run)" OFF)

# All dependencies come from Debian packages (see README.md, Quick start).
# CGAL's CMake adds -frounding-math and CGAL_USE_GMPXX=1 to every target that links CGAL::CGAL;
# every translation unit of cstate links through cstate::kernel so that Epeck's exact type is
# the same (mpq_class) everywhere.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)  # disjoint sets, matching, contact state graphs
# Eigen (libeigen3-dev, installed by ./dev) is found here once [4]'s proposers use it.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)

# The allocator of cstate's programs (the cstate command, the tests, the benchmarks), never
# of its libraries: a program that links the libraries keeps its own. Exact arithmetic
# allocates constantly (every GMP number, every polynomial in σ of the path certifier), and
# with glibc's malloc about 40 % of a GCR growth's instructions were malloc and free;
# mimalloc (Debian libmimalloc-dev), which replaces malloc for the whole process, makes
# growth about 20 % faster (README.md, after the Quick start). CSTATE_MALLOC=system keeps glibc's.
set(CSTATE_MALLOC "mimalloc" CACHE STRING "Allocator of cstate's programs: mimalloc or system")
set_property(CACHE CSTATE_MALLOC PROPERTY STRINGS mimalloc system)
add_library(cstate_allocator INTERFACE)
if(CSTATE_MALLOC STREQUAL "mimalloc")
  find_package(mimalloc 2.0 REQUIRED)
  # Linked without --as-needed: the programs call no mimalloc function by name, and the
  # library must stay in the list so that its malloc comes before glibc's.
  target_link_libraries(cstate_allocator INTERFACE "-Wl,--push-state,--no-as-needed" mimalloc "-Wl,--pop-state")
elseif(NOT CSTATE_MALLOC STREQUAL "system")
  message(FATAL_ERROR "CSTATE_MALLOC must be mimalloc or system, not '${CSTATE_MALLOC}'")
endif()

# Warnings for our own code; never -ffast-math (exactness contract).
add_library(cstate_warnings INTERFACE)
target_compile_options(cstate_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)

add_subdirectory(kernel)
add_subdirectory(contact)
add_subdirectory(graph)
add_subdirectory(app)

if(CSTATE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(CSTATE_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
