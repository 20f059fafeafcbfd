// Writes the seed corpora of the fuzz targets into <dir>/<target>/: small valid files of every
// kind, made by voxsurf's own writers (every .vtk and .vtr encoding and compressor), so the
// fuzzer starts from inputs that reach deep into each reader. Run by the build (fuzz_seeds).
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "field/ScalarField.h"
#include "meshio/MeshLoader.h"
#include "surface/TriangleMesh.h"
#include "volumeio/PvdReader.h"
#include "volumeio/VtkRectilinear.h"
#include "volumeio/VtrWriter.h"

namespace fs = std::filesystem;
using namespace voxsurf;

namespace {
void text(const fs::path& file, const std::string& s) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << s;
}

ScalarField smallField() {
  Lattice l({0, 0.5, 2}, {0, 1}, {-1, 0, 1e-3, 2});
  std::vector<float> v(l.totalNodes());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = float(i) / float(v.size());
  return ScalarField(std::move(l), std::move(v), "density");
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const fs::path dir = argv[1];
  for (const char* t : {"vtk", "vtr", "pvd", "mesh", "scene"}) fs::create_directories(dir / t);
  const ScalarField f = smallField();
  writeVtkRectilinear(dir / "vtk/binary.vtk", f, VtkEncoding::Binary);
  writeVtkRectilinear(dir / "vtk/ascii.vtk", f, VtkEncoding::Ascii);
  text(dir / "vtk/cells.vtk",
       "# vtk DataFile Version 3.0\nc\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 2 2 3\nX_COORDINATES 2 "
       "float\n0 "
       "1\nY_COORDINATES 2 float\n0 1\nZ_COORDINATES 3 double\n0 1 2\nCELL_DATA 2\nSCALARS p float "
       "1\nLOOKUP_TABLE "
       "default\n0.5 nan\n");
  int n = 0;
  for (const auto enc :
       {VtrEncoding::Ascii, VtrEncoding::Base64, VtrEncoding::AppendedRaw, VtrEncoding::AppendedBase64})
    for (const auto c :
         {VtrCompression::None, VtrCompression::ZLib, VtrCompression::LZ4, VtrCompression::LZMA}) {
      if (enc == VtrEncoding::Ascii && c != VtrCompression::None) continue;
      writeVtr(dir / ("vtr/seed" + std::to_string(n++) + ".vtr"), f, enc, c,
               n % 2 ? VtrHeaderType::UInt32 : VtrHeaderType::UInt64);
    }
  writePvd(dir / "pvd/steps.pvd", {{0.0, "a.vtr", 0}, {0.5, "b.vtk", 0}, {1.0, "c.vdb", 1}});
  TriangleMesh cube;
  cube.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  cube.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                    {2, 3, 7}, {2, 7, 6}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
  saveMeshObj(dir / "mesh/cube.obj.tmp", cube);
  {
    std::ifstream in(dir / "mesh/cube.obj.tmp", std::ios::binary);
    const std::string obj((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text(dir / "mesh/obj", std::string(1, char(0)) + obj + "vn 0 0 1\nf 1//1 2//1 3//1\n");
    // Face lines with a '#', whose corners OpenMesh reads past it (ObjCheck.cpp).
    text(dir / "mesh/obj-comment",
         std::string(1, char(0)) + obj + "vt 0 0\nf 1/1 2/1 3/1 # a comment\nf 4 5 6 # 7/1\n");
  }
  fs::remove(dir / "mesh/cube.obj.tmp");
  text(dir / "mesh/off",
       std::string(1, char(1)) + "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  text(dir / "mesh/ply",
       std::string(1, char(2)) +
           "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
           "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
           "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  text(dir / "mesh/stl",
       std::string(1, char(3)) +
           "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
           "endloop\nendfacet\nendsolid t\n");
  text(
      dir / "scene/full.yaml",
      "volume: {file: booth.vtk, array: density}\n"
      "transfer_function:\n  points: [{value: 0, color: [0, 0, 1], opacity: 0.0}, {value: 1, opacity: 0.5}]\n"
      "  iso_contours: [{value: 0.4, opacity: 0.5, color: [1, 1, 1]}]\n"
      "volume_shading: {enabled: true}\n"
      "materials: {steel: {color: [0.7, 0.7, 0.75], translucent: true, kt0: 0.6}}\n"
      "meshes: [{file: cube.obj, material: steel, translate: [1, 2, 3], scale: 2}]\n"
      "lighting: {ambient: 0.2}\n"
      "camera: {position: [1, -5, 0.75], look_at: [1, 1, 0.75], up: [0, 0, 1], fov: 40}\n"
      "image: {width: 64, height: 48, background: [0, 0, 0]}\n"
      "render: {step: 0.01, index: exact, sampling: lattice, max_samples: 1e9}\n"
      "output: {exr: out/a.exr, pixel_type: float, png: out/a.png}\n");
  text(dir / "scene/animation.yaml",
       "animation: {frames: 1-24, fps: 24}\nvolume: {sequence: 'plume.####.vdb', interpolation: linear}\n"
       "camera: {orbit: {center: [0, 0, 0], radius: 5, start_degrees: 0, end_degrees: 360}}\n"
       "stereo: {eye_separation: 0.1}\n");
  return 0;
}
