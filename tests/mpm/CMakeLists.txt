# The MPM layer: grid, material points and the steps of the scheme.
set(TEST_LIBRARIES frost-lib)
set(TEST_TARGET frost)
include_directories(${FROST_TEST_INCLUDES})
deal_ii_pickup_tests()
frost_mark_mpi_tests()
