# Scenes run through the frost executable (NAME.prm) or linked against the library (NAME.cc).
set(TEST_LIBRARIES frost-lib)
set(TEST_TARGET frost)
include_directories(${FROST_TEST_INCLUDES})
deal_ii_pickup_tests()
frost_mark_mpi_tests()
