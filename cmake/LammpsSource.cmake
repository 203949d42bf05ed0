# Locate the LAMMPS source tree.
#
# -D LAMMPS_SOURCE_DIR=<tree> uses any LAMMPS >= 4Feb2025 tree (one with cmake/CMakeLists.txt).
# Otherwise the pinned Debian source package (lammps 20250204+dfsg.1, SHA256-checked) is fetched
# once into SPHEROCYL_CACHE_DIR by cmake/fetch_lammps.sh, outside the repository.
set(SPHEROCYL_CACHE_DIR "$ENV{HOME}/.cache/spherocyl" CACHE PATH
    "Cache for the downloaded LAMMPS source (outside the repository)")
set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (empty: download the pinned one)")

if(NOT LAMMPS_SOURCE_DIR)
  message(STATUS "Fetching the pinned LAMMPS source into ${SPHEROCYL_CACHE_DIR}")
  execute_process(COMMAND bash ${SPHEROCYL_DIR}/cmake/fetch_lammps.sh ${SPHEROCYL_CACHE_DIR}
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
