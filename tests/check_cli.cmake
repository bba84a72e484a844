cmake_minimum_required(VERSION 3.16)  # policies of a script run with -P
# One example program behaves as docs/cli.md says every program does:
#  - `--help` exits 0, starts with "usage: PROGRAM" and names every option the source declares
#    (each whole string literal "--name" in examples/PROGRAM.cpp);
#  - `--version` exits 0 and prints "PROGRAM (lego) VERSION";
#  - an unknown option, and an option without its value, exit 2 with "PROGRAM: ..." and the usage on stderr;
#  - its --help text is the one committed in docs/cli.md (between the markers for PROGRAM).
# With -DUPDATE=ON it rewrites that block of docs/cli.md instead (tools/update_cli_doc.sh).
# cmake -DEXE=<program> -DNAME=<program> -DSOURCE_DIR=<repo> -DVERSION=<x.y.z> [-DUPDATE=ON] -P check_cli.cmake
execute_process(COMMAND "${EXE}" --help RESULT_VARIABLE rc OUTPUT_VARIABLE help ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT help MATCHES "^usage: ${NAME} ")
  message(FATAL_ERROR "${NAME} --help: expected exit 0 and 'usage: ${NAME} ...', got ${rc}:\n${help}${err}")
endif()
file(READ "${SOURCE_DIR}/examples/${NAME}.cpp" source)
string(REGEX MATCHALL "\"--[a-z][a-z0-9-]*\"" literals "${source}")
list(REMOVE_DUPLICATES literals)
foreach(literal ${literals})
  string(REPLACE "\"" "" option "${literal}")
  string(FIND "${help}" "  ${option}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${NAME} --help does not list ${option}:\n${help}")
  endif()
endforeach()

execute_process(COMMAND "${EXE}" --version RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out STREQUAL "${NAME} (lego) ${VERSION}\n")
  message(FATAL_ERROR "${NAME} --version: expected '${NAME} (lego) ${VERSION}', got ${rc}: ${out}")
endif()

set(misuse "--no-such-option")
string(REGEX MATCH "\n  (--[a-z0-9-]+) [A-Z\"]" with_value "${help}")
if(with_value)
  list(APPEND misuse "${CMAKE_MATCH_1}")  # the first option that takes a value, given none
endif()
foreach(arg ${misuse})
  execute_process(COMMAND "${EXE}" ${arg} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "^${NAME}: [^\n]+\nusage: ${NAME} ")
    message(FATAL_ERROR "${NAME} ${arg}: expected exit 2, a message and the usage on stderr, got ${rc}:\n${err}")
  endif()
endforeach()

# docs/cli.md: one block per program, generated from its --help.
set(doc "${SOURCE_DIR}/docs/cli.md")
set(begin "<!-- cli:${NAME} -->")
set(end "<!-- /cli:${NAME} -->")
set(block "${begin}\n```\n${help}```\n${end}")
file(READ "${doc}" text)
string(FIND "${text}" "${begin}" b)
string(FIND "${text}" "${end}" e)
if(b EQUAL -1 OR e EQUAL -1)
  message(FATAL_ERROR "docs/cli.md has no block '${begin}' ... '${end}'")
endif()
string(LENGTH "${end}" end_length)
math(EXPR e "${e} + ${end_length}")
math(EXPR length "${e} - ${b}")
string(SUBSTRING "${text}" ${b} ${length} committed)
if(UPDATE)
  string(SUBSTRING "${text}" 0 ${b} head)
  string(SUBSTRING "${text}" ${e} -1 tail)
  file(WRITE "${doc}" "${head}${block}${tail}")
  message(STATUS "updated the ${NAME} block of docs/cli.md")
elseif(NOT committed STREQUAL block)
  message(FATAL_ERROR "docs/cli.md's block for ${NAME} is not its --help; regenerate it: tools/update_cli_doc.sh\n"
                      "--help says:\n${help}")
endif()
