# SPHEROCYL: soft spherocylinders for LAMMPS.
#
# Builds LAMMPS (pinned source, or -D LAMMPS_SOURCE_DIR=<tree>) with the SPHEROCYL styles
# compiled in, without editing any LAMMPS file. The executable ends up at <build>/lmp.
cmake_minimum_required(VERSION 3.20)
project(spherocyl CXX)

set(SPHEROCYL_DIR ${CMAKE_CURRENT_SOURCE_DIR})
list(APPEND CMAKE_MODULE_PATH ${SPHEROCYL_DIR}/cmake)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(LammpsSource)          # sets LAMMPS_SOURCE_DIR (downloads the pinned tree if needed)
include(SpherocylOptions)      # default LAMMPS packages, MPI, Kokkos checks

add_subdirectory(${LAMMPS_SOURCE_DIR}/cmake ${CMAKE_BINARY_DIR}/lammps)

include(SpherocylPackage)      # registers and compiles src/ (and kokkos/) into target lammps

option(SPHEROCYL_TESTS "Build the SPHEROCYL tests" ON)
if(SPHEROCYL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
