# The examples as tested cookbooks: every examples/**/*.prm is validated, and every example folder
# has a reduced run here that reads the example's own parameter file, overrides only its length,
# size and output, and checks what the example is there to show.
set(TEST_LIBRARIES frost-lib)
set(TEST_TARGET frost)
include_directories(${FROST_TEST_INCLUDES})
deal_ii_pickup_tests()
frost_mark_mpi_tests()
