# libFuzzer targets for the input readers (clang only; see docs/fuzzing.md). Configure a
# separate build with -DVOXSURF_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++, which compiles every
# library with ASan, UBSan and libFuzzer's coverage instrumentation; `fuzz_all` builds the
# targets and the seed corpora (build-fuzz/fuzz/corpus/<target>/).
set(voxsurf_fuzz_targets)
foreach(pair "vtk;voxsurf::volumeio;Vtk" "vtr;voxsurf::volumeio;Vtr" "pvd;voxsurf::volumeio;Pvd"
             "mesh;voxsurf::meshio;Mesh" "scene;voxsurf::scene;Scene")
  list(GET pair 0 name)
  list(GET pair 1 lib)
  list(GET pair 2 source)
  add_executable(voxsurf_fuzz_${name} Fuzz${source}.cpp)
  target_link_libraries(voxsurf_fuzz_${name} PRIVATE ${lib} voxsurf_warnings)
  target_link_options(voxsurf_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND voxsurf_fuzz_targets voxsurf_fuzz_${name})
endforeach()

add_executable(voxsurf_fuzz_seeds MakeSeeds.cpp)
target_link_libraries(voxsurf_fuzz_seeds PRIVATE voxsurf::volumeio voxsurf::meshio voxsurf_warnings)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/corpus/.stamp
  COMMAND voxsurf_fuzz_seeds ${CMAKE_CURRENT_BINARY_DIR}/corpus
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/corpus/.stamp
  DEPENDS voxsurf_fuzz_seeds
  COMMENT "Writing the fuzz seed corpora")
add_custom_target(fuzz_seeds DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/corpus/.stamp)
add_custom_target(fuzz_all DEPENDS ${voxsurf_fuzz_targets} fuzz_seeds)
