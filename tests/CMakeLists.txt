find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

# lego_add_test(NAME [NATIVE FROM test_file] [SOURCES extra.cpp...] [LIBS target...] [ARGS arg...])
# Builds tests/NAME.cpp (or FROM.cpp; Boost.Test, dynamic runtime) and registers it with ctest.
# NATIVE compiles it for this machine (-march=native) without the compiled instances, so that it runs
# the SIMD kernels the portable build leaves out (AVX2 / AVX-512, as the benchmarks and a user's
# -march=native build get them).
# Tests find the shared data and the repo through LEGO_SHARED_DATA_DIR / LEGO_SOURCE_DIR.
function(lego_add_test name)
  cmake_parse_arguments(T "NATIVE" "FROM" "SOURCES;LIBS;ARGS" ${ARGN})
  if(NOT T_FROM)
    set(T_FROM ${name})
  endif()
  add_executable(${name} ${T_FROM}.cpp ${T_SOURCES})
  if(T_NATIVE)
    target_link_libraries(${name} PRIVATE lego::lego Boost::unit_test_framework ${T_LIBS})
    # -Wno-maybe-uninitialized: GCC 12 false positives inside its own AVX-512 intrinsics (Eigen's and lego's).
    target_compile_options(${name} PRIVATE -march=native $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  else()
    target_link_libraries(${name} PRIVATE lego::lego lego_instances Boost::unit_test_framework ${T_LIBS})
  endif()
  # -Wno-array-bounds: GCC 12 false positives inside Eigen's SSE loads of float Vector3.
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds>)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
    LEGO_SHARED_DATA_DIR="${LEGO_SHARED_DATA_DIR}"
    LEGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LEGO_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
endfunction()

lego_add_test(test_core)
lego_add_test(test_parallel)  # core/parallel.hpp: one deterministic parallel map, exceptions carried back
lego_add_test(test_lie)
lego_add_test(test_kinematics)
# Forward kinematics and its Jacobians through Eigen's AutoDiffScalar: the same templates test_kinematics
# runs in double, so the sanitizer pass leaves this one out (a sixth of its build).
option(LEGO_BUILD_AUTODIFF_TESTS "Build test_kinematics_autodiff" ON)
if(LEGO_BUILD_AUTODIFF_TESTS)
  lego_add_test(test_kinematics_autodiff)
endif()
lego_add_test(test_ik)
# dynamics/: the double pendulum's textbook torques, power balance and the joint-space inertia.
lego_add_test(test_dynamics)
# fk's AVX-512 composition and rnea's AVX2 kernels, which only a build for such a machine compiles:
# the same two tests, built for this one (the sanitizer pass leaves them out: a sanitizer reads a
# masked store as a whole vector's).
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native LEGO_HAVE_MARCH_NATIVE)
option(LEGO_BUILD_NATIVE_TESTS "Build test_kinematics and test_dynamics again with -march=native" ON)
if(LEGO_BUILD_NATIVE_TESTS AND LEGO_HAVE_MARCH_NATIVE)
  lego_add_test(test_kinematics_native NATIVE FROM test_kinematics)
  lego_add_test(test_dynamics_native NATIVE FROM test_dynamics)
endif()
# nn/: finite differences; and PyTorch (tests/torch_reference.py), skipped when configuring found no
# python3 that imports torch (LEGO_TORCH_PYTHON, top-level CMakeLists.txt).
lego_add_test(test_nn)
if(LEGO_BUILD_PEER_TESTS)
  lego_add_test(test_nn_torch)
  target_compile_definitions(test_nn_torch PRIVATE LEGO_TORCH_PYTHON="${LEGO_TORCH_PYTHON}")
endif()


# metrics/: known cases, and numpy/scipy references (skipped without scipy).
lego_find_python(LEGO_SCIPY_PYTHON numpy scipy.spatial scipy.linalg)
lego_add_test(test_metrics)
if(LEGO_BUILD_PEER_TESTS)
  lego_add_test(test_metrics_scipy ARGS -- ${LEGO_SCIPY_PYTHON})
