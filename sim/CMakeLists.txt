# The solver library. Sources are found by glob so each physics piece is one file.
file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sphfrac_sim ${SIM_SOURCES})
target_include_directories(sphfrac_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sphfrac_sim PUBLIC Eigen3::Eigen fmt::fmt spdlog::spdlog OpenMP::OpenMP_CXX
                      PRIVATE tomlplusplus::tomlplusplus hdf5::hdf5 nlohmann_json::nlohmann_json PkgConfig::PLPLOT)
target_compile_definitions(sphfrac_sim PUBLIC SPDLOG_FMT_EXTERNAL)

# The commit goes into every output file so results can be traced.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE SPHFRAC_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SPHFRAC_GIT_COMMIT)
  set(SPHFRAC_GIT_COMMIT "unknown")
endif()
# A native build rounds differently (FMA): its files and restart data must say so, so that a
# resume never mixes the two builds.
if(SPHFRAC_NATIVE)
  string(APPEND SPHFRAC_GIT_COMMIT "+native")
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/run.cpp PROPERTIES COMPILE_DEFINITIONS
                            SPHFRAC_GIT_COMMIT="${SPHFRAC_GIT_COMMIT}")
