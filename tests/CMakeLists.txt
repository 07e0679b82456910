include(GoogleTest)

# Fast unit and physics tests: the default suite (ctest with no label filter).
# Tests that expose a known, not yet fixed defect, run apart: `ctest -L known_defect` (see below).
set(SPHFRAC_KNOWN_DEFECT_TESTS CliInterrupt.KillDuringFrameWritesLeavesAReadableFile)
file(GLOB_RECURSE UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(sphfrac_tests ${UNIT_TEST_SOURCES})
target_include_directories(sphfrac_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sphfrac_tests PRIVATE sphfrac_sim sphfrac_analysis sphfrac_study GTest::gtest_main Boost::graph CGAL::CGAL hdf5::hdf5)
target_compile_definitions(sphfrac_tests PRIVATE SPHFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SPHFRAC_BINARY="$<TARGET_FILE:sphfrac>")
add_dependencies(sphfrac_tests sphfrac)
# One OpenMP thread per test: ctest runs them side by side on every core already. The tests that
# compare thread counts set theirs explicitly.
gtest_discover_tests(sphfrac_tests DISCOVERY_TIMEOUT 60 TEST_FILTER -${SPHFRAC_KNOWN_DEFECT_TESTS}
                     PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)

# A kill -9 during a frame's flush leaves, about once in 150 kills, a run file that does not open
# ("truncated file": the superblock's end of file is past the bytes on disk) or that crashes the
# HDF5 reader. The test catches it; until the writer is crash-consistent it would make the default
# suite fail now and then, so it runs on its own: `ctest -L known_defect --repeat until-fail:60`.
add_test(NAME kill_during_frame_writes COMMAND sphfrac_tests --gtest_filter=${SPHFRAC_KNOWN_DEFECT_TESTS})
set_tests_properties(kill_during_frame_writes PROPERTIES LABELS known_defect ENVIRONMENT OMP_NUM_THREADS=1)

# Slow validation runs: `ctest -L validation` (see README).
file(GLOB_RECURSE VALIDATION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
if(VALIDATION_TEST_SOURCES)
  add_executable(sphfrac_validation ${VALIDATION_TEST_SOURCES})
  target_include_directories(sphfrac_validation PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(sphfrac_validation PRIVATE sphfrac_sim sphfrac_analysis GTest::gtest_main)
  target_compile_definitions(sphfrac_validation PRIVATE SPHFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(sphfrac_validation DISCOVERY_TIMEOUT 60 PROPERTIES LABELS validation)
endif()

# The full stability table (a few minutes): `ctest -L stability`; writes build/stability/stability.md.
add_test(NAME stability_table
         COMMAND sphfrac stability ${PROJECT_SOURCE_DIR}/cases/stability/expected.toml -o ${CMAKE_BINARY_DIR}/stability -q)
# One thread: on a loaded two-core machine OpenMP spin-waiting made the 7,850-particle scene 5x slower.
set_tests_properties(stability_table PROPERTIES LABELS stability TIMEOUT 900 ENVIRONMENT OMP_NUM_THREADS=1)
