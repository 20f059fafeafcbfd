#pragma once
// Scalar values on the nodes of a Lattice, with node gradients, sampled trilinearly on the real
// (non-uniform) corner coordinates.
//
// Non-finite policy: NaN and +-Inf node values are stored as NaN ("no data"). A sample whose
// interpolation touches a NaN corner returns NaN and the integrator treats it as fully
// transparent; node gradients skip NaN neighbours (one-sided, or zero if both are missing), so
// finite neighbours keep finite gradients.
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "base/Vec3.h"
#include "field/Volume.h"
#include "lattice/Lattice.h"

namespace voxsurf {

struct FieldSample {
  float value = 0;   ///< NaN when the cell touches a no-data node
  Vec3f gradient{};  ///< d value / d world, trilinear blend of node gradients
};

class ScalarField : public Volume {
 public:
  ScalarField() = default;
  /// `values` has lattice.totalNodes() entries, x fastest. Throws InputError on a count mismatch.
  ScalarField(Lattice lattice, std::vector<float> values, std::string name = "scalars");

  const Lattice& lattice() const override { return m_lattice; }
  const std::string& name() const override { return m_name; }
  const Affine3& worldToVolume() const override { return m_identity; }
  std::unique_ptr<VolumeAccessor> makeAccessor() const override { return nullptr; }
  bool loadCell(const CellIndex& c, CellData& out, VolumeAccessor*) const override;
  bool loadCellValues(const CellIndex& c, float value[8], VolumeAccessor*) const override;
  /// Over the block's nodes: their finite values and node gradients (a NaN node means the cells
  /// around it have no data).
  BlockRange blockRange(const CellIndex& first, const CellIndex& end, bool withGradient,
                        VolumeAccessor*) const override;
  float valueAt(const Vec3& p, VolumeAccessor*) const override;
  bool loadNodes(const CellIndex& first, const CellIndex& count, float* values, Vec3f* gradients,
                 VolumeAccessor*) const override;
  bool denseNodes(bool withGradient, DenseNodes& out) const override;
  /// Values and node gradients (counted even before they are computed: the bound a resident
  /// limit needs, and no read of a vector another thread may be filling).
  std::size_t memoryBytes() const override { return m_values.size() * (sizeof(float) + sizeof(Vec3f)); }
  float value(int i, int j, int k) const { return m_values[m_lattice.nodeId(i, j, k)]; }
  const Vec3f& nodeGradient(int i, int j, int k) const { return gradients()[m_lattice.nodeId(i, j, k)]; }
  /// All node gradients, x fastest. Computed on first use (thread-safe, in parallel): a scene
  /// that shades nothing by gradient never pays for them (3 floats per node).
  const std::vector<Vec3f>& gradients() const {
    std::call_once(*m_gradients.once, [this] { computeGradients(); });
    return m_gradients.data;
  }
  const std::vector<float>& values() const { return m_values; }
  std::size_t nonFiniteCount() const { return m_nonFinite; }
  float minValue() const { return m_min; }  ///< over finite nodes
  float maxValue() const { return m_max; }

  /// Trilinear value and gradient at world point p inside cell c (p is clamped to the cell).
  FieldSample sample(const CellIndex& c, const Vec3& p) const;
  /// Value only (cheaper); NaN on no-data.
  float sampleValue(const CellIndex& c, const Vec3& p) const;
  /// Locates the cell holding p (clamping to the lattice box); false when p is outside it.
  bool locate(const Vec3& p, CellIndex& c) const;

 private:
  void computeGradients() const;

  Lattice m_lattice;
  Affine3 m_identity;
  std::vector<float> m_values;
  // Lazy (see gradients()). The flag lives on the heap so the field stays movable; a copy
  // starts without gradients and computes its own on first use.
  struct LazyGradients {
    std::unique_ptr<std::once_flag> once = std::make_unique<std::once_flag>();
    std::vector<Vec3f> data;
    LazyGradients() = default;
    LazyGradients(const LazyGradients&) : LazyGradients() {}
    LazyGradients& operator=(const LazyGradients&) {
      once = std::make_unique<std::once_flag>();
      data.clear();
      return *this;
    }
    LazyGradients(LazyGradients&&) noexcept = default;
    LazyGradients& operator=(LazyGradients&&) noexcept = default;
  };
  mutable LazyGradients m_gradients;
  std::string m_name;
  std::size_t m_nonFinite = 0;
  float m_min = 0, m_max = 0;
};

}  // namespace voxsurf
