#include "surface/TriangleMesh.h"

#include <algorithm>
#include <map>
#include <utility>

namespace voxsurf {

void setFlatNormals(TriangleMesh& m) {
  m.cornerNormals.resize(m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3f n(normalize(faceNormal(m, t)));
    m.cornerNormals[t] = {n, n, n};
  }
}

bool isClosedTriangleMesh(const TriangleMesh& m) {
  if (m.triangles.empty()) return false;
  // Directed edge counts: closed and consistently oriented <=> every directed edge (a,b) occurs
  // exactly once and its reverse (b,a) exactly once.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto rev = directed.find({edge.second, edge.first});
    if (rev == directed.end() || rev->second != 1) return false;
  }
  return true;
}

}  // namespace voxsurf
