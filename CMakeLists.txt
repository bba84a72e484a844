cmake_minimum_required(VERSION 3.23)  # FILE_SET HEADERS
project(lego VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only C++17 toolkit for data-driven robot kinematic design")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)  # core/parallel.hpp

add_library(lego INTERFACE)
add_library(lego::lego ALIAS lego)
target_compile_features(lego INTERFACE cxx_std_17)
target_link_libraries(lego INTERFACE Eigen3::Eigen Threads::Threads)
file(GLOB_RECURSE LEGO_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/lego/*.hpp)
# Headers that need an optional system library (core/mpi_map.hpp: <mpi.h>) are installed, not verified.
set(LEGO_OPTIONAL_HEADERS ${LEGO_HEADERS})
list(FILTER LEGO_HEADERS EXCLUDE REGEX "/core/mpi_map\\.hpp$")
list(FILTER LEGO_OPTIONAL_HEADERS INCLUDE REGEX "/core/mpi_map\\.hpp$")
target_sources(lego INTERFACE
  FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/include FILES ${LEGO_HEADERS}
  FILE_SET optional_headers TYPE HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/include FILES ${LEGO_OPTIONAL_HEADERS})
# Every header compiles on its own (target all_verify_interface_header_sets).
set_target_properties(lego PROPERTIES VERIFY_INTERFACE_HEADER_SETS ON INTERFACE_HEADER_SETS_TO_VERIFY HEADERS)

option(LEGO_BUILD_TESTS "Build lego's tests" ${PROJECT_IS_TOP_LEVEL})
option(LEGO_BUILD_BENCHMARKS "Build lego's benchmarks (Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})
option(LEGO_BUILD_EXAMPLES "Build lego's examples" ${PROJECT_IS_TOP_LEVEL})
option(LEGO_INSTALL "Generate lego's install rules" ${PROJECT_IS_TOP_LEVEL})
option(LEGO_BUILD_FUZZERS "Build libFuzzer targets (clang only)" OFF)
option(LEGO_BUILD_PYTHON "Build the Python module lego (pybind11, numpy)" ${PROJECT_IS_TOP_LEVEL})
# The tests that compare lego with another program (PyTorch, SciPy) on the same inputs or run its output
# in one (Chromium): the code they run is the code test_nn, test_metrics and test_report run, so the
# sanitizer pass leaves them out.
option(LEGO_BUILD_PEER_TESTS "Build the tests against PyTorch, SciPy and a real browser" ON)

# Where the project's real inputs live (robot files, BVH motions, reference tables); optional.
set(LEGO_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "The shared data folder (robots/, motions/, reference/); tests that need it skip without it")

# lego_find_python(VAR module...): the first python3 that imports every module (a pyenv shim found first
# on PATH may lack Debian's python3-scipy / python3-torch, which live in /usr/bin/python3), or "".
function(lego_find_python var)
  set(found "")
  foreach(py IN ITEMS "${Python3_EXECUTABLE}" /usr/bin/python3)
    if(py AND NOT found)
      list(JOIN ARGN ", " modules)
      execute_process(COMMAND "${py}" -c "import ${modules}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(found "${py}")
      endif()
    endif()
  endforeach()
  set(${var} "${found}" PARENT_SCOPE)
endfunction()

if(PROJECT_IS_TOP_LEVEL)
  # Peers that tests and benchmarks compare against: always optional.
  find_package(mujoco QUIET)
  if(TARGET mujoco::mujoco)
    # Debian's libmujoco-dev 2.2.2 lists /usr/include/libqhull_r, which it does not ship: drop
    # include directories that do not exist so the imported target is usable.
    get_target_property(_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
    set(_mj_keep)
    foreach(_d IN LISTS _mj_inc)
      if(EXISTS "${_d}")
        list(APPEND _mj_keep "${_d}")
      endif()
    endforeach()
    set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mj_keep}")
  endif()
  # MPI: design_robot evaluates over ranks with it (core/mpi_map.hpp).
  option(LEGO_USE_MPI "Build design_robot with MPI when MPI is found" ON)
  if(LEGO_USE_MPI)
    find_package(MPI COMPONENTS CXX QUIET)
  endif()
  find_package(orocos_kdl QUIET)
  find_package(Python3 COMPONENTS Interpreter QUIET)
  # PyTorch is the peer of nn/ (test_nn_torch, bench_nn).
  lego_find_python(LEGO_TORCH_PYTHON torch)
endif()

# The most often compiled templates (models, fk, the readers) and the pipeline's costliest (training,
# retargeting, the objective, experiments, design studies; pipeline/protocol.hpp), compiled once for
# this build's own tests, examples and Python module (LEGO_COMPILED_INSTANCES) rather than in each of
# their translation units, in files that compile side by side. The library stays header-only for
# everyone else; the benchmarks and native tests (-march=native) instantiate their own.
if(LEGO_BUILD_TESTS OR LEGO_BUILD_EXAMPLES OR LEGO_BUILD_PYTHON)
  add_library(lego_instances STATIC cmake/instances/kinematics.cpp cmake/instances/design.cpp
    cmake/instances/training.cpp cmake/instances/pipeline.cpp cmake/instances/report.cpp)
  target_link_libraries(lego_instances PUBLIC lego::lego)
  target_compile_definitions(lego_instances INTERFACE LEGO_COMPILED_INSTANCES)
  set_target_properties(lego_instances PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

if(LEGO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LEGO_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(LEGO_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(LEGO_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
# The Python module (python/, docs/python.md): pybind11's headers only (PYBIND11_NOPYTHON), python/
# asks the python3 that has numpy for its headers and module suffix.
if(LEGO_BUILD_PYTHON)
  set(PYBIND11_NOPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    add_subdirectory(python)
  endif()
endif()

if(LEGO_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(TARGETS lego EXPORT legoTargets FILE_SET HEADERS FILE_SET optional_headers)
  install(EXPORT legoTargets NAMESPACE lego::
          DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/lego)
  configure_package_config_file(cmake/legoConfig.cmake.in
    ${PROJECT_BINARY_DIR}/legoConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/lego)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/legoConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/legoConfig.cmake ${PROJECT_BINARY_DIR}/legoConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/lego)
endif()
