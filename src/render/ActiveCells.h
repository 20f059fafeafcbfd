#pragma once
// Empty-space skipping: which volume cells can have non-zero extinction under a transfer
// function. Trilinear values in a cell lie within its 8 corner values, and the blended
// gradient's magnitude is at most the largest corner gradient magnitude, so a cell is inactive
// when no value in [min, max] has table opacity and no iso-contour shell
// |f_v - f| <= r |grad f| can reach [min, max]. Skipping inactive cells is exact: every sample
// there has sigma = 0. One byte per cell, built once per (field, transfer function).
#include <cstdint>
#include <vector>

#include "field/ScalarField.h"
#include "shading/TransferFunction.h"

namespace voxsurf {

class ActiveCells {
 public:
  ActiveCells() = default;  ///< empty: every cell active
  ActiveCells(const ScalarField& field, const TransferFunction& tf);

  bool active(const CellIndex& c, const Lattice& lattice) const {
    return m_active.empty() || m_active[lattice.cellId(c)] != 0;
  }
  std::size_t activeCount() const;
  std::size_t cellCount() const { return m_active.size(); }

 private:
  std::vector<std::uint8_t> m_active;
};

}  // namespace voxsurf
