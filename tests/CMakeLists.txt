# SPHEROCYL tests. Labels: unit, physics, mpi, restart, input, build, kokkos.
find_package(GTest REQUIRED)
find_package(Python3 COMPONENTS Interpreter)
set(SPHEROCYL_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python with numpy (Debian's python3-numpy) for the analysis tests")

# Unit tests of the header-only kernels: no LAMMPS needed.
file(GLOB _unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
foreach(_src ${_unit_sources})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_include_directories(${_name} PRIVATE ${SPHEROCYL_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/common)
  target_link_libraries(${_name} PRIVATE GTest::gtest_main)
  add_test(NAME unit.${_name} COMMAND ${_name})
  set_tests_properties(unit.${_name} PROPERTIES LABELS unit)
endforeach()

# LAMMPS-level tests: gtest programs that drive LAMMPS through its C++ API.
add_library(spherocyl_testing STATIC lammps/lammps_fixture.cpp)
target_include_directories(spherocyl_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lammps
                           ${CMAKE_CURRENT_SOURCE_DIR}/common
                           ${SPHEROCYL_DIR}/src)
target_link_libraries(spherocyl_testing PUBLIC lammps GTest::gtest)
target_compile_definitions(spherocyl_testing PUBLIC
  SPHEROCYL_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SPHEROCYL_POTENTIALS_DIR="${SPHEROCYL_DIR}/potentials")

# name -> label
set(SPHEROCYL_LAMMPS_TESTS "")
file(GLOB _lmp_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lammps/test_*.cpp)
foreach(_src ${_lmp_sources})
  get_filename_component(_name ${_src} NAME_WE)
  file(STRINGS ${_src} _label REGEX "^// ctest-label: ")
  string(REGEX REPLACE "^// ctest-label: *" "" _label "${_label}")
  if(NOT _label)
    set(_label physics)
  endif()
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE spherocyl_testing)
  add_test(NAME ${_label}.${_name} COMMAND ${_name})
  set_tests_properties(${_label}.${_name} PROPERTIES LABELS "${_label}"
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# Script tests: run build/lmp (also under mpirun) and check with Python.
set(SPHEROCYL_LMP $<TARGET_FILE:lmp>)
find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec)
file(GLOB _script_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_*.py)
foreach(_src ${_script_tests})
  get_filename_component(_name ${_src} NAME_WE)
  file(STRINGS ${_src} _label REGEX "^# ctest-label: ")
  string(REGEX REPLACE "^# ctest-label: *" "" _label "${_label}")
  if(NOT _label)
    set(_label physics)
  endif()
  add_test(NAME ${_label}.${_name}
           COMMAND ${SPHEROCYL_PYTHON} ${_src} --lmp ${SPHEROCYL_LMP}
                   --mpirun ${MPIEXEC_EXECUTABLE} --workdir ${CMAKE_CURRENT_BINARY_DIR}/${_name})
  set_tests_properties(${_label}.${_name} PROPERTIES LABELS "${_label}" SKIP_RETURN_CODE 77
                       ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
endforeach()

# Configuring with PKG_KOKKOS=on and no Kokkos available must stop with a clear message
# (CMAKE_DISABLE_FIND_PACKAGE_Kokkos hides a Kokkos installed in a system prefix).
if(NOT PKG_KOKKOS)
  add_test(NAME input.configure_kokkos_missing
           COMMAND ${CMAKE_COMMAND} --fresh -S ${SPHEROCYL_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/kokkos_missing
                   -G ${CMAKE_GENERATOR} -D PKG_KOKKOS=on -D LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR}
                   -D Kokkos_ROOT=${CMAKE_CURRENT_BINARY_DIR}/no-such-kokkos
                   -D CMAKE_DISABLE_FIND_PACKAGE_Kokkos=ON)
  set_tests_properties(input.configure_kokkos_missing PROPERTIES LABELS input
    PASS_REGULAR_EXPRESSION "PKG_KOKKOS=on, but .* no installed.*Pass -D[ \n]+Kokkos_ROOT=")
endif()

# The package must build without MPI too (-D SPHEROCYL_SERIAL=on links LAMMPS's MPI stubs,
# whose functions take void * where MPI takes const void *, and which lack some operations,
# e.g. MPI_BOR): in an MPI build each source is compiled against the stubs, syntax only.
if(BUILD_MPI AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(_stub_flags -std=c++${CMAKE_CXX_STANDARD} -fsyntax-only -DLAMMPS_SMALLBIG
      -I${LAMMPS_SOURCE_DIR}/src/STUBS -I${LAMMPS_SOURCE_DIR}/src
      -I${LAMMPS_SOURCE_DIR}/src/GRANULAR -I${LAMMPS_STYLES_DIR} -I${SPHEROCYL_DIR}/src)
  if(SPHEROCYL_FFTW3_FOUND)
    list(APPEND _stub_flags -DSPHEROCYL_FFTW3)
    foreach(_dir ${SPHEROCYL_FFTW3_INCLUDE_DIRS} ${SPHEROCYL_FFTW3_INCLUDE})
      list(APPEND _stub_flags -I${_dir})
    endforeach()
  endif()
  foreach(_src ${SPHEROCYL_SOURCES})    # the package's sources (cmake/SpherocylPackage.cmake)
    get_filename_component(_name ${_src} NAME_WE)
    add_test(NAME build.mpi_stubs.${_name} COMMAND ${CMAKE_CXX_COMPILER} ${_stub_flags} ${_src})
    set_tests_properties(build.mpi_stubs.${_name} PROPERTIES LABELS build)
  endforeach()
endif()

# Kokkos tests: run with PKG_KOKKOS=on; otherwise skipped with the reason, or failed when
# SPHEROCYL_REQUIRE_KOKKOS=1 (tests/kokkos/CMakeLists.txt).
add_subdirectory(kokkos)
