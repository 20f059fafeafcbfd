// voxsurf_generate_tile_fogs DIR [WxH]: two OpenVDB fogs unlike the peer bench's own, for running
// voxsurf and vdb_render side by side on other data (docs/benchmarks-peer.md, rounds 15 and 17).
//
// - ball.vdb: a fog ball of radius 75 world units, voxel size 0.5, centred off the origin, made
//   as OpenVDB makes fog from a level set (tools::sdfToFogVolume): a ramp across the narrow band
//   and an interior of active tiles (~23 K), density 0.5. Tiles are what the bench's files lack.
// - twin.vdb: two fog balls of radius 40 voxels, 3000 voxels apart on the diagonal, voxel size
//   1, density 0.3: a 3078^3-cell index box, over the brick table's 2^24 bricks, so voxsurf
//   walks it without one (its closed regions crossed a cube at a time, its invisible tiles and
//   missing nodes in one step).
//
// For each it writes DIR/NAME.shaded.yaml and DIR/NAME.unshaded.yaml (the peer bench's look of
// vdb_render's fog integrator without shadows, per voxel, and its default camera looking at
// the centre from +z, at WxH, default 640x480: vdb_render's field of view at that aspect) and
// prints the two command lines.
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
           const openvdb::Vec3d& centre, double distance, int width, int height) {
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
    spec.width = width;
    spec.height = height;
    writeScene(dir / (name + (shaded ? ".shaded.yaml" : ".unshaded.yaml")), spec);
  }
  std::printf("%s: %llu active voxels, %llu active tiles, %u leaves\n", name.c_str(),
              static_cast<unsigned long long>(grid->activeVoxelCount()),
              static_cast<unsigned long long>(grid->tree().activeTileCount()), grid->tree().leafCount());
  std::printf(
      "  vdb_render %s/%s.vdb out.exr -res %dx%d -step 1 -shadowstep 1e9 -cpus 2 -translate %s "
      "-lookat %s -up 0,1,0 -absorb 0.1,0.1,0.1 -scatter 1.5,1.5,1.5\n",
      dir.string().c_str(), name.c_str(), width, height, VdbRenderCamera::arg(cam.translate).c_str(),
      VdbRenderCamera::arg(cam.lookAt).c_str());
  std::printf("  voxsurf render %s/%s.shaded.yaml --no-write --threads 2\n", dir.string().c_str(),
              name.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  int width = 640, height = 480;
  char tail = 0;
  if (argc < 2 || argc > 3 ||
      (argc == 3 && (std::sscanf(argv[2], "%dx%d%c", &width, &height, &tail) != 2 || width < 1 ||
                     height < 1 || width > 16384 || height > 16384))) {
    std::fprintf(stderr,
                 "usage: voxsurf_generate_tile_fogs DIR [WxH]   (WxH: the image size, default 640x480)\n");
    return 2;
  }
  try {
    openvdb::initialize();
    const fs::path dir = argv[1];
    fs::create_directories(dir);
    const openvdb::Vec3f c(10.3f, -4.1f, 7.7f);
    write(dir, "ball", fogBall(75.0f, c, 0.5f, 0.5f), 0.5, openvdb::Vec3d(10.3, -4.1, 7.7), 450.0, width,
          height);
    auto twin = fogBall(40.0f, openvdb::Vec3f(0, 0, 0), 1.0f, 0.3f);
    openvdb::tools::compMax(*twin, *fogBall(40.0f, openvdb::Vec3f(3000, 3000, 3000), 1.0f, 0.3f));
    write(dir, "twin", twin, 1.0, openvdb::Vec3d(1500, 1500, 1500), 6000.0, width, height);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "voxsurf_generate_tile_fogs: %s\n", e.what());
    return 1;
  }
}
