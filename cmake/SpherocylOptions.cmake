# Defaults for the LAMMPS build that SPHEROCYL compiles into.
# Only the LAMMPS packages that our styles, tests and comparisons need are on by default:
# GRANULAR (sphere comparison), BODY and ASPHERE (peer rod styles).
foreach(_pkg GRANULAR BODY ASPHERE)
  set(PKG_${_pkg} ON CACHE BOOL "LAMMPS package ${_pkg} (SPHEROCYL default)")
endforeach()
set(CMAKE_CXX_STANDARD 17 CACHE STRING "C++ standard")

option(SPHEROCYL_SERIAL "Build LAMMPS without MPI (serial, MPI stubs)" OFF)
if(SPHEROCYL_SERIAL)
  set(BUILD_MPI OFF CACHE BOOL "Build MPI version" FORCE)
endif()

# Kokkos: a bundled lib/kokkos (upstream release tarball) or an installed Kokkos (Kokkos_ROOT).
option(PKG_KOKKOS "Build the /kk (Kokkos) variants" OFF)
if(PKG_KOKKOS)
  if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/lib/kokkos/CMakeLists.txt")
    set(EXTERNAL_KOKKOS ON CACHE BOOL "Build against external kokkos library" FORCE)
    find_package(Kokkos 4.5.01 CONFIG QUIET)
    if(NOT Kokkos_FOUND)
      message(FATAL_ERROR
        "PKG_KOKKOS=on, but ${LAMMPS_SOURCE_DIR} has no bundled lib/kokkos and no installed "
        "Kokkos >= 4.5.01 was found. Pass -D Kokkos_ROOT=<Kokkos install prefix> (an installed "
        "Kokkos built with the backend you want, e.g. -DKokkos_ENABLE_CUDA=ON -DKokkos_ARCH_HOPPER90=ON), "
        "or -D LAMMPS_SOURCE_DIR=<upstream LAMMPS release tree with lib/kokkos> together with "
        "-D Kokkos_ENABLE_CUDA=ON / -D Kokkos_ENABLE_OPENMP=ON / -D Kokkos_ENABLE_SERIAL=ON.")
    endif()
  endif()
endif()
