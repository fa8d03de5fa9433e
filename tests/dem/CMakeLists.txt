# Tests of frost-dem (no deal.II).
set(TEST_LIBRARIES frost-dem)
include_directories(${FROST_TEST_INCLUDES})
deal_ii_pickup_tests()
frost_mark_mpi_tests()
