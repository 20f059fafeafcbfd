// voxsurf_generate_tile_fogs DIR: two OpenVDB fogs unlike the peer bench's own, for running
// voxsurf and vdb_render side by side on other data (docs/benchmarks-peer.md, round 15).
//
// - ball.vdb: a fog ball of radius 75 world units, voxel size 0.5, centred off the origin, made
//   as OpenVDB makes fog from a level set (tools::sdfToFogVolume): a ramp across the narrow band
//   and an interior of active tiles (~23 K), density 0.5. Tiles are what the bench's files lack.
// - twin.vdb: two fog balls of radius 40 voxels, 3000 voxels apart on the diagonal, voxel size
//   1, density 0.3: a 3078^3-cell index box, over the brick table's 2^24 bricks, so voxsurf
//   walks it without one (its invisible tiles and missing nodes crossed in one step).
//
// For each it writes DIR/NAME.shaded.yaml and DIR/NAME.unshaded.yaml (the peer bench's look of
// vdb_render's fog integrator without shadows, per voxel, and its default camera looking at
// the centre from +z) and prints the two command lines.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/Statistics.h>

#include "peer/PeerScene.h"

namespace {

namespace fs = std::filesystem;
using namespace voxsurf::peer;

openvdb::FloatGrid::Ptr fogBall(float radius, const openvdb::Vec3f& centre, float voxel, float density) {
  auto g = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(radius, centre, voxel, 3.0f);
  openvdb::tools::sdfToFogVolume(*g);  // band 0..1, interior active tiles of 1
  for (auto it = g->beginValueOn(); it; ++it) it.setValue(it.getValue() * density);
  return g;
}

void write(const fs::path& dir, const std::string& name, openvdb::FloatGrid::Ptr grid, double voxel,
           const openvdb::Vec3d& centre, double distance) {
  grid->setName("density");
  openvdb::io::File(fs::path(dir / (name + ".vdb")).string()).write({grid});
  const float hi = openvdb::tools::minMax(grid->tree()).max();
  const VdbRenderCamera cam = cameraOnPlusZ(centre, distance);
  for (const bool shaded : {true, false}) {
    SceneSpec spec;
    spec.volumeFile = name + ".vdb";
    spec.transfer = vdbRenderLook(hi);
    spec.transfer.unitLength = voxel;  // the look is per voxel, as vdb_render's step is
    spec.shading = shaded;
    spec.camera = cam;
    spec.step = voxel;
    writeScene(dir / (name + (shaded ? ".shaded.yaml" : ".unshaded.yaml")), spec);
  }
  std::printf("%s: %llu active voxels, %llu active tiles, %u leaves\n", name.c_str(),
              static_cast<unsigned long long>(grid->activeVoxelCount()),
              static_cast<unsigned long long>(grid->tree().activeTileCount()), grid->tree().leafCount());
  std::printf(
      "  vdb_render %s/%s.vdb out.exr -res 640x480 -step 1 -shadowstep 1e9 -cpus 2 -translate %s "
      "-lookat %s -up 0,1,0 -absorb 0.1,0.1,0.1 -scatter 1.5,1.5,1.5\n",
      dir.string().c_str(), name.c_str(), VdbRenderCamera::arg(cam.translate).c_str(),
      VdbRenderCamera::arg(cam.lookAt).c_str());
  std::printf("  voxsurf render %s/%s.shaded.yaml --size 640x480 --no-write --threads 2\n",
              dir.string().c_str(), name.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: voxsurf_generate_tile_fogs DIR\n");
    return 2;
  }
  try {
    openvdb::initialize();
    const fs::path dir = argv[1];
    fs::create_directories(dir);
    const openvdb::Vec3f c(10.3f, -4.1f, 7.7f);
    write(dir, "ball", fogBall(75.0f, c, 0.5f, 0.5f), 0.5, openvdb::Vec3d(10.3, -4.1, 7.7), 450.0);
    auto twin = fogBall(40.0f, openvdb::Vec3f(0, 0, 0), 1.0f, 0.3f);
    openvdb::tools::compMax(*twin, *fogBall(40.0f, openvdb::Vec3f(3000, 3000, 3000), 1.0f, 0.3f));
    write(dir, "twin", twin, 1.0, openvdb::Vec3d(1500, 1500, 1500), 6000.0);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "voxsurf_generate_tile_fogs: %s\n", e.what());
    return 1;
  }
}
