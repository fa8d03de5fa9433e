# deal.II-style tests: every tests/<layer>/NAME.cc or NAME.prm with NAME.output is a test; numdiff
# compares with -a 1e-6 -r 1e-8, so each test controls its precision by what it prints.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/frost_test_paths.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/frost_test_paths.h @ONLY)
set(FROST_TEST_INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
foreach(_layer dem physics mpm coupling io scene)
  add_subdirectory(${_layer})
endforeach()
