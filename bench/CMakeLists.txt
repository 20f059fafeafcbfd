# Benchmarks (docs/benchmarks.md). Added by the top level when Google Benchmark is found.
#  voxsurf_bench SCENE.yaml ...  speed against error on a scene (plain executable, markdown out)
#  voxsurf_microbench            Google Benchmark kernels (ray/triangle, CellWalker, sampling, TF)
#  voxsurf_peer_bench            voxsurf against vdb_render and a bare-kernel floor on generated
#                                fog files (docs/benchmarks-peer.md); bench/peer/ holds its parts
#  voxsurf_generate_stretched D  writes the equal-error report's wildly non-uniform grid (cell
#                                widths spanning 1e4) and its scene into D
#  voxsurf_generate_tile_fogs D  writes a fog ball of OpenVDB tiles and a huge sparse twin-ball
#                                box with vdb_render-matched scenes into D
add_executable(voxsurf_bench BoothBench.cpp ErrorReport.cpp peer/Machine.cpp)
target_include_directories(voxsurf_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(voxsurf_bench PRIVATE voxsurf::pipeline voxsurf_reference CLI11::CLI11 voxsurf_warnings)
set_target_properties(voxsurf_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The equal-error report's wildly non-uniform grid (cell widths spanning 1e4) and its scene.
add_executable(voxsurf_generate_stretched GenerateStretched.cpp)
target_link_libraries(voxsurf_generate_stretched PRIVATE voxsurf::volumeio voxsurf_warnings)
set_target_properties(voxsurf_generate_stretched PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Two fogs unlike the peer bench's (OpenVDB tiles; a huge sparse box), for side-by-side runs.
add_executable(voxsurf_generate_tile_fogs GenerateTileFogs.cpp peer/PeerScene.cpp peer/PeerCamera.cpp peer/FogGenerator.cpp)
target_include_directories(voxsurf_generate_tile_fogs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(voxsurf_generate_tile_fogs PRIVATE voxsurf::vdb voxsurf::render voxsurf_warnings)
set_target_properties(voxsurf_generate_tile_fogs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(voxsurf_microbench MicroBench.cpp)
target_link_libraries(voxsurf_microbench PRIVATE voxsurf::render voxsurf::scene benchmark::benchmark voxsurf_warnings)
set_target_properties(voxsurf_microbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

file(GLOB voxsurf_peer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/peer/*.cpp)
add_executable(voxsurf_peer_bench PeerBench.cpp ${voxsurf_peer_sources})
target_include_directories(voxsurf_peer_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(voxsurf_peer_bench PRIVATE voxsurf::pipeline voxsurf::imageio voxsurf::vdb voxsurf::volumeio
                      CLI11::CLI11 TBB::tbb voxsurf_warnings)
target_compile_definitions(voxsurf_peer_bench PRIVATE
  VOXSURF_BINARY="$<TARGET_FILE:voxsurf>"
  VOXSURF_PEER_WORK="${CMAKE_BINARY_DIR}/bench-peer")
add_dependencies(voxsurf_peer_bench voxsurf)
set_target_properties(voxsurf_peer_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Smoke tests: the bench loads scenes through the same route as `voxsurf render`, so it takes
# every volume kind (here a sparse .vdb sequence and a legacy .vtk still). Exit 1 on a MISMATCH.
if(VOXSURF_BUILD_TESTS)
  add_test(NAME bench.vdbSequenceScene
           COMMAND voxsurf_bench ${CMAKE_BINARY_DIR}/examples/plume/plume.yaml --size 32x18 --repeat 1 --skip-ladder)
  add_test(NAME bench.legacyVtkScene
           COMMAND voxsurf_bench ${CMAKE_BINARY_DIR}/examples/booth/fig6.yaml --size 32x18 --repeat 1 --skip-ladder)
  # The peer bench at 1/8 scale: generates, renders with every renderer, checks; never fails for
  # speed (nothing is timed against a threshold) and skips vdb_render with a message if missing.
  add_test(NAME bench.peerSmoke
           COMMAND voxsurf_peer_bench --scale 0.125 --sizes 64x48 --repeat 1
                   --work ${CMAKE_BINARY_DIR}/test-tmp/peer-bench)
  # The wildly non-uniform grid: generated, then loaded and rendered by the bench.
  add_test(NAME bench.stretchedGrid
           COMMAND sh -c "$<TARGET_FILE:voxsurf_generate_stretched> ${CMAKE_BINARY_DIR}/test-tmp/stretched && $<TARGET_FILE:voxsurf_bench> ${CMAKE_BINARY_DIR}/test-tmp/stretched/stretched.yaml --size 32x18 --repeat 1 --skip-ladder")
  # The error report (sections f-h) end to end at a small size.
  add_test(NAME bench.errorReport
           COMMAND voxsurf_bench ${CMAKE_BINARY_DIR}/examples/booth/fig6.yaml --size 64x36 --repeat 1 --error
                   --check-size 32x18 --ref-div-max 32)
  # The tile fogs: generated, then the ball rendered small (the twin's box takes a second).
  add_test(NAME bench.tileFogs
           COMMAND sh -c "$<TARGET_FILE:voxsurf_generate_tile_fogs> ${CMAKE_BINARY_DIR}/test-tmp/tile-fogs && $<TARGET_FILE:voxsurf> render ${CMAKE_BINARY_DIR}/test-tmp/tile-fogs/ball.shaded.yaml --size 32x24 --no-write && $<TARGET_FILE:voxsurf> render ${CMAKE_BINARY_DIR}/test-tmp/tile-fogs/twin.shaded.yaml --size 32x24 --no-write")
  set_tests_properties(bench.tileFogs PROPERTIES LABELS bench TIMEOUT 120)
  set_tests_properties(bench.vdbSequenceScene bench.legacyVtkScene bench.peerSmoke bench.errorReport bench.stretchedGrid
                       PROPERTIES LABELS bench TIMEOUT 120)
endif()