endif()
# stats/, geometry/, plot/: numpy / scipy values, an independent convex hull, matplotlib's colours.
lego_add_test(test_stats)
lego_add_test(test_geometry)
lego_add_test(test_plot)
# opt/: VOO on standard functions against random search; minimize() evaluates batches on std::threads;
# opt/pareto.hpp + report/pareto_svg.hpp (in test_voo): fronts and ranks against brute force.
find_package(Threads REQUIRED)
lego_add_test(test_voo LIBS Threads::Threads)
# opt/cmaes.hpp: CMA-ES against its textbook behaviour on standard functions and against uniform search.
lego_add_test(test_cmaes LIBS Threads::Threads)
lego_add_test(test_bvh)
# retarget/ + pipeline/objective: own-motion recovery, the CMU motions' human side, objective threads;
# retarget/skeleton.hpp: BVH naming families, map files, units (the shared motions renamed and
# rescaled into every family and unit give the same motion and J).
lego_add_test(test_retarget LIBS Threads::Threads)
if(LEGO_BUILD_EXAMPLES)
  add_dependencies(test_retarget retarget_motion)  # runs <build>/examples/retarget_motion
endif()

# io/: model files (XML, MJCF, URDF) and the MuJoCo comparison.
lego_add_test(test_xml)
lego_add_test(test_mjcf)
lego_add_test(test_urdf)
lego_add_test(test_bad_input)
lego_add_test(test_inspect_model)
lego_add_test(test_curation)
if(LEGO_BUILD_EXAMPLES)
  add_dependencies(test_inspect_model inspect_model)  # runs <build>/examples/inspect_model
endif()
# test_mujoco_models also holds dynamics/rnea on the readers' masses against MuJoCo's inverse dynamics
# (random trees, primitive geoms, the shared and wild robots); without MuJoCo the random trees'
# read-back runs.
if(TARGET mujoco::mujoco)
  lego_add_test(test_mujoco_models LIBS mujoco::mujoco)
  target_compile_definitions(test_mujoco_models PRIVATE LEGO_HAVE_MUJOCO=1)
else()
  lego_add_test(test_mujoco_models)
