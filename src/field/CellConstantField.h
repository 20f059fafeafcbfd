#pragma once
// Scalar values constant over each cell of a Lattice: cell-centred data (legacy VTK CELL_DATA,
// .vtr CellData) read with `volume.cell_data: constant`. The value inside cell (i, j, k) is the
// cell's own value everywhere in the cell, so a ray piece inside one cell integrates it exactly
// (sigma times the piece length). For shading, each cell carries one gradient: non-uniform
// central differences of the neighbouring cells' values at their centres (ScalarField's
// formula on the lattice of cell centres), one-sided at the border and next to NaN cells, zero
// along an axis with one cell.
//
// The field is piecewiseConstant(): the integrator cuts every ray at every cell face so that
// each piece lies in one cell, and never samples it through node arrays (there are none).
// loadCell gives the cell value at all 8 corners (so a trilinear blend of them is the value) and
// the cell gradient at all 8. Non-finite cell values are NaN ("no data"): the cell is skipped.
#include <cstddef>
#include <string>
#include <vector>

#include "field/Volume.h"

namespace voxsurf {

class CellConstantField : public Volume {
 public:
  /// `cells` has lattice.totalCells() entries, x fastest. Throws InputError on a count mismatch.
  CellConstantField(Lattice lattice, std::vector<float> cells, std::string name = "scalars");

  const Lattice& lattice() const override { return m_lattice; }
  const std::string& name() const override { return m_name; }
  const Affine3& worldToVolume() const override { return m_identity; }
  std::unique_ptr<VolumeAccessor> makeAccessor() const override { return nullptr; }
  bool piecewiseConstant() const override { return true; }
  bool loadCell(const CellIndex& c, CellData& out, VolumeAccessor*) const override;
  bool loadCellValues(const CellIndex& c, float value[8], VolumeAccessor*) const override;
  BlockRange blockRange(const CellIndex& first, const CellIndex& end, bool withGradient,
                        VolumeAccessor*) const override;
  /// The value of the cell holding p (NaN outside the lattice or in a no-data cell).
  float valueAt(const Vec3& p, VolumeAccessor*) const override;
  std::size_t memoryBytes() const override { return m_values.size() * (sizeof(float) + sizeof(Vec3f)); }

  float value(const CellIndex& c) const { return m_values[m_lattice.cellId(c)]; }
  const Vec3f& gradient(const CellIndex& c) const { return m_gradients[m_lattice.cellId(c)]; }
  const std::vector<float>& values() const { return m_values; }
  std::size_t nonFiniteCount() const { return m_nonFinite; }

 private:
  void computeGradients();

  Lattice m_lattice;
  Affine3 m_identity;
  std::vector<float> m_values;
  std::vector<Vec3f> m_gradients;
  std::string m_name;
  std::size_t m_nonFinite = 0;
};

}  // namespace voxsurf
