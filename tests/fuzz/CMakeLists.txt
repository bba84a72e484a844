# libFuzzer targets of the file readers (configure with clang and -DLEGO_BUILD_FUZZERS=ON;
# tests/fuzz/run_smoke.sh does both and runs each target briefly, seeded with the shared data).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "LEGO_BUILD_FUZZERS needs clang (libFuzzer); no fuzz targets with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

foreach(target IN ITEMS fuzz_xml fuzz_mjcf fuzz_urdf fuzz_bvh)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE lego::lego)
    target_compile_options(${target} PRIVATE -g -O1 -fno-omit-frame-pointer
      -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endif()
endforeach()
