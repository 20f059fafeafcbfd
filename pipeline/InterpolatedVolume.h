#pragma once
// Linear interpolation between two time steps on the same lattice: (1 - w) a + w b for values
// and gradients, corner by corner (so the trilinear field along a ray is the blend of the two
// fields exactly). Holds both steps alive.
#include <memory>

#include "field/Volume.h"

namespace voxsurf {

class InterpolatedVolume : public Volume {
 public:
  /// Throws InputError unless a and b share lattice and map ("linear interpolation needs steps
  /// on the same lattice").
  InterpolatedVolume(std::shared_ptr<const Volume> a, std::shared_ptr<const Volume> b, double weightB);

  const Lattice& lattice() const override { return m_a->lattice(); }
  const Affine3& worldToVolume() const override { return m_a->worldToVolume(); }
  std::unique_ptr<VolumeAccessor> makeAccessor() const override;
  /// A blend of two cell-constant steps is constant per cell too.
  bool piecewiseConstant() const override { return m_a->piecewiseConstant() || m_b->piecewiseConstant(); }
  bool loadCell(const CellIndex& c, CellData& out, VolumeAccessor* accessor) const override;
  bool loadCellValues(const CellIndex& c, float value[8], VolumeAccessor* accessor) const override;
  bool loadNodes(const CellIndex& first, const CellIndex& count, float* values, Vec3f* gradients,
                 VolumeAccessor* accessor) const override;
  /// The union of both steps' ranges (a blend lies between them; its gradient is at most the
  /// larger bound); data only where both have it.
  BlockRange blockRange(const CellIndex& first, const CellIndex& end, bool withGradient,
                        VolumeAccessor* accessor) const override;
  float valueAt(const Vec3& p, VolumeAccessor* accessor) const override;
  const std::string& name() const override { return m_a->name(); }

  static bool sameLattice(const Volume& a, const Volume& b);

 private:
  std::shared_ptr<const Volume> m_a, m_b;
  double m_w;
};

}  // namespace voxsurf
