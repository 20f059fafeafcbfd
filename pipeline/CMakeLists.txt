# Animation frame pipeline: static library voxsurf_pipeline (alias voxsurf::pipeline) from
# pipeline/*.cpp. Headers are included as "pipeline/Header.h" relative to the project root; the
# core headers ("render/Camera.h", "base/Error.h") come with voxsurf::render. This directory is
# added before the top-level test block, so it finds GTest itself.
file(GLOB voxsurf_pipeline_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(voxsurf_pipeline STATIC ${voxsurf_pipeline_sources})
target_include_directories(voxsurf_pipeline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(voxsurf_pipeline PUBLIC voxsurf::scene TBB::tbb PRIVATE voxsurf_warnings)
add_library(voxsurf::pipeline ALIAS voxsurf_pipeline)

if(VOXSURF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB voxsurf_pipeline_test_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/pipeline/*.cpp)
  add_executable(voxsurf_pipeline_tests ${voxsurf_pipeline_test_sources})
  target_include_directories(voxsurf_pipeline_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(voxsurf_pipeline_tests PRIVATE voxsurf::pipeline voxsurf_warnings GTest::gtest_main)
  target_compile_definitions(voxsurf_pipeline_tests PRIVATE
    VOXSURF_TEST_TMPDIR="${CMAKE_BINARY_DIR}/test-tmp")
  gtest_discover_tests(voxsurf_pipeline_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS pipeline)
endif()
