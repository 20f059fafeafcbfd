# CLI end-to-end tests: voxsurf_cli_tests runs the real `voxsurf` binary on scenes and data it
# writes itself, each test in a fresh directory under ${CMAKE_BINARY_DIR}/test-tmp/cli.
add_executable(voxsurf_cli_tests CliTest.cpp PipelineCliTest.cpp BadMeshCliTest.cpp FiniteImageCliTest.cpp)
target_include_directories(voxsurf_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(voxsurf_cli_tests PRIVATE voxsurf::imageio OpenEXR::OpenEXR voxsurf_warnings GTest::gtest_main)
target_compile_definitions(voxsurf_cli_tests PRIVATE
  VOXSURF_BINARY="$<TARGET_FILE:voxsurf>"
  VOXSURF_VERSION="${PROJECT_VERSION}"
  VOXSURF_CLI_TMPDIR="${CMAKE_BINARY_DIR}/test-tmp/cli"
  VOXSURF_BOOTH_DIR="${CMAKE_BINARY_DIR}/examples/booth")
add_dependencies(voxsurf_cli_tests voxsurf booth_data)
gtest_discover_tests(voxsurf_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
