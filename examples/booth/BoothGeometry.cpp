#include "booth/BoothGeometry.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <numbers>
#include <tuple>
#include <utility>

#include "base/Error.h"

namespace voxsurf::booth {
namespace {

// Parts of one mesh that would otherwise touch (leg and top, rod and housing) are kept this far
// apart so no two solids share a face: coplanar in/out hits would make the inside counter
// depend on the order of equal t values.
constexpr double kPartGap = 0.001;

std::uint32_t addVertex(PolygonMesh& m, const Vec3& p) {
  m.positions.push_back(p);
  return std::uint32_t(m.positions.size() - 1);
}

/// Adds a planar convex face; reverses it if its winding disagrees with `outward`.
void addFace(PolygonMesh& m, std::vector<std::uint32_t> ids, std::vector<Vec3> normals, const Vec3& outward) {
  const Vec3& a = m.positions[ids[0]];
  const Vec3 n = cross(m.positions[ids[1]] - a, m.positions[ids[2]] - a);
  if (dot(n, outward) < 0) {
    std::reverse(ids.begin() + 1, ids.end());
    std::reverse(normals.begin() + 1, normals.end());
  }
  m.faces.push_back({std::move(ids), std::move(normals)});
}

void addFlatFace(PolygonMesh& m, std::vector<std::uint32_t> ids, const Vec3& outward) {
  const Vec3 n = normalize(outward);
  std::vector<Vec3> normals(ids.size(), n);
  addFace(m, std::move(ids), std::move(normals), n);
}

/// Closed axis-aligned box, 6 quads.
void addBox(PolygonMesh& m, const Vec3& lo, const Vec3& hi) {
  std::uint32_t v[2][2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        v[i][j][k] = addVertex(m, {i ? hi.x : lo.x, j ? hi.y : lo.y, k ? hi.z : lo.z});
  for (int s = 0; s < 2; ++s) {
    const double sign = s ? 1.0 : -1.0;
    addFlatFace(m, {v[s][0][0], v[s][1][0], v[s][1][1], v[s][0][1]}, {sign, 0, 0});
    addFlatFace(m, {v[0][s][0], v[1][s][0], v[1][s][1], v[0][s][1]}, {0, sign, 0});
    addFlatFace(m, {v[0][0][s], v[1][0][s], v[1][1][s], v[0][1][s]}, {0, 0, sign});
  }
}

/// Closed vertical prism with a regular `sides`-gon section: radial corner normals on the
/// sides (so it shades like a cylinder), flat caps. sides + 2 polygons.
void addCylinderPrism(PolygonMesh& m, double cx, double cy, double radius, double z0, double z1, int sides) {
  std::vector<std::uint32_t> bottom, top;
  std::vector<Vec3> radial;
  for (int i = 0; i < sides; ++i) {
    const double a = 2.0 * std::numbers::pi * (i + 0.5) / sides;
    const Vec3 r{std::cos(a), std::sin(a), 0};
    radial.push_back(r);
    bottom.push_back(addVertex(m, {cx + radius * r.x, cy + radius * r.y, z0}));
    top.push_back(addVertex(m, {cx + radius * r.x, cy + radius * r.y, z1}));
  }
  for (int i = 0; i < sides; ++i) {
    const int n = (i + 1) % sides;
    const Vec3 outward = normalize(radial[std::size_t(i)] + radial[std::size_t(n)]);
    addFace(m, {bottom[i], bottom[n], top[n], top[i]},
            {radial[std::size_t(i)], radial[std::size_t(n)], radial[std::size_t(n)], radial[std::size_t(i)]},
            outward);
  }
  addFlatFace(m, top, {0, 0, 1});
  addFlatFace(m, bottom, {0, 0, -1});
}

/// Breakpoints of bars of width `barWidth` centred at i * length / (count - 1), clipped to
/// [0, length]: cell 2i is bar i, cell 2i+1 the opening after it.
std::vector<double> barBreakpoints(double length, int count, double barWidth) {
  std::vector<double> b{0.0};
  for (int i = 0; i < count; ++i) {
    const double c = length * i / (count - 1);
    if (i > 0) b.push_back(c - barWidth / 2);
    if (i + 1 < count) b.push_back(c + barWidth / 2);
  }
  b.push_back(length);
  return b;
}

}  // namespace

PolygonMesh makeTable(const BoothLayout& L) {
  PolygonMesh m;
  m.name = "table";
  const Vec3& c = L.tableCentre;
  addBox(m, {c.x - L.tableHalfX, c.y - L.tableHalfY, c.z - L.topThickness},
         {c.x + L.tableHalfX, c.y + L.tableHalfY, c.z});
  const double legTop = c.z - L.topThickness - kPartGap;
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2) {
      const double outerX = c.x + sx * (L.tableHalfX - L.legInset);
      const double outerY = c.y + sy * (L.tableHalfY - L.legInset);
      const double innerX = outerX - sx * L.legSide;
      const double innerY = outerY - sy * L.legSide;
      addBox(m, {std::min(outerX, innerX), std::min(outerY, innerY), 0.0},
             {std::max(outerX, innerX), std::max(outerY, innerY), legTop});
    }
  return m;
}

PolygonMesh makeBalancer(const BoothLayout& L) {
  PolygonMesh m;
  m.name = "balancer";
  const Vec3& w = L.workPoint;
  const double toolTip = w.z + 0.10, toolTop = 1.25, housingTop = 1.41;
  addCylinderPrism(m, w.x, w.y, 0.035, toolTip, toolTop, 8);
  addBox(m, {w.x - 0.11, w.y - 0.07, toolTop + kPartGap}, {w.x + 0.11, w.y + 0.07, housingTop});
  addBox(m, {w.x - 0.01, w.y - 0.01, housingTop + kPartGap}, {w.x + 0.01, w.y + 0.01, L.height});
  return m;
}

PolygonMesh makeCeilingGrid(const BoothLayout& L) {
  PolygonMesh m;
  m.name = "ceiling_grid";
  const std::vector<double> bx = barBreakpoints(L.width, L.gridBarsAlongX, L.gridBarWidth);
  const std::vector<double> by = barBreakpoints(L.depth, L.gridBarsAlongY, L.gridBarWidth);
  std::map<std::pair<std::size_t, std::size_t>, std::uint32_t> ids;
  auto vertex = [&](std::size_t i, std::size_t j) {
    auto [it, inserted] = ids.try_emplace({i, j}, 0);
    if (inserted) it->second = addVertex(m, {bx[i], by[j], L.gridHeight});
    return it->second;
  };
  for (std::size_t j = 0; j + 1 < by.size(); ++j)
    for (std::size_t i = 0; i + 1 < bx.size(); ++i) {
      if (i % 2 == 1 && j % 2 == 1) continue;  // an opening (filter panel)
      addFlatFace(m, {vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)}, {0, 0, -1});
    }
  return m;
}