endif()
# design/: screw and DH features, decoding, mirroring (round trips on synthetic and curated robots).
lego_add_test(test_design)
if(LEGO_BUILD_EXAMPLES)
  # The committed data/robots_*.csv, docs/robots.md and docs/robots/*.svg regenerate exactly from the shared data.
  add_test(NAME design_dataset_is_current
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:curate_dataset> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DSHARED_DIR=${LEGO_SHARED_DATA_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/design_dataset
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_dataset.cmake)
  set_tests_properties(design_dataset_is_current PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
endif()
# pipeline/: statistics vs scipy, k-means, embedded motions, design MJCF (MuJoCo when present), threads,
# design studies (opt/search_run.hpp, pipeline/design_study.hpp: ask/tell runs, any runner, weights);
# and the main job end to end (reproduce_paper --quick, --export-motions against data/motions).
set(_lego_pipeline_tests test_experiments)
if(LEGO_BUILD_EXAMPLES)
  list(APPEND _lego_pipeline_tests test_reproduce_paper)  # runs <build>/examples/reproduce_paper
endif()
# report/: MJCF of designs (MuJoCo when present), figures, viewer, Table I; the URDF twin of the MJCF
# (lego's readers, check_urdf and MuJoCo agree on them).
list(APPEND _lego_pipeline_tests test_report)
# report/viewer_html.hpp in a real browser: viewer_page_main writes a page, viewer_in_browser.py opens it
# in headless Chromium (its scripts ran, data-viewer="ok"; the 3-D view is drawn) and must see the error
# of a page broken on purpose. Skipped without chromium.
# A peer test (LEGO_BUILD_PEER_TESTS): the page generator's code is test_report's, so the sanitizer pass
# leaves it out.
if(LEGO_BUILD_PEER_TESTS)
  find_program(LEGO_CHROMIUM chromium)
  add_executable(viewer_page_main viewer_page_main.cpp)
  target_link_libraries(viewer_page_main PRIVATE lego::lego)
  target_compile_options(viewer_page_main PRIVATE -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds>)
  target_compile_definitions(viewer_page_main PRIVATE LEGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(Python3_Interpreter_FOUND)
    add_test(NAME viewer_in_browser
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_in_browser.py "${LEGO_CHROMIUM}"
              $<TARGET_FILE:viewer_page_main> ${CMAKE_CURRENT_BINARY_DIR}/viewer_in_browser)
    add_test(NAME viewer_in_browser_catches_errors
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_in_browser.py "${LEGO_CHROMIUM}"
              $<TARGET_FILE:viewer_page_main> ${CMAKE_CURRENT_BINARY_DIR}/viewer_in_browser_broken --expect-failure)
    set_tests_properties(viewer_in_browser viewer_in_browser_catches_errors PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:" TIMEOUT 300)
  endif()
endif()
foreach(t IN LISTS _lego_pipeline_tests)
  lego_add_test(${t} LIBS Threads::Threads $<TARGET_NAME_IF_EXISTS:mujoco::mujoco>)
  target_compile_definitions(${t} PRIVATE $<$<TARGET_EXISTS:mujoco::mujoco>:LEGO_HAVE_MUJOCO=1>)
endforeach()
if(LEGO_BUILD_EXAMPLES)
  add_dependencies(test_reproduce_paper reproduce_paper)
  # nn/ on the real data: latent_report --quick (same files for 1 and 2 threads, every output written,
  # exit 2 / exit 1 on bad arguments / a missing CSV), and docs/latent.md's block equals docs/latent/tables.md.
  add_test(NAME latent_report_quick
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:latent_report> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/latent_report -P ${CMAKE_CURRENT_SOURCE_DIR}/check_latent_report.cmake)
endif()
if(LEGO_BUILD_EXAMPLES)
  # design_robot: files, thread- and rank-independence, MuJoCo / check_urdf / lego on its robot files,
  # misuse; and the paper's settings reproduce Table I's Screw + IsoAE row (docs/design_robot.md).
  find_program(LEGO_CHECK_URDF check_urdf)
  find_program(LEGO_MPIRUN mpirun)
  set(_lego_mujoco_load "")
  if(TARGET mujoco::mujoco)
    add_executable(mujoco_load mujoco_load.cpp)
    target_link_libraries(mujoco_load PRIVATE mujoco::mujoco)
    set(_lego_mujoco_load $<TARGET_FILE:mujoco_load>)
  endif()
  set(_lego_mpirun "")
  if(LEGO_MPIRUN AND TARGET MPI::MPI_CXX)
    set(_lego_mpirun ${LEGO_MPIRUN})
  endif()
  add_test(NAME design_robot_files
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:design_robot> -DINSPECT=$<TARGET_FILE:inspect_model> -DTRAIN=$<TARGET_FILE:train_latent>
            -DMUJOCO_LOAD=${_lego_mujoco_load} -DCHECK_URDF=$<$<BOOL:${LEGO_CHECK_URDF}>:${LEGO_CHECK_URDF}>
            -DMPIRUN=${_lego_mpirun} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/design_robot
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_design_robot.cmake)
  # retarget_motion's robot.xml + qpos.csv replayed in MuJoCo: the same frames in collision, the same
  # clearances (docs/feasibility.md).
  add_test(NAME retarget_collisions_in_mujoco
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:retarget_motion> -DMUJOCO_LOAD=${_lego_mujoco_load}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/retarget_collisions -P ${CMAKE_CURRENT_SOURCE_DIR}/check_retarget_collisions.cmake)
  set_tests_properties(retarget_collisions_in_mujoco PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
  add_test(NAME design_robot_reproduces_table1
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:design_robot> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DSHARED_DIR=${LEGO_SHARED_DATA_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/design_robot_table1
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_design_robot_table1.cmake)
  set_tests_properties(design_robot_reproduces_table1 PROPERTIES COST 100)  # the longest: started first
endif()
# examples/cli.hpp and progress.hpp: parsing, --help, writing files, progress on a terminal and a pipe.
lego_add_test(test_cli)
if(LEGO_BUILD_EXAMPLES)
  # Every program of examples/: --help names every option and equals docs/cli.md, --version, misuse
  # exits 2; then what they do with output directories and the terminal.
  file(GLOB _lego_programs RELATIVE ${PROJECT_SOURCE_DIR}/examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.cpp)
  foreach(source IN LISTS _lego_programs)
    get_filename_component(program ${source} NAME_WE)
    add_test(NAME cli_${program}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${program}> -DNAME=${program} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
              -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
  endforeach()
  add_test(NAME cli_files_and_progress
    COMMAND ${CMAKE_COMMAND} -DBIN=${PROJECT_BINARY_DIR}/examples -DSHARED_DIR=${LEGO_SHARED_DATA_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_io -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_io.cmake)
endif()
add_subdirectory(consumer)
add_test(NAME floors_and_umbrellas
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_umbrella.cmake)
