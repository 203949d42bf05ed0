# Kokkos tests (label kokkos): the /kk styles against the CPU styles, run by the same lmp with
# and without "-k on ... -sf kk". On a GPU build they use one GPU (-k on g 1), on an OpenMP or
# Serial Kokkos build host threads (-k on t 1). Without PKG_KOKKOS they are reported as
# skipped, with the reason. Added from tests/CMakeLists.txt by add_subdirectory(kokkos).
set(_kk_tests test_kokkos_vs_cpu test_kokkos_energy test_kokkos_cooling test_kokkos_wall)
# test_kokkos_wall also runs the /kk styles on 2 MPI ranks when there is an mpirun
set(_kk_mpi "")
if(MPIEXEC_EXECUTABLE)
  set(_kk_mpi --mpirun ${MPIEXEC_EXECUTABLE})
endif()
foreach(_name ${_kk_tests})
  if(PKG_KOKKOS)
    add_test(NAME kokkos.${_name}
             COMMAND ${SPHEROCYL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${_name}.py
                     --lmp $<TARGET_FILE:lmp> --workdir ${CMAKE_CURRENT_BINARY_DIR}/${_name}
                     ${_kk_mpi})
    set_tests_properties(kokkos.${_name} PROPERTIES LABELS kokkos SKIP_RETURN_CODE 77
                         TIMEOUT 1800)
  else()
    add_test(NAME kokkos.${_name}
             COMMAND ${SPHEROCYL_PYTHON} -c
                     "print('SKIP: ${_name} needs a LAMMPS built with -D PKG_KOKKOS=on and a Kokkos (doc/kokkos_spherocyl.rst); this build has none'); raise SystemExit(77)")
    set_tests_properties(kokkos.${_name} PROPERTIES LABELS kokkos SKIP_RETURN_CODE 77)
  endif()
endforeach()
