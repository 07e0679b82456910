# libFuzzer targets for the scene parser and the snapshot readers (scripts/fuzz.sh runs them).
# Configured instead of the rest of the project when SPHFRAC_FUZZ is on; each target compiles the
# few sources it exercises, instrumented, so the fuzz build stays small.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SPHFRAC_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# Keeps each scene input fast: the fuzzer finds valid 1e8-particle scenes that take seconds to fill.
set(SCENE_SOURCES ${PROJECT_SOURCE_DIR}/sim/scene/scene_toml.cpp ${PROJECT_SOURCE_DIR}/sim/geometry/lattice.cpp
                  ${PROJECT_SOURCE_DIR}/sim/geometry/shapes.cpp ${PROJECT_SOURCE_DIR}/sim/geometry/outlines.cpp
                  ${PROJECT_SOURCE_DIR}/sim/geometry/mesh_shape.cpp ${PROJECT_SOURCE_DIR}/sim/scene/plausibility.cpp)
add_executable(fuzz_scene fuzz_scene.cpp ${SCENE_SOURCES})
target_compile_definitions(fuzz_scene PRIVATE SPHFRAC_MAX_PARTICLES=2e5)
target_link_libraries(fuzz_scene PRIVATE tomlplusplus::tomlplusplus fmt::fmt Eigen3::Eigen CGAL::CGAL)

foreach(format csv lammps hdf5)
  add_executable(fuzz_${format} fuzz_particles.cpp ${PROJECT_SOURCE_DIR}/analysis/io/read_particles.cpp)
  string(TOUPPER ${format} FORMAT)
  target_compile_definitions(fuzz_${format} PRIVATE SPHFRAC_FUZZ_FORMAT_${FORMAT})
  target_link_libraries(fuzz_${format} PRIVATE fmt::fmt Eigen3::Eigen hdf5::hdf5)
endforeach()

set(FUZZ_TARGETS fuzz_scene fuzz_csv fuzz_lammps fuzz_hdf5)
foreach(t ${FUZZ_TARGETS})
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${t} PRIVATE ${FUZZ_FLAGS})
  target_link_options(${t} PRIVATE ${FUZZ_FLAGS})
endforeach()

# Writes valid run files (sphfrac's own writer) as seeds for fuzz_hdf5; not instrumented.
add_executable(fuzz_make_seeds make_seeds.cpp ${PROJECT_SOURCE_DIR}/sim/io/run_writer.cpp
                               ${PROJECT_SOURCE_DIR}/sim/io/xdmf_writer.cpp ${PROJECT_SOURCE_DIR}/sim/io/durable_file.cpp
                               ${PROJECT_SOURCE_DIR}/sim/io/h5_file_writer.cpp)
target_include_directories(fuzz_make_seeds PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(fuzz_make_seeds PRIVATE SPDLOG_FMT_EXTERNAL)
target_link_libraries(fuzz_make_seeds PRIVATE fmt::fmt spdlog::spdlog hdf5::hdf5)
