# CLI end-to-end tests: voxsurf_cli_tests runs the real `voxsurf` binary on scenes and data it
# writes itself, each test in a directory of its own (test::testDir()).
voxsurf_tests(cli DIR ${CMAKE_CURRENT_SOURCE_DIR} LIBS voxsurf::imageio voxsurf::vdb OpenEXR::OpenEXR)
target_compile_definitions(voxsurf_cli_tests PRIVATE
  VOXSURF_BINARY="$<TARGET_FILE:voxsurf>"
  VOXSURF_VERSION="${PROJECT_VERSION}"
  VOXSURF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VOXSURF_BOOTH_DIR="${CMAKE_BINARY_DIR}/examples/booth")
add_dependencies(voxsurf_cli_tests voxsurf booth_data)
