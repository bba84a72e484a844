# The Python module lego (docs/python.md): the package directory <build>/python/lego (so that
# PYTHONPATH=<build>/python imports it), built for the python3 that has numpy (lego_find_python:
# Debian's /usr/bin/python3 when a pyenv shim without numpy comes first on PATH). pybind11 supplies
# its headers only; the interpreter itself says where its headers are and what its modules are called,
# so the module always matches the interpreter the tests and users run.
lego_find_python(LEGO_PYTHON_EXECUTABLE numpy)
if(NOT LEGO_PYTHON_EXECUTABLE)
  message(STATUS "lego Python module: no python3 with numpy; not built")
  return()
endif()
execute_process(
  COMMAND "${LEGO_PYTHON_EXECUTABLE}" -c "import sysconfig; print(sysconfig.get_paths()['include']); print(sysconfig.get_config_var('EXT_SUFFIX'))"
  OUTPUT_VARIABLE _lego_py OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _lego_py_rc)
string(REPLACE "\n" ";" _lego_py "${_lego_py}")
list(LENGTH _lego_py _lego_py_n)
if(NOT _lego_py_rc EQUAL 0 OR NOT _lego_py_n EQUAL 2)
  message(STATUS "lego Python module: ${LEGO_PYTHON_EXECUTABLE} does not report its include directory; not built")
  return()
endif()
list(GET _lego_py 0 LEGO_PYTHON_INCLUDE_DIR)
list(GET _lego_py 1 LEGO_PYTHON_MODULE_SUFFIX)
if(NOT EXISTS "${LEGO_PYTHON_INCLUDE_DIR}/Python.h")
  message(STATUS "lego Python module: no ${LEGO_PYTHON_INCLUDE_DIR}/Python.h (python3-dev); not built")
  return()
endif()
message(STATUS "lego Python module: for ${LEGO_PYTHON_EXECUTABLE} (${LEGO_PYTHON_MODULE_SUFFIX})")

# One translation unit per area, so two cores compile them side by side; every instantiation of the
# training code is in latent.cpp, the objective's and design_robot's in design.cpp (common.hpp).
add_library(lego_python MODULE src/module.cpp src/kinematics.cpp src/motion.cpp src/latent.cpp src/design.cpp)
target_link_libraries(lego_python PRIVATE lego::lego pybind11::headers)
if(TARGET lego_instances)  # the pipeline's costliest templates, compiled once for the whole build
  target_link_libraries(lego_python PRIVATE lego_instances)
endif()
target_include_directories(lego_python SYSTEM PRIVATE "${LEGO_PYTHON_INCLUDE_DIR}")
target_compile_definitions(lego_python PRIVATE LEGO_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data" LEGO_VERSION="${PROJECT_VERSION}")
# GCC 12 warns of an uninitialised Vector3 inside pybind11's Eigen caster (a false positive).
target_compile_options(lego_python PRIVATE -Wall -Wextra $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
set_target_properties(lego_python PROPERTIES
  OUTPUT_NAME _lego PREFIX "" SUFFIX "${LEGO_PYTHON_MODULE_SUFFIX}"
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/lego"
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
configure_file(lego/__init__.py "${CMAKE_CURRENT_BINARY_DIR}/lego/__init__.py" COPYONLY)

# Where `cmake --install` puts the package: where Debian's python3 looks for a prefix. For the prefix
# the interpreter itself lives in (/usr) that is lib/python3/dist-packages; for any other prefix
# (/usr/local, a scratch prefix) Debian reads lib/python3.X/dist-packages. Other distributions:
# their site-packages under the prefix.
execute_process(
  COMMAND "${LEGO_PYTHON_EXECUTABLE}" -c
    "import os, sys, sysconfig; p = os.path.realpath(sys.argv[1]) == os.path.realpath(sys.prefix); v = '%d.%d' % sys.version_info[:2]; print('lib/python3/dist-packages' if 'deb_system' in sysconfig.get_scheme_names() and p else ('lib/python%s/dist-packages' % v) if 'deb_system' in sysconfig.get_scheme_names() else os.path.relpath(sysconfig.get_path('platlib', vars={'base': sys.argv[1], 'platbase': sys.argv[1]}), sys.argv[1]))"
    "${CMAKE_INSTALL_PREFIX}"
  OUTPUT_VARIABLE _lego_py_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(LEGO_PYTHON_INSTALL_DIR "${_lego_py_site}" CACHE STRING "Where the Python package lego is installed, relative to the prefix")
install(TARGETS lego_python LIBRARY DESTINATION "${LEGO_PYTHON_INSTALL_DIR}/lego" COMPONENT python)
install(FILES lego/__init__.py DESTINATION "${LEGO_PYTHON_INSTALL_DIR}/lego" COMPONENT python)
# The embedded data the pipeline reads (the dataset, the paper's motions, the curations), inside the
# package: an installed lego works without the source tree.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/data/" DESTINATION "${LEGO_PYTHON_INSTALL_DIR}/lego/data" COMPONENT python)

if(LEGO_BUILD_TESTS)
  execute_process(COMMAND "${LEGO_PYTHON_EXECUTABLE}" -c "import pytest" RESULT_VARIABLE _lego_pytest OUTPUT_QUIET ERROR_QUIET)
  if(NOT _lego_pytest EQUAL 0)
    message(STATUS "lego Python tests: no pytest for ${LEGO_PYTHON_EXECUTABLE} (python3-pytest); not registered")
  else()
    # One ctest per test file; a file whose every test skipped (no shared data, no matplotlib) exits 77.
    # The command-line programs of the same build are the references (their paths in the environment).
    set(_lego_py_env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" PYTHONDONTWRITEBYTECODE=1 "LEGO_SHARED_DATA_DIR=${LEGO_SHARED_DATA_DIR}"
        "LEGO_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "LEGO_BUILD_DIR=${PROJECT_BINARY_DIR}" "LEGO_PYTHON_INSTALL_DIR=${LEGO_PYTHON_INSTALL_DIR}"
        "CMAKE_COMMAND=${CMAKE_COMMAND}")
    foreach(program inspect_model inspect_motion retarget_motion design_robot train_latent)
      if(TARGET ${program})
        string(TOUPPER ${program} _var)
        list(APPEND _lego_py_env "LEGO_${_var}=$<TARGET_FILE:${program}>")
      endif()
    endforeach()
    file(GLOB _lego_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
    foreach(file IN LISTS _lego_py_tests)
      get_filename_component(name ${file} NAME_WE)
      string(REGEX REPLACE "^test_" "" name "${name}")
      add_test(NAME python_${name}
        COMMAND "${LEGO_PYTHON_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${file}"
        WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
      set_tests_properties(python_${name} PROPERTIES LABELS python SKIP_RETURN_CODE 77
        ENVIRONMENT "${_lego_py_env};LEGO_TEST_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/test_work/${name}")
    endforeach()
    if(TEST python_packaging)
      set_tests_properties(python_packaging PROPERTIES LABELS "python;packaging")
    endif()
  endif()
endif()
