cmake_minimum_required(VERSION 3.16)  # policies of a script run with -P
# latent_report end to end, quickly: `--quick` with --threads 1 and --threads 2 must write the same
# files byte for byte (results depend on the seeds only), every expected file must be there, bad
# arguments must exit 2 and a missing CSV must exit 1 naming the file. Also checks that the block of
# docs/latent.md is the committed docs/latent/tables.md (image paths aside), i.e. that nobody edited
# one without regenerating the other. With -DFULL=ON it also runs the full report (about a minute
# on 2 cores) and requires every file of docs/latent/ to equal it: the committed report is current
# for the committed data and code.
# cmake -DEXE=<latent_report> -DSOURCE_DIR=<repo> -DWORK_DIR=<tmp> [-DFULL=ON] -P check_latent_report.cmake
include(${CMAKE_CURRENT_LIST_DIR}/compare_tree.cmake)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

foreach(threads 1 2)
  execute_process(COMMAND "${EXE}" --quick --threads ${threads} --source "${SOURCE_DIR}" --out "${WORK_DIR}/t${threads}"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "latent_report --quick --threads ${threads} failed (exit ${rc}):\n${err}")
  endif()
endforeach()

set(expected tables.md latent_screw_ae_2d.svg latent_screw_isoae_2d.svg latent_dh_isoae_2d.svg
    models/screw_isoae_2d.txt models/screw_ae_2d.txt models/screw_isoae_3d.txt models/dh_isoae_2d.txt)
foreach(f ${expected})
  if(NOT EXISTS "${WORK_DIR}/t1/${f}")
    message(FATAL_ERROR "latent_report did not write ${f}")
  endif()
endforeach()
file(GLOB_RECURSE written RELATIVE "${WORK_DIR}/t1" "${WORK_DIR}/t1/*")
foreach(f ${written})
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK_DIR}/t1/${f}" "${WORK_DIR}/t2/${f}" RESULT_VARIABLE differs)
  if(NOT differs EQUAL 0)
    message(FATAL_ERROR "${f} differs between --threads 1 and --threads 2")
  endif()
endforeach()
file(READ "${WORK_DIR}/t1/tables.md" tables)
foreach(needle "| screw IsoAE 2-D, w = 1e-7 (paper) ★ |" "### Iso-weight sweep" "![latent_screw_isoae_2d.svg]")
  string(FIND "${tables}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "tables.md lacks '${needle}'")
  endif()
endforeach()
file(READ "${WORK_DIR}/t1/models/screw_isoae_2d.txt" model LIMIT 64)
if(NOT model MATCHES "^lego-autoencoder 1\nlego-mlp 1\nwidths 120 64 32 2\n")
  message(FATAL_ERROR "models/screw_isoae_2d.txt is not a 120-64-32-2 lego autoencoder")
endif()

# Errors: exit 2 with a message for bad arguments, exit 1 naming the missing file.
foreach(args "--epochs;x" "--threads" "--bogus" "--quick")
  execute_process(COMMAND "${EXE}" ${args} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "^latent_report: .*usage: ")
    message(FATAL_ERROR "latent_report ${args}: expected exit 2 and a message, got ${rc}:\n${err}")
  endif()
endforeach()
execute_process(COMMAND "${EXE}" --quick --source "${WORK_DIR}/no_such_repo" --out "${WORK_DIR}/missing"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "no_such_repo/data/robots_screw.csv")
  message(FATAL_ERROR "a missing CSV: expected exit 1 naming the file, got ${rc}:\n${err}")
endif()

# The committed doc block and the committed tables.md agree.
file(READ "${SOURCE_DIR}/docs/latent.md" doc)
file(READ "${SOURCE_DIR}/docs/latent/tables.md" committed)
string(FIND "${doc}" "<!-- latent_report:begin -->\n" b)
string(FIND "${doc}" "<!-- latent_report:end -->" e)
if(b EQUAL -1 OR e EQUAL -1)
  message(FATAL_ERROR "docs/latent.md lacks the latent_report markers")
endif()
math(EXPR b "${b} + 29")
math(EXPR len "${e} - ${b}")
string(SUBSTRING "${doc}" ${b} ${len} block)
string(REPLACE "](latent/" "](" block "${block}")
string(REGEX REPLACE "^# [^\n]*\n\n" "" committed "${committed}")
if(NOT block STREQUAL committed)
  message(FATAL_ERROR "the block of docs/latent.md differs from docs/latent/tables.md: regenerate both with "
                      "<build>/examples/latent_report (no --out)")
endif()

if(FULL)
  execute_process(COMMAND "${EXE}" --threads 2 --source "${SOURCE_DIR}" --out "${WORK_DIR}/full" RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "latent_report failed (exit ${rc}):\n${err}")
  endif()
  compare_tree("${WORK_DIR}/full" "${SOURCE_DIR}/docs/latent" "*.*")  # models/ is not committed
  if(stale)
    message(FATAL_ERROR "docs/latent is stale: ${stale}\nregenerate it with <build>/examples/latent_report (no --out), "
                        "then review the diff")
  endif()
endif()
if(FULL)
  message(STATUS "latent_report is deterministic and complete, and docs/latent is current (${WORK_DIR})")
else()
  message(STATUS "latent_report --quick is deterministic and complete (${WORK_DIR})")
endif()
