#include "peer/PeerScene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "peer/FogGenerator.h"
#include "base/Error.h"
#include "base/FormatNumber.h"

namespace voxsurf::peer {

namespace {
std::string num(double v) { return formatNumber(v); }  // reads back exactly
std::string vec(double x, double y, double z) { return "[" + num(x) + ", " + num(y) + ", " + num(z) + "]"; }
std::string vec(const openvdb::Vec3d& v) { return vec(v.x(), v.y(), v.z()); }
}  // namespace

TransferFunctionDesc vdbRenderLook(float maxValue, double extinctionScale) {
  TransferFunctionDesc tf;
  tf.unitLength = 1.0;  // one voxel
  tf.tableSize = 1024;
  const Rgb c{float(kAlbedo), float(kAlbedo), float(kAlbedo)};
  const double cutoff = kVdbCutoff;
  const double top = std::max(double(maxValue), 2 * cutoff);
  auto point = [&](double v, double opacity) {
    TfControlPoint p;
    p.value = v;
    p.color = c;
    p.opacity = float(opacity);
    tf.points.push_back(p);
  };
  point(0.0, 0.0);
  point(cutoff * (1 - 1e-4), 0.0);  // vdb_render ignores densities below its cutoff
  // Opacity is interpolated linearly between points; 64 segments keep 1 - exp(-1.6 d) within
  // 0.1 % of its extinction.
  const int segments = 64;
  for (int i = 0; i <= segments; ++i) {
    const double v = cutoff + (top - cutoff) * double(i) / segments;
    point(v, -std::expm1(-extinctionScale * kExtinctionPerDensity * v));
  }
  return tf;
}

std::string sceneYaml(const SceneSpec& s) {
  std::ostringstream y;
  y << "# Written by voxsurf_peer_bench (docs/benchmarks-peer.md): the look of vdb_render's\n"
       "# default fog integrator without shadows and its default camera.\n";
  y << "volume: {file: " << s.volumeFile.generic_string() << "}\n\n";
  y << "transfer_function:\n  unit_length: " << num(s.transfer.unitLength) << "   # opacity = 1 - exp(-"
    << num(s.extinctionScale * kExtinctionPerDensity) << " density) per voxel\n"
    << "  table_size: " << s.transfer.tableSize << "\n  points:\n";
  for (const TfControlPoint& p : s.transfer.points)
    y << "    - {value: " << num(p.value) << ", color: " << vec(p.color.r, p.color.g, p.color.b)
      << ", opacity: " << num(p.opacity) << "}\n";
  y << "\nvolume_shading: {enabled: " << (s.shading ? "true" : "false")
    << ", emission: 0.3, diffuse: 0.7, specular: 0.2, shininess: 20}\n\n";
  // vdb_render's default light direction (0.3, 0.3, 0) points towards the light; voxsurf's
  // `direction` is the way the light travels.
  y << "lighting:\n  lights:\n    - {direction: [-0.3, -0.3, 0], intensity: 1}\n  headlight: false\n\n";
  const double fovX = s.camera.horizontalFovDegrees();
  y << "# vdb_render: -translate " << VdbRenderCamera::arg(s.camera.translate) << " -lookat "
    << VdbRenderCamera::arg(s.camera.lookAt) << " -up " << VdbRenderCamera::arg(s.camera.up) << ", focal "
    << num(s.camera.focalMm) << " mm, aperture " << num(s.camera.apertureMm) << " mm = " << num(fovX)
    << " degrees horizontal;\n# fov_y = 2 atan(tan(" << num(fovX) << " / 2) * " << s.height << " / "
    << s.width << ")\n";
  y << "camera: {projection: perspective, position: " << vec(s.camera.translate)
    << ", look_at: " << vec(s.camera.lookAt) << ", up: " << vec(s.camera.up)
    << ", fov_y: " << num(s.camera.fovYDegrees(s.width, s.height)) << "}\n\n";
  y << "image: {width: " << s.width << ", height: " << s.height << ", background: [0, 0, 0]}\n";
  y << "render: {step: " << num(s.step) << ", termination_opacity: " << num(s.terminationOpacity) << "}\n";
  return y.str();
}

void writeScene(const std::filesystem::path& path, const SceneSpec& spec) {
  std::ofstream out(path);
  out << sceneYaml(spec);
  if (!out.flush()) throw RenderError("cannot write scene " + path.string());
}

}  // namespace voxsurf::peer
