cmake_minimum_required(VERSION 3.16)  # policies of a script run with -P (IN_LIST)
# The committed design dataset can never drift: regenerates it with curate_dataset from the shared
# robots and the repo's curation files into WORK_DIR, and fails unless data/robots_screw.csv,
# data/robots_dh.csv, data/joint_ranges.csv, data/torque_budgets.csv, docs/robots.md and docs/robots/*.svg equal the committed
# files byte for byte.
# Likewise the gallery of the wild corpus, docs/wild (curate_dataset --robots tests/data/wild
# --gallery docs/wild), which needs no shared data and is checked first.
# cmake -DEXE=<curate_dataset> -DSOURCE_DIR=<repo> -DSHARED_DIR=<shared/data> -DWORK_DIR=<tmp> -P check_dataset.cmake
include(${CMAKE_CURRENT_LIST_DIR}/compare_tree.cmake)

# The wild gallery: a robot refused or unreadable is an answer (exit 1 only says one failed to read).
file(REMOVE_RECURSE "${WORK_DIR}/wild")
execute_process(COMMAND "${EXE}" --robots "${SOURCE_DIR}/tests/data/wild" --gallery "${WORK_DIR}/wild" --quiet
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT EXISTS "${WORK_DIR}/wild/robots.md")
  message(FATAL_ERROR "curate_dataset --gallery wrote no robots.md (exit ${rc}):\n${err}")
endif()
file(READ "${WORK_DIR}/wild/robots.md" md)
string(REPLACE "${WORK_DIR}/wild" "docs/wild" md "${md}")
string(REPLACE "${SOURCE_DIR}/" "" md "${md}")
file(WRITE "${WORK_DIR}/wild/robots.md" "${md}")
compare_tree("${WORK_DIR}/wild" "${SOURCE_DIR}/docs/wild" "robots.md" "robots/*.svg")
if(stale)
  message(FATAL_ERROR "docs/wild is stale: ${stale}\nregenerate it with: <build>/examples/curate_dataset "
                      "--robots tests/data/wild --gallery docs/wild (from the repository root), then review the pictures")
endif()

if(NOT IS_DIRECTORY "${SHARED_DIR}/robots")
  message("skipped: no ${SHARED_DIR}/robots (the committed dataset is used as it is)")
  return()
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND "${EXE}" --robots "${SHARED_DIR}/robots" --curation "${SOURCE_DIR}/data/curation" --out "${WORK_DIR}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "curate_dataset failed (exit ${rc})")
endif()
compare_tree("${WORK_DIR}" "${SOURCE_DIR}" data/robots_screw.csv data/robots_dh.csv data/joint_ranges.csv data/torque_budgets.csv docs/robots.md
             "docs/robots/*.svg")
if(stale)
  message(FATAL_ERROR "the committed design dataset is stale: ${stale}\n"
                      "regenerate it with: <build>/examples/curate_dataset (writes into the repo), then review the diff")
endif()
message(STATUS "design dataset is current (${WORK_DIR})")
