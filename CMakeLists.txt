cmake_minimum_required(VERSION 3.22)
project(sphfrac LANGUAGES C CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SPHFRAC_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
# Off by default: the portable x86-64 build gives the same bits on every machine. On with
# -DSPHFRAC_NATIVE=ON the compiler may use the building CPU's vector units and fused multiply-add
# (13 % less CPU time on the paper disc here, none at 20,000 particles: docs/performance-notes.md); the results then round
# differently (not bit-identical to the default build, nor between CPUs) and the binary runs only
# on CPUs like the one that built it.
option(SPHFRAC_NATIVE "Compile for the building CPU (-march=native)" OFF)
if(SPHFRAC_NATIVE)
  add_compile_options(-march=native)
endif()
add_compile_options(-Wall -Wextra)
if(SPHFRAC_SANITIZE)
  # No recovery: undefined behaviour fails the test instead of printing a line nobody reads.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CGAL REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)

# libFuzzer targets only (clang; scripts/fuzz.sh), instead of the project.
option(SPHFRAC_FUZZ "Build only the fuzz targets in fuzz/ (needs clang)" OFF)
if(SPHFRAC_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(sim)
add_subdirectory(analysis)
add_subdirectory(study)
add_subdirectory(cli)

# Our own switch: CGAL's CMake config forces BUILD_TESTING off.
option(SPHFRAC_BUILD_TESTS "Build the test suites" ON)
if(SPHFRAC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
