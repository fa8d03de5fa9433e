# Tests of the executable and its input handling: NAME.prm runs through frost, NAME.cc links the
# frost library.
set(TEST_LIBRARIES frost-lib)
set(TEST_TARGET frost)
include_directories(${FROST_TEST_INCLUDES})
deal_ii_pickup_tests()
frost_mark_mpi_tests()
