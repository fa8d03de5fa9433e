# Scenes run through the frost executable (NAME.prm) or linked against the library (NAME.cc).
set(TEST_LIBRARIES frost-lib)
set(TEST_TARGET frost)
include_directories(${FROST_TEST_INCLUDES} ${CMAKE_SOURCE_DIR}/tests/mpm)
deal_ii_pickup_tests()
frost_mark_mpi_tests()
