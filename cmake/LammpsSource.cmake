# Locate the LAMMPS source tree.
#
# -D LAMMPS_SOURCE_DIR=<tree> uses any LAMMPS >= 4Feb2025 tree (one with cmake/CMakeLists.txt).
# Otherwise a pinned Debian source tarball (SHA256-checked) is fetched once into
# SPHEROCYL_CACHE_DIR by cmake/fetch_lammps.sh, outside the repository:
#   -D SPHEROCYL_LAMMPS_VERSION=20250204   LAMMPS 4Feb2025 (default; CI stage 1)
#   -D SPHEROCYL_LAMMPS_VERSION=20260704   LAMMPS 4Jul2026 (CI stage 2, with Kokkos 5)
set(SPHEROCYL_CACHE_DIR "$ENV{HOME}/.cache/spherocyl" CACHE PATH
    "Cache for the downloaded LAMMPS source (outside the repository)")
set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (empty: download the pinned one)")
set(_spherocyl_versions 20250204 20260704)
set(SPHEROCYL_LAMMPS_VERSION 20250204 CACHE STRING
    "Pinned LAMMPS to download when LAMMPS_SOURCE_DIR is empty (20250204 or 20260704)")
set_property(CACHE SPHEROCYL_LAMMPS_VERSION PROPERTY STRINGS ${_spherocyl_versions})
if(NOT SPHEROCYL_LAMMPS_VERSION IN_LIST _spherocyl_versions)
  message(FATAL_ERROR "SPHEROCYL_LAMMPS_VERSION=${SPHEROCYL_LAMMPS_VERSION} is not a pinned "
                      "LAMMPS version; use one of: ${_spherocyl_versions}, or pass "
                      "-D LAMMPS_SOURCE_DIR=<LAMMPS tree>")
endif()

# A tree fetched earlier for another SPHEROCYL_LAMMPS_VERSION is replaced by the requested one;
# a LAMMPS_SOURCE_DIR given by the user is kept.
foreach(_v ${_spherocyl_versions})
  if(LAMMPS_SOURCE_DIR STREQUAL "${SPHEROCYL_CACHE_DIR}/lammps-${_v}"
     AND NOT _v STREQUAL SPHEROCYL_LAMMPS_VERSION)
    set(LAMMPS_SOURCE_DIR "")
  endif()
endforeach()

if(NOT LAMMPS_SOURCE_DIR)
  message(STATUS "Fetching the pinned LAMMPS ${SPHEROCYL_LAMMPS_VERSION} source into ${SPHEROCYL_CACHE_DIR}")
  execute_process(COMMAND bash ${SPHEROCYL_DIR}/cmake/fetch_lammps.sh ${SPHEROCYL_CACHE_DIR}
                          ${SPHEROCYL_LAMMPS_VERSION}
                  OUTPUT_VARIABLE _fetch_out RESULT_VARIABLE _fetch_rc
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT _fetch_rc EQUAL 0)
    message(FATAL_ERROR "Fetching the pinned LAMMPS source failed (see above). "
                        "Pass -D LAMMPS_SOURCE_DIR=<LAMMPS tree> to use a local tree.")
  endif()
  string(REGEX REPLACE ".*\n" "" _fetched_dir "${_fetch_out}")
  set(LAMMPS_SOURCE_DIR "${_fetched_dir}" CACHE PATH
      "LAMMPS source tree (empty: download the pinned one)" FORCE)
endif()

if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/cmake/CMakeLists.txt" OR NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/version.h")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not a LAMMPS source tree")
endif()

# LAMMPS >= 4Feb2025: version.h carries LAMMPS_VERSION "4 Feb 2025" or later.
file(STRINGS "${LAMMPS_SOURCE_DIR}/src/version.h" _lmp_version REGEX "LAMMPS_VERSION")
string(REGEX MATCH "\"([0-9]+) ([A-Za-z]+) ([0-9]+)\"" _m "${_lmp_version}")
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(FIND _months "${CMAKE_MATCH_2}" _month)
math(EXPR _stamp "${CMAKE_MATCH_3} * 10000 + (${_month} + 1) * 100 + ${CMAKE_MATCH_1}")
if(_stamp LESS 20250204)
  message(FATAL_ERROR "SPHEROCYL needs LAMMPS 4 Feb 2025 or newer; ${LAMMPS_SOURCE_DIR} is ${_lmp_version}")
endif()
message(STATUS "LAMMPS source: ${LAMMPS_SOURCE_DIR} (${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3})")
