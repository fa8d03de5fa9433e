# The coupling layer: the DEM RVE as the effective-stress model of the material points.
set(TEST_LIBRARIES frost-lib)
include_directories(${FROST_TEST_INCLUDES} ${CMAKE_SOURCE_DIR}/tests/dem ${CMAKE_SOURCE_DIR}/tests/mpm)
deal_ii_pickup_tests()
frost_mark_mpi_tests()
