# Kokkos tests (label kokkos): the /kk styles against the CPU styles, run by the same lmp with
# and without "-k on ... -sf kk". On a GPU build they use one GPU (-k on g 1), on an OpenMP or
# Serial Kokkos build two host threads (-k on t 2; the MPI test one thread on each of 2 ranks).
# In a build without KOKKOS they report themselves skipped, with the reason, or fail when the
# environment has SPHEROCYL_REQUIRE_KOKKOS=1 (CI stage 2). Added from tests/CMakeLists.txt.
file(GLOB _kk_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_kokkos_*.py)
foreach(_src ${_kk_tests})
  get_filename_component(_name ${_src} NAME_WE)
  add_test(NAME kokkos.${_name}
           COMMAND ${SPHEROCYL_PYTHON} ${_src} --lmp $<TARGET_FILE:lmp>
                   --mpirun ${MPIEXEC_EXECUTABLE} --workdir ${CMAKE_CURRENT_BINARY_DIR}/${_name})
  # two threads or two ranks: ctest -j counts them as two slots
  set_tests_properties(kokkos.${_name} PROPERTIES LABELS kokkos SKIP_RETURN_CODE 77
                       PROCESSORS 2 TIMEOUT 1800 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
endforeach()
