# Benchmarks (docs/benchmarks.md). Added by the top level when Google Benchmark is found.
#  voxsurf_bench SCENE.yaml ...  speed against error on a scene (plain executable, markdown out)
#  voxsurf_microbench            Google Benchmark kernels (ray/triangle, CellWalker, sampling, TF)
add_executable(voxsurf_bench BoothBench.cpp)
target_link_libraries(voxsurf_bench PRIVATE voxsurf::pipeline CLI11::CLI11 voxsurf_warnings)
set_target_properties(voxsurf_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(voxsurf_microbench MicroBench.cpp)
target_link_libraries(voxsurf_microbench PRIVATE voxsurf::render voxsurf::scene benchmark::benchmark voxsurf_warnings)
set_target_properties(voxsurf_microbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Smoke tests: the bench loads scenes through the same route as `voxsurf render`, so it takes
# every volume kind (here a sparse .vdb sequence and a legacy .vtk still). Exit 1 on a MISMATCH.
if(VOXSURF_BUILD_TESTS)
  add_test(NAME bench.vdbSequenceScene
           COMMAND voxsurf_bench ${CMAKE_BINARY_DIR}/examples/plume/plume.yaml --size 32x18 --repeat 1 --skip-ladder)
  add_test(NAME bench.legacyVtkScene
           COMMAND voxsurf_bench ${CMAKE_BINARY_DIR}/examples/booth/fig6.yaml --size 32x18 --repeat 1 --skip-ladder)
  set_tests_properties(bench.vdbSequenceScene bench.legacyVtkScene PROPERTIES LABELS bench TIMEOUT 120)
endif()
