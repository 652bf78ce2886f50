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
