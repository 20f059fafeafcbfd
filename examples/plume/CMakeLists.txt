# The smoke-plume time series of the pipeline example (Plume.h): sparse OpenVDB grids over the
# clean booth's work point plus the table as an obstacle mesh. Generated on demand, not in ALL:
#   cmake --build BUILD --target plume_data   ->   BUILD/examples/plume/plume.0001.vdb ...

add_library(voxsurf_plume STATIC Plume.cpp)
target_include_directories(voxsurf_plume PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(voxsurf_plume PUBLIC voxsurf_booth OpenVDB::openvdb PRIVATE voxsurf_warnings)

add_executable(voxsurf_generate_plume GeneratePlume.cpp)
target_link_libraries(voxsurf_generate_plume PRIVATE voxsurf_plume voxsurf::vdb voxsurf_warnings)
set_target_properties(voxsurf_generate_plume PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

set(plume_dir ${CMAKE_BINARY_DIR}/examples/plume)
set(plume_steps 36)
set(plume_generated ${plume_dir}/obstacle.obj)
foreach(step RANGE 1 ${plume_steps})
  set(padded "000${step}")
  string(LENGTH "${padded}" len)
  math(EXPR first "${len} - 4")
  string(SUBSTRING "${padded}" ${first} 4 padded)
  list(APPEND plume_generated ${plume_dir}/plume.${padded}.vdb)
endforeach()
add_custom_command(
  OUTPUT ${plume_generated}
  COMMAND voxsurf_generate_plume ${plume_dir} --steps ${plume_steps}
  DEPENDS voxsurf_generate_plume
  COMMENT "Generating the smoke-plume time series in ${plume_dir}"
  VERBATIM)
add_custom_target(plume_data DEPENDS ${plume_generated})

if(VOXSURF_BUILD_TESTS)
  add_executable(voxsurf_plume_tests tests/PlumeTest.cpp)
  target_link_libraries(voxsurf_plume_tests PRIVATE voxsurf_plume voxsurf::vdb voxsurf_warnings GTest::gtest_main)
  target_compile_definitions(voxsurf_plume_tests PRIVATE VOXSURF_TEST_TMPDIR="${CMAKE_BINARY_DIR}/test-tmp")
  gtest_discover_tests(voxsurf_plume_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS examples)
endif()
