#pragma once
// OpenVDB grids and transforms built in code with exactly known values, for the vdb tests.
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include <openvdb/openvdb.h>

#include "render/TestScene.h"
#include "support/TestSupport.h"
#include "vdb/VdbIo.h"
#include "vdb/VdbVolume.h"

namespace voxsurf::test {

using openvdb::Coord;
using openvdb::CoordBBox;
using openvdb::FloatGrid;
using openvdb::Vec3d;
using openvdb::math::Transform;

/// World = index * voxel + translation.
inline Transform::Ptr axisAlignedTransform(double voxel, const Vec3d& translation) {
  Transform::Ptr xf = Transform::createLinearTransform(voxel);
  xf->postTranslate(translation);
  return xf;
}

/// Non-uniform scale with a mirrored y axis, a shear, two rotations and a translation, built
/// with OpenVDB's own operations (so tests do not depend on our reading of its conventions).
inline Transform::Ptr rotatedScaledTransform() {
  Transform::Ptr xf = Transform::createLinearTransform(1.0);
  xf->preScale(Vec3d(0.1, -0.05, 0.2));
  xf->postShear(0.2, openvdb::math::X_AXIS, openvdb::math::Y_AXIS);
  xf->postRotate(0.5, openvdb::math::X_AXIS);
  xf->postRotate(-0.7, openvdb::math::Z_AXIS);
  xf->postTranslate(Vec3d(1.5, -2.0, 0.25));
  return xf;
}

/// Active voxels with value f(ijk) on the closed index box [lo, hi], background 0.
inline FloatGrid::Ptr gridFrom(const CoordBBox& box, const std::function<float(const Coord&)>& f,
                               Transform::Ptr xf, const std::string& name = "density") {
  FloatGrid::Ptr g = FloatGrid::create(0.0f);
  g->setTransform(xf);
  g->setName(name);
  FloatGrid::Accessor acc = g->getAccessor();
  for (auto it = box.begin(); it; ++it) acc.setValueOn(*it, f(*it));
  return g;
}

inline FloatGrid::Ptr boxGrid(const Coord& lo, const Coord& hi, float value, Transform::Ptr xf) {
  return gridFrom(
      CoordBBox(lo, hi), [value](const Coord&) { return value; }, std::move(xf));
}

/// The lattice cell of `v` whose lowest corner is the voxel `voxel` (the lattice starts at
/// VdbVolume::origin(): one voxel before the active bounding box under VdbInactive::Value, at
/// it under NoData).
inline CellIndex cellOf(const VdbVolume& v, const Coord& voxel) {
  const Coord c = voxel - v.origin();
  return {c.x(), c.y(), c.z()};
}

inline Vec3 toVec3(const Vec3d& v) { return {v.x(), v.y(), v.z()}; }
inline Vec3d toVdb(const Vec3& v) { return {v.x, v.y, v.z}; }

/// The ray o + d t in index space by OpenVDB's own inverse map (t unchanged).
inline void rayToIndex(const Transform& xf, const Vec3& o, const Vec3& d, Vec3& oi, Vec3& di) {
  oi = toVec3(xf.worldToIndex(toVdb(o)));
  di = toVec3(xf.worldToIndex(toVdb(o + d))) - oi;
}

/// `name` in the running test's own directory (test::testDir(): test name + process id; a shared
/// file name once let one test read another's half-written grid).
inline std::filesystem::path tmpPath(const std::string& name) { return testDir() / name; }

/// A fixture whose volume is a VdbVolume: surfaces added in its index space.
struct VdbScene {
  std::shared_ptr<VdbVolume> volume;
  SceneFixture f;

  explicit VdbScene(FloatGrid::Ptr grid, VdbInactive inactive = VdbInactive::Value)
      : volume(std::make_shared<VdbVolume>(grid, "", inactive)) {}
  void addMesh(const TriangleMesh& mesh, const Material& m, bool solid, const std::string& name) {
    f.surfaces.addObject(mesh, m, solid, name, volume->worldToVolume());
  }
  void finish() {
    f.scene.volume = volume.get();
    f.scene.surfaces = &f.surfaces;
    f.accel = SurfaceAccel::build(&volume->lattice(), f.surfaces, IndexBuilder::Exact);
    f.scene.accel = &f.accel;
  }
};

}  // namespace voxsurf::test
