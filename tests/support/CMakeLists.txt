# voxsurf_test_support: what every test executable shares (TestSupport.h), linked by
# voxsurf_tests() (cmake/VoxsurfModule.cmake). Test directories live under
# ${CMAKE_BINARY_DIR}/test-tmp, one per test process.
add_library(voxsurf_test_support STATIC TestSupport.cpp)
target_include_directories(voxsurf_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(voxsurf_test_support PUBLIC voxsurf::base GTest::gtest PRIVATE voxsurf_warnings)
target_compile_definitions(voxsurf_test_support PRIVATE VOXSURF_TEST_TMPDIR="${CMAKE_BINARY_DIR}/test-tmp")
