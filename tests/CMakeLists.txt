include(GoogleTest)

# Fast unit and physics tests: the default suite (ctest with no label filter). Long versions of
# some of them run apart, under their own labels (below).
file(GLOB_RECURSE UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(sphfrac_tests ${UNIT_TEST_SOURCES})
target_include_directories(sphfrac_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sphfrac_tests PRIVATE sphfrac_sim sphfrac_analysis sphfrac_study GTest::gtest_main Boost::graph CGAL::CGAL hdf5::hdf5)
target_compile_definitions(sphfrac_tests PRIVATE SPHFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SPHFRAC_BINARY="$<TARGET_FILE:sphfrac>")
add_dependencies(sphfrac_tests sphfrac)
# One OpenMP thread per test: ctest runs them side by side on every core already. The tests that
# compare thread counts set theirs explicitly.
gtest_discover_tests(sphfrac_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)

# kill -9 at 1,000 random moments of runs writing a frame every few steps (the default suite makes
# 8): every run left must read, with no reader crash. About 20 minutes: `ctest -L kill_long`.
add_test(NAME kill_during_frame_writes_long
         COMMAND sphfrac_tests --gtest_filter=CliInterrupt.KillDuringFrameWritesLeavesAReadableFile)
set_tests_properties(kill_during_frame_writes_long PROPERTIES LABELS kill_long TIMEOUT 7200
                     ENVIRONMENT "OMP_NUM_THREADS=1;SPHFRAC_KILL_TRIALS=1000")

# Eight runs at once, each into its own folder, each equal to the same run made alone (the default
# suite runs two): `ctest -L load`.
add_test(NAME concurrent_runs_8 COMMAND sphfrac_tests --gtest_filter=CliConcurrent.RunsAtOnceEqualTheRunAlone)
set_tests_properties(concurrent_runs_8 PROPERTIES LABELS load TIMEOUT 1800
                     ENVIRONMENT "OMP_NUM_THREADS=2;SPHFRAC_CONCURRENT_RUNS=8;SPHFRAC_CONCURRENT_PARTICLES=2029")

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

# ParaView's XDMF reader opens a run's index (when pvbatch is installed: Debian's paraview and
# python3-paraview): `ctest -L paraview`.
find_program(SPHFRAC_PVBATCH pvbatch)
if(SPHFRAC_PVBATCH)
  add_test(NAME paraview_reads_the_xdmf
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview/read_xdmf.sh $<TARGET_FILE:sphfrac> ${SPHFRAC_PVBATCH}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(paraview_reads_the_xdmf PROPERTIES LABELS paraview TIMEOUT 300)
endif()

# The parallel module (sim/parallel/) on several processes: one program, started by mpirun on N
# ranks or alone (the one-rank fallback). OpenMPI refuses to run as root without the flag, and the
# 2 cores here need --oversubscribe for 3 and 4 ranks.
file(GLOB PARALLEL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parallel/*.cpp)
add_executable(sphfrac_parallel_tests ${PARALLEL_TEST_SOURCES})
target_include_directories(sphfrac_parallel_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sphfrac_parallel_tests PRIVATE sphfrac_sim GTest::gtest)
target_compile_definitions(sphfrac_parallel_tests PRIVATE SPHFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME parallel_one_rank COMMAND sphfrac_parallel_tests)
set_tests_properties(parallel_one_rank PROPERTIES LABELS unit TIMEOUT 120 ENVIRONMENT OMP_NUM_THREADS=1)
foreach(ranks 2 3 4)
  add_test(NAME parallel_${ranks}_ranks
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe --allow-run-as-root
                   ${MPIEXEC_PREFLAGS} $<TARGET_FILE:sphfrac_parallel_tests> ${MPIEXEC_POSTFLAGS})
  # Two ranks in the default suite (and so in CI and under ASan); 3 and 4: `ctest -L mpi`.
  if(ranks EQUAL 2)
    set(parallel_labels "unit;mpi")
  else()
    set(parallel_labels mpi)
  endif()
  # Under ASan (scripts/test-sanitize.sh) OpenMPI's leaks are suppressed by library name
  # (scripts/lsan.supp), which needs whole stacks: the slow unwinder (about 10 s instead of 1),
  # appended with ":" (path_list_append), the separator ASAN_OPTIONS uses.
  set_tests_properties(parallel_${ranks}_ranks PROPERTIES LABELS "${parallel_labels}" TIMEOUT 300
                       ENVIRONMENT OMP_NUM_THREADS=1
                       ENVIRONMENT_MODIFICATION ASAN_OPTIONS=path_list_append:fast_unwind_on_malloc=0)
endforeach()

# `sphfrac run` under mpirun through the command line (tests/parallel/mpi_cli_test.sh): every frame
# file equal to the run alone (the disc on 2 processes in the default suite; 3 and 4, the 3D sphere,
# resuming across process counts and a killed process: `ctest -L mpi`).
set(MPI_CLI_TEST bash ${CMAKE_CURRENT_SOURCE_DIR}/parallel/mpi_cli_test.sh $<TARGET_FILE:sphfrac>
    ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR})
add_test(NAME mpi_cli_disc_2 COMMAND ${MPI_CLI_TEST} same 2)
add_test(NAME mpi_cli_disc_1_3_4 COMMAND ${MPI_CLI_TEST} same 1 3 4 2x2)
add_test(NAME mpi_cli_sphere COMMAND ${MPI_CLI_TEST} sphere 1 2 3 4)
add_test(NAME mpi_cli_more_processes_than_particles COMMAND ${MPI_CLI_TEST} tiny 6)
add_test(NAME mpi_cli_periodic_2 COMMAND ${MPI_CLI_TEST} periodic 2)
add_test(NAME mpi_cli_periodic_3_4 COMMAND ${MPI_CLI_TEST} periodic 3 4)
add_test(NAME mpi_cli_spinning_disc COMMAND ${MPI_CLI_TEST} spin 2 3 4)
add_test(NAME mpi_cli_resume COMMAND ${MPI_CLI_TEST} resume)
add_test(NAME mpi_cli_killed_process COMMAND ${MPI_CLI_TEST} kill)
add_test(NAME mpi_cli_health_stop COMMAND ${MPI_CLI_TEST} health)
set_tests_properties(mpi_cli_disc_2 mpi_cli_periodic_2 PROPERTIES LABELS "unit;mpi" TIMEOUT 600)
set_tests_properties(mpi_cli_disc_1_3_4 mpi_cli_sphere mpi_cli_more_processes_than_particles mpi_cli_resume
                     mpi_cli_killed_process mpi_cli_health_stop mpi_cli_periodic_3_4 mpi_cli_spinning_disc
                     PROPERTIES LABELS mpi TIMEOUT 900)
# The killed-process test finds the run's processes by their command line: alone, not beside the
# other runs of the same test.
set_tests_properties(mpi_cli_killed_process PROPERTIES RUN_SERIAL TRUE)
# Under ASan, whole stacks for OpenMPI's suppressed leaks, as for parallel_N_ranks above.
set_tests_properties(mpi_cli_disc_2 mpi_cli_disc_1_3_4 mpi_cli_sphere mpi_cli_more_processes_than_particles
                     mpi_cli_resume mpi_cli_killed_process mpi_cli_health_stop mpi_cli_periodic_2
                     mpi_cli_periodic_3_4 mpi_cli_spinning_disc PROPERTIES ENVIRONMENT_MODIFICATION ASAN_OPTIONS=path_list_append:fast_unwind_on_malloc=0)
