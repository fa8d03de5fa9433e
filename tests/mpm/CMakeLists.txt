# The MPM layer: grid, material points and the steps of the scheme.
set(TEST_LIBRARIES frost-lib)
set(TEST_TARGET frost)
include_directories(${FROST_TEST_INCLUDES} ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_SOURCE_DIR}/contrib/reference)
deal_ii_pickup_tests()
frost_mark_mpi_tests()
