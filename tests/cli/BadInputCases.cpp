#include "cli/BadInputCases.h"

#include <cstdint>
#include <cstring>

namespace voxsurf::test {

namespace {

std::string gridVtk(const std::string& header = "DIMENSIONS 3 3 3\n", const std::string& x = "0 0.5 2",
                    const std::string& data = "POINT_DATA 27\n", int values = 27,
                    const std::string& z = "0 1 1.5") {
  std::string v;
  for (int n = 0; n < values; ++n) v += std::to_string(double(n) / 26.0) + (n % 9 == 8 ? "\n" : " ");
  return "# vtk DataFile Version 3.0\nbad input table grid\nASCII\nDATASET RECTILINEAR_GRID\n" + header +
         "X_COORDINATES 3 float\n" + x + "\nY_COORDINATES 3 float\n0 1 2\nZ_COORDINATES 3 float\n" + z +
         "\n" + data + "SCALARS density float 1\nLOOKUP_TABLE default\n" + v;
}

const char* const kCubeObj =
    "v 0.5 0.5 0.25\nv 1.5 0.5 0.25\nv 1.5 1.5 0.25\nv 0.5 1.5 0.25\n"
    "v 0.5 0.5 1.25\nv 1.5 0.5 1.25\nv 1.5 1.5 1.25\nv 0.5 1.5 1.25\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 1 5 8 4\nf 2 3 7 6\n";

/// The scene with its volume line, mesh line and extra lines replaced.
std::string scene(const std::string& volume = "volume: {file: grid.vtk}\n",
                  const std::string& meshes = "meshes: [{file: cube.obj}]\n", const std::string& extra = "") {
  return volume +
         "transfer_function:\n"
         "  points: [{value: 0, color: [0, 0, 1], opacity: 0.2}, {value: 1, color: [1, 0.5, 0], opacity: "
         "0.8}]\n" +
         meshes +
         "camera: {position: [1, -5, 0.75], look_at: [1, 1, 0.75]}\n"
         "image: {width: 16, height: 12}\n"
         "output: {exr: out/a.exr}\n" +
         extra;
}

std::string meshScene(const std::string& file) { return scene("", "meshes: [{file: " + file + "}]\n"); }
std::string volumeScene(const std::string& line) { return scene(line, ""); }

std::string vtr(const std::string& pieceExtent, const std::string& data, const std::string& rootExtra = "") {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"RectilinearGrid\" version=\"0.1\" "
         "byte_order=\"LittleEndian\"" +
         rootExtra + ">\n<RectilinearGrid WholeExtent=\"" + pieceExtent + "\">\n<Piece Extent=\"" +
         pieceExtent + "\">\n<PointData Scalars=\"d\">\n" + data +
         "</PointData>\n<Coordinates>\n"
         "<DataArray type=\"Float32\" format=\"ascii\">0 1</DataArray>\n"
         "<DataArray type=\"Float32\" format=\"ascii\">0 1</DataArray>\n"
         "<DataArray type=\"Float32\" format=\"ascii\">0 1</DataArray>\n"
         "</Coordinates>\n</Piece>\n</RectilinearGrid>\n</VTKFile>\n";
}
const char* const kVtrValues =
    "<DataArray type=\"Float32\" Name=\"d\" format=\"ascii\">0 1 0 1 0 1 0 1</DataArray>\n";

std::string pvd(const std::string& dataSets) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n" + dataSets +
         "</Collection>\n</VTKFile>\n";
}

std::string binaryStl(std::uint32_t claimed, int present) {
  std::string s(80, ' ');
  s.append(reinterpret_cast<const char*>(&claimed), 4);
  for (int t = 0; t < present; ++t) {
    const float v[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
    s.append(reinterpret_cast<const char*>(v), sizeof v);
    s.append(2, '\0');
  }
  return s;
}

const std::vector<std::string> kRender = {"render", "scene.yaml"};
const std::vector<std::string> kInfo = {"info", "scene.yaml"};

}  // namespace

std::map<std::string, std::string> defaultBadInputFiles() {
  return {{"grid.vtk", gridVtk()}, {"cube.obj", kCubeObj}, {"scene.yaml", scene()}};
}

std::vector<BadInput> badInputCases() {
  std::vector<BadInput> c;
  const auto add = [&](std::string input, std::string does, std::map<std::string, std::string> files,
                       std::vector<std::string> args, int exitCode, std::string expect) {
    c.push_back(
        {std::move(input), std::move(does), std::move(files), std::move(args), exitCode, std::move(expect)});
  };
  // --- command line -----------------------------------------------------------------------
  add("scene file that does not exist", "refuses", {}, {"render", "nowhere.yaml"}, 2, "nowhere.yaml");
  add("unknown option `--fast`", "refuses, names the option", {}, {"render", "scene.yaml", "--fast"}, 2,
      "--fast");
  add("`--size 0x12`", "refuses, names the flag", {}, {"render", "scene.yaml", "--size", "0x12"}, 2,
      "--size");
  add("`--frames 5-1`", "refuses, names the flag", {}, {"render", "scene.yaml", "--frames", "5-1"}, 2,
      "--frames");
  add("`--out a.png` (not .exr)", "refuses", {}, {"render", "scene.yaml", "--out", "a.png"}, 2,
      "must end in .exr");
  add("`--step -1`", "refuses, names the flag", {}, {"render", "scene.yaml", "--step", "-1"}, 2, "--step");
  // --- scene files ------------------------------------------------------------------------
  add("empty scene file", "refuses, says what a scene needs", {{"scene.yaml", ""}}, kRender, 2, "empty");
  add("YAML syntax error (unclosed `[`)", "refuses at line:col",
      {{"scene.yaml", "camera: {position: [1, 2, 3}\n"}}, kRender, 2, "scene.yaml:1:");
  add("YAML nested 5000 levels deep", "refuses at line:col, names the nesting",
      {{"scene.yaml", "a: " + std::string(5000, '[') + std::string(5000, ']') + "\n"}}, kRender, 2,
      "YAML nesting deeper than");
  add("NUL byte in the scene", "refuses at line:col, names the NUL byte",
      {{"scene.yaml", std::string("camera: {position: [0, 0, \0 1]}\n", 33)}}, kRender, 2, "NUL byte");
  add("unknown key (`render: {stpe: 1}`)", "refuses at line:col with a suggestion",
      {{"scene.yaml", scene() + "render: {stpe: 1}\n"}}, kRender, 2, "did you mean 'step'");
  add("wrong type (`render.step: abc`)", "refuses at line:col",
      {{"scene.yaml", scene() + "render: {step: abc}\n"}}, kRender, 2, "render.step must be a number");
  add("out of range (`render.tile_size: 0`)", "refuses at line:col",
      {{"scene.yaml", volumeScene("volume: {file: grid.vtk}\n") + "render: {tile_size: 0}\n"}}, kRender, 2,
      "render.tile_size");
  add("unknown enum value (`render.index: fast`)", "refuses, lists the valid names",
      {{"scene.yaml", scene() + "render: {index: fast}\n"}}, kRender, 2, "exact");
  add("camera position equal to look_at", "refuses at line:col",
      {{"scene.yaml", "volume: {file: grid.vtk}\ncamera: {position: [1, 1, 1], look_at: [1, 1, 1]}\n"}},
      kRender, 2, "camera");
  // --- work bound -------------------------------------------------------------------------
  add("`render.step: 1e-12`", "refuses before rendering: names the step, the estimate and the narrowest cell",
      {{"scene.yaml", scene() + "render: {step: 1e-12}\n"}}, kRender, 2,
      "the step 1e-12 (render.step or --step)");
  add("`render.step: 1e-12` with `info`", "prints the plan and warns (the render would be refused)",
      {{"scene.yaml", scene() + "render: {step: 1e-12}\n"}}, kInfo, 0, "warning:");
  add("`render.target_error: 1e-7` that needs a step finer than `render.max_samples: 4000` allows",
      "refuses: the step search never goes finer than the bound, names both keys",
      {{"scene.yaml",
        volumeScene("volume: {file: grid.vtk}\n") + "render: {target_error: 1e-7, max_samples: 4000}\n"}},
      kRender, 2, "cannot be met within render.max_samples");
  add("grid with 1e-9-wide cells along z, automatic step (ran forever)",
      "renders: the thin axis does not set the step, its cells are still sampled",
      {{"grid.vtk", gridVtk("DIMENSIONS 3 3 3\n", "0 0.5 2", "POINT_DATA 27\n", 27, "0 1e-9 2e-9")},
       {"scene.yaml", volumeScene("volume: {file: grid.vtk}\n")}},
      {"render", "scene.yaml", "--quiet"}, 0, "");
  add("grid with 1e-9-wide cells, `info`", "prints the plan with the work estimate, no warning",
      {{"grid.vtk", gridVtk("DIMENSIONS 3 3 3\n", "0 0.5 2", "POINT_DATA 27\n", 27, "0 1e-9 2e-9")},
       {"scene.yaml", volumeScene("volume: {file: grid.vtk}\n")}},
      {"info", "scene.yaml"}, 0, "");
  // --- legacy VTK -------------------------------------------------------------------------
  add("volume file that does not exist", "refuses at line:col",
      {{"scene.yaml", volumeScene("volume: {file: no.vtk}\n")}}, kRender, 2, "no.vtk");
  add("empty .vtk", "refuses, names the file",
      {{"empty.vtk", ""}, {"scene.yaml", volumeScene("volume: {file: empty.vtk}\n")}}, kRender, 2,
      "empty.vtk");
  add(".vtk that is plain text", "refuses, names the file and how it starts", {{"grid.vtk", "hello world\n"}},
      kRender, 2, "grid.vtk");
  add(".vtk that is an XML VTK file", "refuses, tells to use .vtr",
      {{"grid.vtk", vtr("0 1 0 1 0 1", kVtrValues)}}, kRender, 2, ".vtr");
  add(".vtk cut off inside the values", "refuses, says how many values are missing",
      {{"grid.vtk", gridVtk().substr(0, gridVtk().size() - 40)}}, kRender, 2, "grid.vtk");
  add(".vtk with absurd dimensions (100000^3)", "refuses without allocating",
      {{"grid.vtk", gridVtk("DIMENSIONS 100000 100000 100000\n")}}, kRender, 2, "grid.vtk");
  add(".vtk with coordinates not increasing", "refuses, names the line",
      {{"grid.vtk", gridVtk("DIMENSIONS 3 3 3\n", "0 2 1")}}, kRender, 2, "not strictly increasing");
  add(".vtk with a NaN coordinate", "refuses, names the axis",
      {{"grid.vtk", gridVtk("DIMENSIONS 3 3 3\n", "0 nan 2")}}, kRender, 2, "grid.vtk");
  add(".vtk with fewer coordinates than DIMENSIONS", "refuses", {{"grid.vtk", gridVtk("DIMENSIONS 4 3 3\n")}},
      kRender, 2, "grid.vtk");
  add(".vtk with a scalar array name not in the file", "refuses, lists the arrays",
      {{"scene.yaml", volumeScene("volume: {file: grid.vtk, array: pressure}\n")}}, kRender, 2, "pressure");
  add(".vtk CELL_DATA whose count is not the grid's cells", "refuses, names both counts",
      {{"grid.vtk", gridVtk("DIMENSIONS 3 3 3\n", "0 0.5 2", "CELL_DATA 27\n")}}, kRender, 2,
      "the cell count must be (nx-1)*(ny-1)*(nz-1)");
  add("`volume.cell_data: constant` for a .vtk of POINT_DATA", "refuses at the key's line:col",
      {{"scene.yaml", scene("volume:\n  file: grid.vtk\n  cell_data: constant\n")}}, kRender, 2,
      "scene.yaml:3:3: volume.cell_data:");
  add("`volume.cell_data` for a .vdb", "refuses at the key's line:col",
      {{"scene.yaml", volumeScene("volume: {file: grid.vdb, cell_data: nodes}\n")}}, kRender, 2,
      "scene.yaml:1:26: volume.cell_data applies only");
  add("`volume.cell_data: const` (unknown value)", "refuses, suggests `constant`",
      {{"scene.yaml", volumeScene("volume: {file: grid.vtk, cell_data: const}\n")}}, kRender, 2,
      "did you mean 'constant'");
  // --- VTK XML .vtr -----------------------------------------------------------------------
  add(".vtr cut off in the middle", "refuses, names the file",
      {{"v.vtr", vtr("0 1 0 1 0 1", kVtrValues).substr(0, 200)},
       {"scene.yaml", volumeScene("volume: {file: v.vtr}\n")}},
      kRender, 2, "v.vtr");
  add("empty .vtr", "refuses, names the file",
      {{"empty.vtr", ""}, {"scene.yaml", volumeScene("volume: {file: empty.vtr}\n")}}, kRender, 2,
      "empty.vtr");
  add(".vtr with fewer values than its extent", "refuses, says how many",
      {{"v.vtr",
        vtr("0 1 0 1 0 1", "<DataArray type=\"Float32\" Name=\"d\" format=\"ascii\">0 1 0</DataArray>\n")},
       {"scene.yaml", volumeScene("volume: {file: v.vtr}\n")}},
      kRender, 2, "v.vtr");
  add(".vtr compressed with an unknown compressor", "refuses, names the compressor",
      {{"v.vtr", vtr("0 1 0 1 0 1", kVtrValues, " compressor=\"vtkBrotliDataCompressor\"")},
       {"scene.yaml", volumeScene("volume: {file: v.vtr}\n")}},
      kRender, 2, "vtkBrotliDataCompressor");
  add(".vtr that is a legacy VTK file", "refuses, names the file",
      {{"v.vtr", gridVtk()}, {"scene.yaml", volumeScene("volume: {file: v.vtr}\n")}}, kRender, 2, "v.vtr");
  // --- ParaView .pvd ----------------------------------------------------------------------
  add(".pvd whose DataSet is another .pvd", "refuses with a .pvd message (collections do not nest)",
      {{"a.pvd", pvd("<DataSet timestep=\"0\" file=\"b.pvd\"/>\n")},
       {"b.pvd", pvd("<DataSet timestep=\"0\" file=\"grid.vtk\"/>\n")},
       {"scene.yaml", volumeScene("volume: {pvd: a.pvd}\n")}},
      kRender, 2, "collections do not nest");
  add(".pvd given as `volume.file`", "refuses, tells to use volume.pvd",
      {{"a.pvd", pvd("<DataSet timestep=\"0\" file=\"grid.vtk\"/>\n")},
       {"scene.yaml", volumeScene("volume: {file: a.pvd}\n")}},
      kRender, 2, "volume.pvd");
  add(".pvd with no DataSet", "refuses",
      {{"a.pvd", pvd("")}, {"scene.yaml", volumeScene("volume: {pvd: a.pvd}\n")}}, kRender, 2,
      "no <DataSet>");
  add(".pvd that is not XML", "refuses, names the file",
      {{"a.pvd", "timestep 0 grid.vtk\n"}, {"scene.yaml", volumeScene("volume: {pvd: a.pvd}\n")}}, kRender, 2,
      "a.pvd");
  add(".pvd naming a data file that does not exist", "refuses, names the file",
      {{"a.pvd", pvd("<DataSet timestep=\"0\" file=\"gone.vtr\"/>\n")},
       {"scene.yaml", volumeScene("volume: {pvd: a.pvd}\n")}},
      kRender, 2, "gone.vtr");
  // --- OpenVDB -----------------------------------------------------------------------------
  add(".vdb that is plain text", "refuses, names the file",
      {{"v.vdb", "not a vdb\n"}, {"scene.yaml", volumeScene("volume: {file: v.vdb}\n")}}, kRender, 2,
      "v.vdb");
  // --- meshes -----------------------------------------------------------------------------
  add("mesh file that does not exist", "refuses at line:col", {{"scene.yaml", meshScene("gone.obj")}},
      kRender, 2, "gone.obj");
  add("mesh with an unknown extension (.xyz)", "refuses, lists the formats",
      {{"m.xyz", "1 2 3\n"}, {"scene.yaml", meshScene("m.xyz")}}, kRender, 2, "m.xyz");
  add("OBJ face with a non-numeric index and normals (was heap corruption)", "refuses, names the line",
      {{"m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 X2//1 3//1\n"},
       {"scene.yaml", meshScene("m.obj")}},
      kRender, 2, "line 5");
  add("OBJ vertex line with `nan` (was silently dropped)", "refuses, names the line",
      {{"m.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"}, {"scene.yaml", meshScene("m.obj")}}, kRender, 2,
      "line 2");
  add("OBJ face index past the last vertex", "refuses, names the line",
      {{"m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"}, {"scene.yaml", meshScene("m.obj")}}, kRender, 2,
      "line 4");
  add("OBJ face corner without a vertex after a `#` (was an abort in OpenMesh)", "refuses, names the line",
      {{"m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf # /2/0 /6 1/3\n"}, {"scene.yaml", meshScene("m.obj")}},
      kRender, 2, "line 4");
  add("empty OBJ", "refuses, says it has no faces",
      {{"empty.obj", ""}, {"scene.yaml", meshScene("empty.obj")}}, kRender, 2, "empty.obj");
  add("PLY header cut before end_header (was a hang)", "refuses at once",
      {{"m.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"},
       {"scene.yaml", meshScene("m.ply")}},
      kRender, 2, "end_header");
  add("PLY claiming 2e9 vertices (was bad_alloc, exit 1)", "refuses without allocating, names the file",
      {{"m.ply",
        "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\nproperty "
        "float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n"},
       {"scene.yaml", meshScene("m.ply")}},
      kRender, 2, "m.ply");
  add("OFF claiming 600 faces with 1 (was accepted)", "refuses, says what is missing",
      {{"m.off", "OFF\n3 600 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"}, {"scene.yaml", meshScene("m.off")}},
      kRender, 2, "m.off");
  add("binary STL claiming 10 triangles with 1", "refuses, names the size",
      {{"m.stl", binaryStl(10, 1)}, {"scene.yaml", meshScene("m.stl")}}, kRender, 2, "m.stl");
  add("OM file that is plain text", "refuses, names the file",
      {{"m.om", "not an om file\n"}, {"scene.yaml", meshScene("m.om")}}, kRender, 2, "m.om");
  // --- outputs ----------------------------------------------------------------------------
  add("output path that is a directory", "refuses before rendering (output failure)",
      {{"scene.yaml", scene() + ""}, {"out.exr/keep", "x"}}, {"render", "scene.yaml", "--out", "out.exr"}, 74,
      "it is a directory");
  return c;
}

}  // namespace voxsurf::test
