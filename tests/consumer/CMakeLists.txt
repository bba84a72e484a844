# Packaging is tested the way users consume lego: a downstream project that find_package()s an
# installed lego, and one that add_subdirectory()s the source tree. Both are configured, built and
# run by ctest.
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(common_args -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})

add_test(NAME consumer_install
  COMMAND ${CMAKE_COMMAND} -E env
    ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/lego_build
    -DLEGO_BUILD_TESTS=OFF -DLEGO_BUILD_BENCHMARKS=OFF -DLEGO_BUILD_EXAMPLES=OFF -DLEGO_BUILD_PYTHON=OFF -DLEGO_INSTALL=ON
    -DCMAKE_INSTALL_PREFIX=${prefix} ${common_args})
add_test(NAME consumer_install_run
  COMMAND ${CMAKE_COMMAND} --install ${CMAKE_CURRENT_BINARY_DIR}/lego_build)
set_tests_properties(consumer_install_run PROPERTIES DEPENDS consumer_install FIXTURES_SETUP lego_installed)

add_test(NAME consumer_find_package
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
    ${CMAKE_CURRENT_SOURCE_DIR}/find_package ${CMAKE_CURRENT_BINARY_DIR}/find_package
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DCMAKE_PREFIX_PATH=${prefix} ${common_args}
    --test-command consumer)
set_tests_properties(consumer_find_package PROPERTIES FIXTURES_REQUIRED lego_installed)

add_test(NAME consumer_add_subdirectory
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
    ${CMAKE_CURRENT_SOURCE_DIR}/add_subdirectory ${CMAKE_CURRENT_BINARY_DIR}/add_subdirectory
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DLEGO_SOURCE=${PROJECT_SOURCE_DIR} ${common_args}
    --test-command consumer)

# Packaging, not memory safety: the asan test preset leaves these out (they build with their own flags).
set_tests_properties(consumer_install consumer_install_run consumer_find_package consumer_add_subdirectory
  PROPERTIES LABELS packaging)
