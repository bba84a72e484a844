cmake_minimum_required(VERSION 3.16)  # policies of a script run with -P
# design_robot end to end on a small study (two embedded motions, one weighted; 2 seeds x 10
# evaluations):
#  - every file written; the last stdout line has the documented form; evaluations.csv one line per
#    evaluation with the documented columns;
#  - the same bytes for 1 and 2 threads and, when MPI is there, for `mpirun -np 2`;
#  - MuJoCo loads best.xml (when found), check_urdf accepts best.urdf (when found), and lego reads
#    both into the same joints (inspect_model --csv: names, parents, axes, anchors, limits);
#  - --collisions on --torque on: every file, the torque column, the front in pareto.svg;
#  - --latent FILE from train_latent is searched; a model of the wrong shape is an error naming it;
#  - misuse exits 2, a file it cannot read exits 1 naming the file.
# cmake -DEXE=design_robot -DINSPECT=inspect_model -DTRAIN=train_latent [-DMUJOCO_LOAD=..] [-DCHECK_URDF=..] [-DMPIRUN=..]
#       -DWORK_DIR=<tmp> -P check_design_robot.cmake
include(${CMAKE_CURRENT_LIST_DIR}/compare_tree.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/expect.cmake)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")


set(study --motion wave --motion swim --weight 2 --seeds 2 --evaluations 10 --quiet)
expect_exit(0 "${EXE}" ${study} --threads 1 --out "${WORK_DIR}/one")
string(STRIP "${out}" out)
if(NOT out MATCHES "^J=[0-9.]+ PA-MPJPE_mm=[0-9.]+ N_tot=[0-9]+ evaluations=20 seconds=[0-9.]+$")
  message(FATAL_ERROR "unexpected last line: '${out}'")
endif()
expect_exit(0 "${EXE}" ${study} --threads 2 --out "${WORK_DIR}/two")
set(files best.xml best.urdf viewer.html convergence.svg pareto.svg evaluations.csv report.md)
foreach(f ${files})
  expect_file("${WORK_DIR}/one/${f}")
endforeach()
compare_tree("${WORK_DIR}/one" "${WORK_DIR}/two" "*")
if(stale)
  message(FATAL_ERROR "1 and 2 threads wrote different files: ${stale}")
endif()

file(STRINGS "${WORK_DIR}/one/evaluations.csv" lines)
list(LENGTH lines n)
list(GET lines 0 header)
if(NOT n EQUAL 21 OR NOT header MATCHES "^seed,index,J,z1,z2,pa_mpjpe_sum_mm,n_tot,collision_percent,peak_torque_Nm,peak_torque_ratio,wave_pa_mpjpe_mm,wave_mpjpe_mm,wave_ik_not_converged,swim_pa_mpjpe_mm,")
  message(FATAL_ERROR "evaluations.csv: expected a header and 20 lines, got ${n} lines, header '${header}'")
endif()

if(MPIRUN)
  expect_exit(0 "${MPIRUN}" --allow-run-as-root --oversubscribe -np 2 "${EXE}" ${study} --threads 1 --out "${WORK_DIR}/mpi")
  compare_tree("${WORK_DIR}/one" "${WORK_DIR}/mpi" "*")
  if(stale)
    message(FATAL_ERROR "mpirun -np 2 wrote different files than the threaded run: ${stale}")
  endif()
  message(STATUS "mpirun -np 2: the same files")
else()
  message(STATUS "no mpirun: the MPI run is not checked")
endif()

if(MUJOCO_LOAD)
  expect_exit(0 "${MUJOCO_LOAD}" "${WORK_DIR}/one/best.xml")
  message(STATUS "MuJoCo: ${out}")
endif()
if(CHECK_URDF)
  expect_exit(0 "${CHECK_URDF}" "${WORK_DIR}/one/best.urdf")
endif()
# The third column is the joint's body: the MJCF body is named after its joint, the URDF link
# <joint>_link (SDFormat refuses a link and a joint of one name).
expect_exit(0 "${INSPECT}" --csv "${WORK_DIR}/one/best.xml")
string(REGEX REPLACE "(^|\n)([^,\n]*,[^,\n]*,)[^,\n]*," "\\1\\2," mjcf "${out}")
expect_exit(0 "${INSPECT}" --csv "${WORK_DIR}/one/best.urdf")
string(REGEX REPLACE "(^|\n)([^,\n]*,[^,\n]*,)[^,\n]*," "\\1\\2," out "${out}")
if(NOT mjcf STREQUAL out)
  message(FATAL_ERROR "lego reads different joints from best.xml and best.urdf:\n${mjcf}\n---\n${out}")
endif()

# --collisions on --torque on: feasible designs, torques in J; every term in evaluations.csv, the front
# in pareto.svg, and a best.xml MuJoCo loads.
expect_exit(0 "${EXE}" --motion dance --collisions on --torque on --seeds 1 --evaluations 6 --quiet --out "${WORK_DIR}/feasible")
foreach(f ${files})
  expect_file("${WORK_DIR}/feasible/${f}")
endforeach()
file(STRINGS "${WORK_DIR}/feasible/evaluations.csv" feasible)
list(GET feasible 1 first)
string(REPLACE "," ";" first "${first}")
list(GET first 8 torque)
if(NOT torque GREATER 0)
  message(FATAL_ERROR "--torque on: expected a peak torque in evaluations.csv, got '${torque}'")
endif()
file(READ "${WORK_DIR}/feasible/pareto.svg" svg)
if(NOT svg MATCHES "class=\"chosen\"" OR NOT svg MATCHES "peak torque")
  message(FATAL_ERROR "pareto.svg: expected the chosen design ringed on a peak-torque axis")
endif()
if(MUJOCO_LOAD)
  expect_exit(0 "${MUJOCO_LOAD}" "${WORK_DIR}/feasible/best.xml")
endif()

# --latent: a model from train_latent replaces the paper's; the baseline has none.
expect_exit(0 "${TRAIN}" --out "${WORK_DIR}/latent" --epochs 30)
expect_exit(0 "${EXE}" --motion wave --latent "${WORK_DIR}/latent/model.txt" --seeds 1 --evaluations 4 --quiet --out "${WORK_DIR}/own")
file(STRINGS "${WORK_DIR}/own/evaluations.csv" own)
list(LENGTH own n)
if(NOT n EQUAL 5)
  message(FATAL_ERROR "--latent --evaluations 4: expected 4 evaluations, got ${n} lines")
endif()
expect_exit(1 "${EXE}" --motion wave --model baseline --latent "${WORK_DIR}/latent/model.txt" --quiet --out "${WORK_DIR}/x")
expect_exit(1 "${EXE}" --motion wave --model screw_isoae_3d --latent "${WORK_DIR}/latent/model.txt" --quiet --out "${WORK_DIR}/x")
if(NOT err MATCHES "model.txt")
  message(FATAL_ERROR "a 2-D model for the 3-D space: expected an error naming the file, got:\n${err}")
endif()

expect_exit(2 "${EXE}" --weight 2 --motion wave --out "${WORK_DIR}/x")
expect_exit(2 "${EXE}" --motion wave)
expect_exit(1 "${EXE}" --motion "${WORK_DIR}/missing.bvh" --out "${WORK_DIR}/x" --quiet)
if(NOT err MATCHES "missing.bvh")
  message(FATAL_ERROR "a missing motion file: expected its name in the error, got:\n${err}")
endif()
