# Benchmarks (docs/benchmarks.md). Added by the top level when Google Benchmark is found.
#  voxsurf_bench SCENE.yaml ...  speed against error on a scene (plain executable, markdown out)
#  voxsurf_microbench            Google Benchmark kernels (ray/triangle, CellWalker, sampling, TF)
add_executable(voxsurf_bench BoothBench.cpp)
target_link_libraries(voxsurf_bench PRIVATE voxsurf::pipeline CLI11::CLI11 voxsurf_warnings)
set_target_properties(voxsurf_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(voxsurf_microbench MicroBench.cpp)
target_link_libraries(voxsurf_microbench PRIVATE voxsurf::render voxsurf::scene benchmark::benchmark voxsurf_warnings)
set_target_properties(voxsurf_microbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
