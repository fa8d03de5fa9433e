# Frost: multiscale thermo-hydro-mechanical MPM-DEM for freezing and thawing soils, on deal.II 9.4.
cmake_minimum_required(VERSION 3.13.4)

# Release by default: Frost is a simulation code and its tests run optimised. Pass
# -DCMAKE_BUILD_TYPE=Debug (or contrib/setup --debug) for deal.II's assertions.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Build type: Release or Debug" FORCE)
endif()
if(NOT CMAKE_BUILD_TYPE MATCHES "^(Release|Debug)$")
  message(FATAL_ERROR "CMAKE_BUILD_TYPE is '${CMAKE_BUILD_TYPE}'; allowed: Release, Debug.")
endif()

find_package(deal.II 9.4 QUIET HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
if(NOT ${deal.II_FOUND})
  message(FATAL_ERROR "\nFrost needs deal.II 9.4 or newer and could not find it.\n"
    "On Debian: apt-get install libdeal.ii-dev (or run contrib/setup).\n"
    "Elsewhere: pass -DDEAL_II_DIR=/path/to/deal.II.\n")
endif()

# The features Frost relies on: distributed meshes (MPI, p4est), the AMG preconditioner of the
# pressure Poisson equation (Trilinos ML), HDF5 output and muparser expressions.
set(_missing "")
foreach(_feature MPI P4EST TRILINOS HDF5 MUPARSER)
  if(NOT DEAL_II_WITH_${_feature})
    list(APPEND _missing ${_feature})
  endif()
endforeach()
if(_missing)
  message(FATAL_ERROR "\nThe deal.II found at ${DEAL_II_PATH} was built without: ${_missing}.\n"
    "Frost needs deal.II configured with MPI, p4est, Trilinos, HDF5 and muparser "
    "(Debian's libdeal.ii-dev has them all).\n")
endif()

deal_ii_initialize_cached_variables()
project(frost VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# --- frost-dem: the RVE library, plain C++17, no deal.II ------------------------------------------
file(GLOB FROST_DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/dem/*.cc)
add_library(frost-dem SHARED ${FROST_DEM_SOURCES})
target_include_directories(frost-dem PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_compile_options(frost-dem PRIVATE -Wall -Wextra -Wpedantic
  $<$<CONFIG:Release>:-O3 -fno-math-errno>)
# Tuning frost-dem for the building machine's processor (AVX, FMA) is off by default, so that a
# build runs on any x86-64 machine; doc/dem.md gives the measured gain. It also lets the compiler
# fuse multiply-adds, which changes results in the last bits: the test outputs are those of the
# default build.
option(FROST_NATIVE "Compile frost-dem with -march=native" OFF)
if(FROST_NATIVE)
  target_compile_options(frost-dem PRIVATE -march=native)
endif()
find_package(Threads REQUIRED)
target_link_libraries(frost-dem PUBLIC Threads::Threads)

# --- frost: the library on deal.II (physics, mpm, coupling, io layers) ------------------------
file(GLOB FROST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/base/*.cc
  ${CMAKE_SOURCE_DIR}/source/physics/*.cc
  ${CMAKE_SOURCE_DIR}/source/mpm/*.cc
  ${CMAKE_SOURCE_DIR}/source/coupling/*.cc
  ${CMAKE_SOURCE_DIR}/source/io/*.cc
  ${CMAKE_SOURCE_DIR}/source/scene/*.cc)
add_library(frost-lib SHARED ${FROST_SOURCES})
set_target_properties(frost-lib PROPERTIES OUTPUT_NAME frost)
target_include_directories(frost-lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
deal_ii_setup_target(frost-lib)
target_link_libraries(frost-lib frost-dem)

# --- the executable -------------------------------------------------------------------------------
add_executable(frost ${CMAKE_SOURCE_DIR}/source/frost.cc)
deal_ii_setup_target(frost)
target_link_libraries(frost frost-lib)

# --- tests ---------------------------------------------------------------------------------------
enable_testing()
add_subdirectory(tests)

# The format check is part of the test suite, so the README's test command (and CI) runs it.
add_test(NAME format_check COMMAND ${CMAKE_SOURCE_DIR}/contrib/utilities/indent --check
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# Benchmarks: built with everything, run by hand (they print figures, they assert nothing).
add_executable(dem_throughput ${CMAKE_SOURCE_DIR}/contrib/benchmarks/dem_throughput.cc)
target_link_libraries(dem_throughput frost-dem)
target_compile_options(dem_throughput PRIVATE $<$<CONFIG:Release>:-O3>)
add_executable(rve_oedometer ${CMAKE_SOURCE_DIR}/contrib/benchmarks/rve_oedometer.cc)
target_link_libraries(rve_oedometer frost-dem)
add_executable(continuum_law ${CMAKE_SOURCE_DIR}/contrib/benchmarks/continuum_law.cc)
target_link_libraries(continuum_law frost-dem)
# The phase-change verification against the independent reference (doc/mpm.md), and the
# reference's own driver.
add_executable(freezing_verification ${CMAKE_SOURCE_DIR}/contrib/benchmarks/freezing_verification.cc)
target_include_directories(freezing_verification PRIVATE ${CMAKE_SOURCE_DIR}/contrib/reference
  ${CMAKE_SOURCE_DIR}/tests/mpm)
deal_ii_setup_target(freezing_verification)
target_link_libraries(freezing_verification frost-lib)
add_executable(freezing_reference ${CMAKE_SOURCE_DIR}/contrib/reference/freezing_reference.cc)
target_compile_options(freezing_reference PRIVATE $<$<CONFIG:Release>:-O3>)
