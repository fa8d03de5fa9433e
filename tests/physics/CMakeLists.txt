# Pointwise laws of the mixture and the effective-stress models.
set(TEST_LIBRARIES frost-lib)
include_directories(${FROST_TEST_INCLUDES})
deal_ii_pickup_tests()
frost_mark_mpi_tests()
