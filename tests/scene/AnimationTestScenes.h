#pragma once
// Scenes that between them use every animation key with a non-default value (with the
// single-frame kFullScene of SceneLoaderTest.cpp, every key the loader knows). Alternatives
// such as volume.file | sequence | pvd cannot share one scene, hence three.
#include <array>
#include <filesystem>

#include "scene/SceneTestFiles.h"

namespace voxsurf::test {

/// Volume sequence, keyframed and sequence meshes, camera path, separate stereo.
inline const char* const kSequenceScene = R"(animation:
  fps: 30
  frames: "1-48x2"
  time_offset: 0.5
  resident_steps: 3
volume:
  sequence: sim/plume.####.vdb
  grid: density
  first_step_time: 1.25
  step_interval: 0.1
  interpolation: linear
  sequence_end: ping_pong
materials:
  steel: {color: 0.5}
meshes:
  - file: tetra.obj
    name: prop
    keyframes:
      - {frame: 1, translate: [1, 2, 3], rotate_degrees: [0, 0, 90], scale: 2}
      - {frame: 12.5, scale: [1, 2, 3]}
  - sequence: meshes/wave_%04d.obj
    material: steel
    solid: sheet
    crease_angle: 60
    transform: {translate: [0, 0, 1]}
camera:
  up: [0, 1, 0]
  fov_y: 50
  path:
    constant_speed: true
    keys:
      - {frame: 1, position: [0, 0, 10], look_at: [0, 0, 0]}
      - {time: 2, position: [10, 0, 0], look_at: [0, 0, 1], up: [0, 0, 1], fov_y: 30}
stereo:
  interaxial: 0.1
  convergence: 5
  layout: separate
output:
  exr: out/a.%V.####.exr
  png: out/a_%v_%04d.png
)";

/// ParaView collection, orbit by angular speed, default stereo.
inline const char* const kPvdOrbitScene = R"(animation: {fps: 12}
volume:
  pvd: series/run.pvd
  array: pressure
  interpolation: nearest
  sequence_end: repeat
camera:
  orbit:
    center: [1, 2, 3]
    radius: 4
    height: 5
    target_height: 2.5
    start_degrees: 90
    degrees_per_second: 15
stereo: {}
)";

/// A single .vdb file (described, not loaded), static camera plus an orbit by turns.
inline const char* const kVdbTurnsScene = R"(volume:
  file: grids/smoke.vdb
  grid: temperature
  inactive: no_data
camera:
  position: [0, -5, 0]
  look_at: [0, 0, 0]
  orbit: {center: [0, 0, 0], radius: 2, turns: -1.5}
)";

inline const std::array<const char*, 3> kAnimationScenes{kSequenceScene, kPvdOrbitScene, kVdbTurnsScene};

/// The files the animation scenes name directly (the loader reads none of them but the mesh).
inline void writeAnimationSceneFiles(const std::filesystem::path& dir) {
  writeTetraObj(dir / "tetra.obj");
  writeFile(dir / "series/run.pvd", "<VTKFile type=\"Collection\"/>\n");
  writeFile(dir / "grids/smoke.vdb", "not read by the scene loader\n");
}

}  // namespace voxsurf::test
