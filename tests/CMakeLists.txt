find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

# lego_add_test(NAME [SOURCES extra.cpp...] [LIBS target...] [ARGS arg...])
# Builds tests/NAME.cpp (Boost.Test, dynamic runtime) and registers it with ctest.
# Tests find the shared data and the repo through LEGO_SHARED_DATA_DIR / LEGO_SOURCE_DIR.
function(lego_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;ARGS" ${ARGN})
  add_executable(${name} ${name}.cpp ${T_SOURCES})
  target_link_libraries(${name} PRIVATE lego::lego Boost::unit_test_framework ${T_LIBS})
  # -Wno-array-bounds: GCC 12 false positives inside Eigen's SSE loads of float Vector3.
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds>)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
    LEGO_SHARED_DATA_DIR="${LEGO_SHARED_DATA_DIR}"
    LEGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LEGO_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
endfunction()

lego_add_test(test_core)
lego_add_test(test_lie)
lego_add_test(test_kinematics)
lego_add_test(test_ik)
# metrics/: known cases, and numpy/scipy references through the first python3 that imports scipy
# (a pyenv shim found first on PATH may lack it; Debian's python3-scipy lives in /usr/bin/python3).
set(LEGO_SCIPY_PYTHON "")
foreach(_lego_py IN ITEMS "${Python3_EXECUTABLE}" /usr/bin/python3)
  if(_lego_py AND NOT LEGO_SCIPY_PYTHON)
    execute_process(COMMAND "${_lego_py}" -c "import numpy, scipy.spatial, scipy.linalg"
                    RESULT_VARIABLE _lego_py_rc OUTPUT_QUIET ERROR_QUIET)
    if(_lego_py_rc EQUAL 0)
      set(LEGO_SCIPY_PYTHON "${_lego_py}")
    endif()
  endif()
endforeach()
lego_add_test(test_metrics)
lego_add_test(test_metrics_scipy ARGS -- ${LEGO_SCIPY_PYTHON})
# opt/: VOO on standard functions against random search; minimize() evaluates batches on std::threads.
find_package(Threads REQUIRED)
lego_add_test(test_voo LIBS Threads::Threads)
lego_add_test(test_bvh)

add_subdirectory(consumer)
add_test(NAME umbrella_header_is_complete
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_umbrella.cmake)
