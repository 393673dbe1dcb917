# Spreading cases over ranks: the one-process semantics (gtest), and the same
# cases under `mpirun -np 2` giving the same bytes as one process (when built with MPI).
tbmdem_add_test_executable(distributed_tests SOURCES case_distribution_test.cpp LIBS tbmdem::distributed)

# The MPI checks run in the Release tree only (no-sanitizer): the sanitizer tree skips them.
if(TBMDEM_WITH_MPI AND NOT TBMDEM_SANITIZE)
  add_executable(distributed_probe distributed_probe.cpp)
  target_link_libraries(distributed_probe PRIVATE tbmdem::distributed tbmdem_build_flags)
  find_program(TBMDEM_MPIRUN NAMES mpirun mpiexec REQUIRED)
  # As root and with more ranks than cores: CI's machine (2 cores, root).
  set(TBMDEM_MPIRUN_FLAGS "--oversubscribe --allow-run-as-root" CACHE STRING "extra mpirun flags of the MPI tests")
  add_test(NAME distributed_two_ranks_equal_one_process
           COMMAND ${CMAKE_COMMAND} -DPROBE=$<TARGET_FILE:distributed_probe> -DMPIRUN=${TBMDEM_MPIRUN}
                   "-DMPIRUN_FLAGS=${TBMDEM_MPIRUN_FLAGS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_ranks.cmake)
  set_tests_properties(distributed_two_ranks_equal_one_process PROPERTIES LABELS "mpi;no-sanitizer" TIMEOUT 120)
endif()

if(TBMDEM_WITH_MPI AND NOT TBMDEM_SANITIZE)
  # The distribution check: a small CFM + coarse-DEM sweep under mpirun -np 2 equals the serial one.
  add_test(NAME distributed_sweep_two_ranks_equal_serial
           COMMAND ${CMAKE_COMMAND} -DTBM=$<TARGET_FILE:tbm> -DMPIRUN=${TBMDEM_MPIRUN}
                   "-DMPIRUN_FLAGS=${TBMDEM_MPIRUN_FLAGS}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sweep_ranks -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_sweep.cmake)
  set_tests_properties(distributed_sweep_two_ranks_equal_serial PROPERTIES LABELS "mpi;no-sanitizer" TIMEOUT 300)
endif()
