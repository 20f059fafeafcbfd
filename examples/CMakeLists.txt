# Example programs and data generators. booth/: the paper's clean-booth example (section 5,
# figures 6-8); see booth/README.md.

# Geometry, grid and dust-plume builders, shared by the generator and its test.
add_library(voxsurf_booth STATIC
  booth/BoothGeometry.cpp
  booth/BoothGrid.cpp
  booth/DustPlume.cpp)
target_include_directories(voxsurf_booth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(voxsurf_booth PUBLIC voxsurf::field voxsurf::surface PRIVATE voxsurf_warnings)

add_executable(voxsurf_generate_booth booth/GenerateBooth.cpp)
target_link_libraries(voxsurf_generate_booth PRIVATE
  voxsurf_booth voxsurf::volumeio voxsurf::surface voxsurf::meshio voxsurf_warnings)
set_target_properties(voxsurf_generate_booth PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The data is generated, never committed: build/examples/booth/ gets booth.vtk, the four OBJ
# meshes and the three scenes next to them (the scenes use paths relative to themselves).
set(booth_dir ${CMAKE_BINARY_DIR}/examples/booth)
set(booth_generated
  ${booth_dir}/booth.vtk
  ${booth_dir}/table.obj
  ${booth_dir}/balancer.obj
  ${booth_dir}/ceiling_grid.obj
  ${booth_dir}/lights.obj)
add_custom_command(
  OUTPUT ${booth_generated}
  COMMAND voxsurf_generate_booth ${booth_dir}
  DEPENDS voxsurf_generate_booth
  COMMENT "Generating the clean-booth example data in ${booth_dir}"
  VERBATIM)
set(booth_scenes)
foreach(scene fig6 fig7 fig8 flythrough stereo)
  add_custom_command(
    OUTPUT ${booth_dir}/${scene}.yaml
    COMMAND ${CMAKE_COMMAND} -E make_directory ${booth_dir}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/booth/${scene}.yaml ${booth_dir}/${scene}.yaml
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/booth/${scene}.yaml
    VERBATIM)
  list(APPEND booth_scenes ${booth_dir}/${scene}.yaml)
endforeach()
add_custom_target(booth_data ALL DEPENDS ${booth_generated} ${booth_scenes})

if(VOXSURF_BUILD_TESTS)
  voxsurf_tests(examples DIR ${CMAKE_CURRENT_SOURCE_DIR}/booth/tests
                LIBS voxsurf_booth voxsurf::volumeio voxsurf::meshio)
  # The error estimate and target_error on the generated figures (docs/algorithm.md).
  voxsurf_tests(booth_error DIR ${CMAKE_CURRENT_SOURCE_DIR}/booth/tests/error
                LIBS voxsurf::pipeline voxsurf_reference LABEL examples)
  target_compile_definitions(voxsurf_booth_error_tests PRIVATE VOXSURF_BOOTH_DIR="${booth_dir}")
  add_dependencies(voxsurf_booth_error_tests booth_data)
endif()
add_subdirectory(plume)