PolygonMesh makeLights(const BoothLayout& L) {
  PolygonMesh m;
  m.name = "lights";
  const double halfWidth = 0.075, halfLength = 0.6, top = L.gridHeight - 0.01, bottom = top - 0.06;
  for (double x : {L.width / 3.0, 2.0 * L.width / 3.0})
    addBox(m, {x - halfWidth, L.depth / 2 - halfLength, bottom},
           {x + halfWidth, L.depth / 2 + halfLength, top});
  return m;
}

std::vector<PolygonMesh> makeBoothMeshes(const BoothLayout& layout) {
  return {makeTable(layout), makeBalancer(layout), makeCeilingGrid(layout), makeLights(layout)};
}

bool isClosedPolygonMesh(const PolygonMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const PolygonFace& f : mesh.faces)
    for (std::size_t i = 0; i < f.vertices.size(); ++i)
      ++directed[{f.vertices[i], f.vertices[(i + 1) % f.vertices.size()]}];
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto twin = directed.find({edge.second, edge.first});
    if (twin == directed.end() || twin->second != 1) return false;
  }
  return !directed.empty();
}

TriangleMesh toTriangleMesh(const PolygonMesh& mesh) {
  TriangleMesh t;
  t.name = mesh.name;
  t.positions = mesh.positions;
  for (const PolygonFace& f : mesh.faces)
    for (std::size_t i = 1; i + 1 < f.vertices.size(); ++i) {
      t.triangles.push_back({f.vertices[0], f.vertices[i], f.vertices[i + 1]});
      t.cornerNormals.push_back({Vec3f(f.normals[0]), Vec3f(f.normals[i]), Vec3f(f.normals[i + 1])});
    }
  t.closed = isClosedPolygonMesh(mesh);
  return t;
}

void writeObj(const std::filesystem::path& file, const PolygonMesh& mesh) {
  std::ofstream out(file);
  if (!out)
    throw RenderError("cannot write " + file.string() + ": check that the directory exists and is writable");
  out << std::setprecision(9);
  out << "# voxsurf clean-booth example (Miyazawa & Sugimoto, section 5): " << mesh.name << ", "
      << mesh.polygonCount() << " polygons, metres, z up, faces CCW seen from outside\n";
  out << "o " << mesh.name << '\n';
  for (const Vec3& p : mesh.positions) out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
  std::map<std::tuple<double, double, double>, std::size_t> normalIds;
  std::vector<std::vector<std::size_t>> faceNormalIds;
  for (const PolygonFace& f : mesh.faces) {
    std::vector<std::size_t>& ids = faceNormalIds.emplace_back();
    for (const Vec3& n : f.normals) {
      auto [it, inserted] = normalIds.try_emplace({n.x, n.y, n.z}, normalIds.size() + 1);
      if (inserted) out << "vn " << n.x << ' ' << n.y << ' ' << n.z << '\n';
      ids.push_back(it->second);
    }
  }
  for (std::size_t fi = 0; fi < mesh.faces.size(); ++fi) {
    out << 'f';
    const PolygonFace& f = mesh.faces[fi];
    for (std::size_t i = 0; i < f.vertices.size(); ++i)
      out << ' ' << f.vertices[i] + 1 << "//" << faceNormalIds[fi][i];
    out << '\n';
  }
  if (!out) throw RenderError("error while writing " + file.string());
}

}  // namespace voxsurf::booth
