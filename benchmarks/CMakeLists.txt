find_package(benchmark REQUIRED)

# Benchmarks measure what this machine can do, so they are compiled for it (-march=native): the
# peers they are compared with (PyTorch's kernels, MuJoCo's and KDL's builds) pick their instruction
# set at run time or were built for it. The library itself needs no flag; LEGO_BENCHMARK_NATIVE=OFF
# gives the portable (SSE2) figures.
option(LEGO_BENCHMARK_NATIVE "Compile the benchmarks with -march=native" ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native LEGO_HAVE_MARCH_NATIVE)

# Benchmarks are built on request (`--target benchmarks`, or one `--target bench_NAME`), not by the
# default build: a build for the tests and the main job does not pay for them (a fifth of its time).
add_custom_target(benchmarks)

# lego_add_benchmark(NAME [LIBS target...] [DEFINES def...]): benchmarks/NAME.cpp with Google Benchmark.
function(lego_add_benchmark name)
  cmake_parse_arguments(B "" "" "LIBS;DEFINES" ${ARGN})
  add_executable(${name} EXCLUDE_FROM_ALL ${name}.cpp)
  add_dependencies(benchmarks ${name})
  target_link_libraries(${name} PRIVATE lego::lego benchmark::benchmark ${B_LIBS})
  target_compile_definitions(${name} PRIVATE LEGO_SHARED_DATA_DIR="${LEGO_SHARED_DATA_DIR}"
    LEGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ${B_DEFINES})
  if(LEGO_BENCHMARK_NATIVE AND LEGO_HAVE_MARCH_NATIVE)
    target_compile_options(${name} PRIVATE -march=native)
  endif()
endfunction()

set(peer_libs)
set(peer_defs)
if(TARGET mujoco::mujoco)
  list(APPEND peer_libs mujoco::mujoco)
  list(APPEND peer_defs LEGO_HAVE_MUJOCO=1)
endif()
if(orocos_kdl_FOUND)
  list(APPEND peer_libs ${orocos_kdl_LIBRARIES})
  list(APPEND peer_defs LEGO_HAVE_KDL=1)
endif()
lego_add_benchmark(bench_kinematics LIBS ${peer_libs} DEFINES ${peer_defs})
# nn/: isometric-autoencoder training against PyTorch (tests/torch_reference.py; rows skipped without torch).
lego_add_benchmark(bench_nn DEFINES LEGO_TORCH_PYTHON="${LEGO_TORCH_PYTHON}")
if(orocos_kdl_FOUND)
  target_include_directories(bench_kinematics PRIVATE ${orocos_kdl_INCLUDE_DIRS})
endif()

# bench_io: lego's MJCF/URDF/BVH readers on the shared data, and mj_loadXML on the same MuJoCo copies.
if(TARGET mujoco::mujoco)
  lego_add_benchmark(bench_io LIBS mujoco::mujoco DEFINES LEGO_HAVE_MUJOCO=1)
else()
  lego_add_benchmark(bench_io)
endif()

# bench_retarget: the objective (retarget 3 CMU motions + PA-MPJPE) for the humanoid and decoded curated robots, 1 and 2 threads.
find_package(Threads REQUIRED)
# With MuJoCo: mj_collision on the exported file of the same robot and frames, the self-collision peer.
if(TARGET mujoco::mujoco)
  lego_add_benchmark(bench_retarget LIBS Threads::Threads mujoco::mujoco DEFINES LEGO_HAVE_MUJOCO=1)
else()
  lego_add_benchmark(bench_retarget LIBS Threads::Threads)
endif()

# opt/: what VOO and CMA-ES cost per proposal of their own (ask + tell, the objective excluded); and
# pipeline/design_study.hpp: design_robot's search on a 2-minute motion (VOO and lego_plus, 1 and 2 threads).
lego_add_benchmark(bench_search LIBS Threads::Threads)
