#include "booth/DustPlume.h"

#include <algorithm>
#include <cmath>

namespace voxsurf::booth {
namespace {

// Model constants, metres. See DustPlume.h for what each piece stands for.
constexpr double kCoreSigmaSide = 0.14;
constexpr double kCoreSigmaUp = 0.24;
constexpr double kLayerAmplitude = 1.0;
constexpr double kLayerDecay = 0.8;        ///< along the table top, from the work point
constexpr double kLayerThickness0 = 0.06;  ///< at the work point
constexpr double kLayerThicknessGrowth = 0.12;
constexpr double kCurtainWidth0 = 0.03;
constexpr double kCurtainSpread = 0.12;  ///< growth of the curtain's width per metre of drop
constexpr double kCurtainDrift = 0.08;   ///< outward drift per metre of drop
constexpr double kCurtainDecay = 0.8;    ///< per metre of drop
constexpr double kShadowDepth = 0.02;    ///< under the table top the dust dies out this fast
constexpr double kEdgeSoftness = 0.01;   ///< width of the table footprint's smooth edge

double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

}  // namespace

double rawDustConcentration(const Vec3& p, const BoothLayout& L) {
  const Vec3& c = L.tableCentre;
  const Vec3& w = L.workPoint;
  const double zeta = p.z - c.z;  // height above the table top
  const double above = std::max(zeta, 0.0), below = std::max(-zeta, 0.0);
  const double rWork = std::hypot(p.x - w.x, p.y - w.y);

  // Horizontal distance to the table footprint and the footprint's nearest point.
  const double ex = std::clamp(p.x, c.x - L.tableHalfX, c.x + L.tableHalfX);
  const double ey = std::clamp(p.y, c.y - L.tableHalfY, c.y + L.tableHalfY);
  const double dOut = std::hypot(p.x - ex, p.y - ey);
  const double overTable = logistic((L.tableHalfX - std::abs(p.x - c.x)) / kEdgeSoftness) *
                           logistic((L.tableHalfY - std::abs(p.y - c.y)) / kEdgeSoftness);
  const double shadow = 1.0 - overTable * (1.0 - std::exp(-below / kShadowDepth));

  const double core = std::exp(-rWork * rWork / (2 * kCoreSigmaSide * kCoreSigmaSide)) *
                      std::exp(-zeta * zeta / (2 * kCoreSigmaUp * kCoreSigmaUp));

  const double thickness = kLayerThickness0 + kLayerThicknessGrowth * rWork;
  const double layer =
      kLayerAmplitude * std::exp(-rWork / kLayerDecay) * std::exp(-above / thickness) * overTable;

  const double rEdge = std::hypot(ex - w.x, ey - w.y);
  const double edgeAmplitude = kLayerAmplitude * std::exp(-rEdge / kLayerDecay);
  const double edgeThickness = kLayerThickness0 + kLayerThicknessGrowth * rEdge;
  const double width = kCurtainWidth0 + kCurtainSpread * below;
  const double offset = kCurtainDrift * below;  // starts at the edge, so layer and curtain join
  const double curtain = edgeAmplitude * std::sqrt(kCurtainWidth0 / width) *
                         std::exp(-below / kCurtainDecay) * std::exp(-above / edgeThickness) *
                         std::exp(-(dOut - offset) * (dOut - offset) / (2 * width * width)) *
                         (1.0 - overTable);

  return (core + layer) * shadow + curtain;
}

std::vector<float> dustValues(const Lattice& lattice, const BoothLayout& layout) {
  std::vector<double> raw(lattice.totalNodes());
  double peak = 0.0;
  for (int k = 0; k < lattice.nodeCount(2); ++k)
    for (int j = 0; j < lattice.nodeCount(1); ++j)
      for (int i = 0; i < lattice.nodeCount(0); ++i) {
        const double v =
            rawDustConcentration({lattice.coord(0, i), lattice.coord(1, j), lattice.coord(2, k)}, layout);
        raw[lattice.nodeId(i, j, k)] = v;
        peak = std::max(peak, v);
      }
  std::vector<float> values(raw.size());
  for (std::size_t n = 0; n < raw.size(); ++n)
    values[n] = peak > 0.0 ? float(std::min(raw[n] / peak, 1.0)) : 0.0f;
  return values;
}

ScalarField makeDustField(const Lattice& lattice, const BoothLayout& layout) {
  return ScalarField(lattice, dustValues(lattice, layout), "dust");
}

}  // namespace voxsurf::booth
