# The solver library. Sources are found by glob so each physics piece is one file.
file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sphfrac_sim ${SIM_SOURCES})
target_include_directories(sphfrac_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sphfrac_sim PUBLIC Eigen3::Eigen fmt::fmt spdlog::spdlog sphfrac_openmp
                      PRIVATE tomlplusplus::tomlplusplus hdf5::hdf5 nlohmann_json::nlohmann_json PkgConfig::PLPLOT
                             CGAL::CGAL)  # CGAL only in sim/geometry/{outlines,mesh_shape}.cpp
target_compile_definitions(sphfrac_sim PUBLIC SPDLOG_FMT_EXTERNAL)
# MPI's C API (its C++ bindings are deprecated) and Zoltan: included only by
# sim/parallel/{communicator,partition,frame_file}.cpp, hence PRIVATE.
target_link_libraries(sphfrac_sim PRIVATE MPI::MPI_C trilinos_zoltan)
target_include_directories(sphfrac_sim SYSTEM PRIVATE ${Zoltan_INCLUDE_DIRS})
# The pair filter's kernel loop (Kernel::w_and_dw_over_r_of_squares) selects between computed
# values; GCC turns the selects into vector code only where it may evaluate both sides and assume
# the default rounding, which -ftrapping-math (GCC's default) and -frounding-math (from CGAL's
# interface, which the library links) forbid. The two flags also let GCC inline std::round (in
# PeriodicBox::wrap) and std::floor (the cell index) as SSE2 sequences, exact as the library's.
# Neither changes a value in this file: it includes no CGAL, runs in the default rounding mode and
# reads no floating-point exception flag.
set_source_files_properties(neighbor/cell_list.cpp PROPERTIES COMPILE_OPTIONS "-fno-rounding-math;-fno-trapping-math")
# solver.cpp instantiates every pass of the 2D and the 3D solver; with GCC's default limit on how
# much inlining may grow one file (40 %), the last instantiations lose their Eigen operators to
# out-of-line calls, one a visit (the 3D sphere's step took 9 % more instructions once artificial
# stress came in two forms). Inlining changes no value in the portable build (no fused multiply-add).
# A GCC parameter: clang (the fuzz build) has none such and would warn.
set_source_files_properties(solver.cpp PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:--param=inline-unit-growth=100>")

# The commit goes into every output file so results can be traced (sim/build_id.cmake, at every
# build). A native build rounds differently (FMA): its files and restart data say so ("+native"),
# so that a resume never mixes the two builds.
set(SPHFRAC_BUILD_ID_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/sim/build_id.hpp)
set(SPHFRAC_BUILD_SUFFIX "")
if(SPHFRAC_NATIVE)
  set(SPHFRAC_BUILD_SUFFIX "+native")
endif()
add_custom_target(sphfrac_build_id
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${SPHFRAC_BUILD_ID_HEADER}
                          -DSUFFIX=${SPHFRAC_BUILD_SUFFIX} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_id.cmake
                  BYPRODUCTS ${SPHFRAC_BUILD_ID_HEADER}
                  COMMENT "sphfrac build id")
add_dependencies(sphfrac_sim sphfrac_build_id)
target_include_directories(sphfrac_sim PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
