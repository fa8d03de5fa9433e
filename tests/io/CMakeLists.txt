# Tests of the executable and its input handling: NAME.prm runs through frost, NAME.cc links the
# frost library.
set(TEST_LIBRARIES frost-lib)
set(TEST_TARGET frost)
include_directories(${FROST_TEST_INCLUDES} ${CMAKE_SOURCE_DIR}/tests/mpm)
deal_ii_pickup_tests()
frost_mark_mpi_tests()
