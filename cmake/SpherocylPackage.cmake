# Compile the SPHEROCYL styles into the LAMMPS library target without editing LAMMPS.
#
# LAMMPS keeps its style lists in global CMake properties (StyleHeaderUtils), so after
# add_subdirectory(<lammps>/cmake) we register our headers and regenerate the style headers
# into LAMMPS's own styles folder.
set(SPHEROCYL_SRC_DIR ${SPHEROCYL_DIR}/src)
set(SPHEROCYL_KOKKOS_DIR ${SPHEROCYL_DIR}/kokkos)
set(LAMMPS_STYLES_DIR ${CMAKE_BINARY_DIR}/lammps/styles)

file(GLOB SPHEROCYL_SOURCES CONFIGURE_DEPENDS ${SPHEROCYL_SRC_DIR}/[^.]*.cpp)
RegisterStyles(${SPHEROCYL_SRC_DIR})
target_sources(lammps PRIVATE ${SPHEROCYL_SOURCES})
# Our kernels never read errno: without it sqrt vectorises (the Fincham loops). No FMA
# contraction: the vectorised clones (AVX2, AVX-512) then give the scalar code's results bit
# for bit, which the integrator's continuation check between runs relies on.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(${SPHEROCYL_SOURCES} TARGET_DIRECTORY lammps
                              PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-ffp-contract=off")
endif()
target_include_directories(lammps PUBLIC $<BUILD_INTERFACE:${SPHEROCYL_SRC_DIR}>)

if(PKG_KOKKOS)
  # which KOKKOS package API this LAMMPS has (kokkos/spherocyl_kokkos_compat.h): 2 if its
  # AtomVecKokkos packs the standard fields itself and calls *_bonus_kokkos hooks (2026 on)
  file(READ ${LAMMPS_SOURCE_DIR}/src/KOKKOS/atom_vec_kokkos.h _spherocyl_avk)
  if(_spherocyl_avk MATCHES "pack_comm_bonus_kokkos")
    set(SPHEROCYL_KOKKOS_API 2)
  else()
    set(SPHEROCYL_KOKKOS_API 1)
  endif()
  message(STATUS "SPHEROCYL /kk styles: KOKKOS package API ${SPHEROCYL_KOKKOS_API}")
  set_property(GLOBAL PROPERTY SPHEROCYL_KOKKOS_SOURCES "")
  RegisterStylesExt(${SPHEROCYL_KOKKOS_DIR} kokkos SPHEROCYL_KOKKOS_SOURCES)
  get_property(_kk_sources GLOBAL PROPERTY SPHEROCYL_KOKKOS_SOURCES)
  file(GLOB _kk_support CONFIGURE_DEPENDS ${SPHEROCYL_KOKKOS_DIR}/[^.]*.cpp)
  list(APPEND _kk_sources ${_kk_support})
  list(REMOVE_DUPLICATES _kk_sources)
  target_sources(lammps PRIVATE ${_kk_sources})
  target_include_directories(lammps PUBLIC $<BUILD_INTERFACE:${SPHEROCYL_KOKKOS_DIR}>)
  target_compile_definitions(lammps PUBLIC $<BUILD_INTERFACE:SPHEROCYL_KOKKOS>
                             $<BUILD_INTERFACE:SPHEROCYL_KOKKOS_API=${SPHEROCYL_KOKKOS_API}>)
endif()

GenerateStyleHeaders(${LAMMPS_STYLES_DIR})

# FFTW3 for the density/vorticity mode analysis compute, when available.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(SPHEROCYL_FFTW3 QUIET IMPORTED_TARGET fftw3)
endif()
if(SPHEROCYL_FFTW3_FOUND)
  target_link_libraries(lammps PRIVATE PkgConfig::SPHEROCYL_FFTW3)
  target_compile_definitions(lammps PRIVATE SPHEROCYL_FFTW3)
else()
  # no pkg-config file (or no pkg-config): look for the header and library, also under
  # -D FFTW3_ROOT=DIR or the environment's FFTW3_ROOT (cluster module systems set it)
  find_path(SPHEROCYL_FFTW3_INCLUDE fftw3.h HINTS ${FFTW3_ROOT} ENV FFTW3_ROOT
            PATH_SUFFIXES include)
  find_library(SPHEROCYL_FFTW3_LIBRARY fftw3 HINTS ${FFTW3_ROOT} ENV FFTW3_ROOT
               PATH_SUFFIXES lib lib64 lib/x86_64-linux-gnu)
  if(SPHEROCYL_FFTW3_INCLUDE AND SPHEROCYL_FFTW3_LIBRARY)
    target_include_directories(lammps PRIVATE ${SPHEROCYL_FFTW3_INCLUDE})
    target_link_libraries(lammps PRIVATE ${SPHEROCYL_FFTW3_LIBRARY})
    target_compile_definitions(lammps PRIVATE SPHEROCYL_FFTW3)
    set(SPHEROCYL_FFTW3_FOUND TRUE)
  endif()
endif()
if(SPHEROCYL_FFTW3_FOUND)
  message(STATUS "SPHEROCYL: FFTW3 found, compute hcs/modes enabled")
else()
  message(STATUS "SPHEROCYL: no FFTW3 (libfftw3-dev, or -D FFTW3_ROOT=DIR): compute hcs/modes "
                 "will stop with an error saying so")
endif()

# The package as a LAMMPS "installed package" name in lmp -h is LAMMPS's own list; our styles
# show up in the style lists, which is what users look for.
