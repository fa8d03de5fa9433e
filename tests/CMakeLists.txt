# deal.II-style tests: every tests/<layer>/NAME.cc or NAME.prm with NAME.output is a test; numdiff
# compares with -a 1e-6 -r 1e-8, so each test controls its precision by what it prints.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/frost_test_paths.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/frost_test_paths.h @ONLY)
set(FROST_TEST_INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})

# A test NAME.mpirun=N occupies N cores. Telling ctest so (PROCESSORS) keeps 'ctest -j2' on two
# cores from running a two-rank test next to another test: waiting MPI ranks spin, and the
# oversubscribed runs took several times longer. Call after deal_ii_pickup_tests().
function(frost_mark_mpi_tests)
  get_property(_tests DIRECTORY PROPERTY TESTS)
  foreach(_test ${_tests})
    if(_test MATCHES "mpirun=([0-9]+)")
      set_tests_properties(${_test} PROPERTIES PROCESSORS ${CMAKE_MATCH_1})
    endif()
  endforeach()
endfunction()
foreach(_layer dem physics mpm coupling io scene examples)
  add_subdirectory(${_layer})
endforeach()
