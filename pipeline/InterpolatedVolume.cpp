#include "pipeline/InterpolatedVolume.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "base/Error.h"

namespace voxsurf {

namespace {
struct PairAccessor : VolumeAccessor {
  std::unique_ptr<VolumeAccessor> a, b;
};
}  // namespace

bool InterpolatedVolume::sameLattice(const Volume& a, const Volume& b) {
  for (int axis = 0; axis < 3; ++axis)
    if (a.lattice().coords(axis) != b.lattice().coords(axis)) return false;
  return std::memcmp(&a.worldToVolume(), &b.worldToVolume(), sizeof(Affine3)) == 0;
}

InterpolatedVolume::InterpolatedVolume(std::shared_ptr<const Volume> a, std::shared_ptr<const Volume> b,
                                       double weightB)
    : m_a(std::move(a)), m_b(std::move(b)), m_w(weightB) {
  if (!sameLattice(*m_a, *m_b))
    throw InputError(
        "volume.interpolation: linear needs time steps on the same lattice and transform; these two "
        "steps differ (use 'hold' or 'nearest')");
  if (m_a->piecewiseConstant() != m_b->piecewiseConstant())
    throw InputError(
        "volume.interpolation: linear needs time steps of one kind; one of these two steps is constant per "
        "cell (volume.cell_data: constant) and the other is not (use 'hold' or 'nearest')");
}

std::unique_ptr<VolumeAccessor> InterpolatedVolume::makeAccessor() const {
  auto p = std::make_unique<PairAccessor>();
  p->a = m_a->makeAccessor();
  p->b = m_b->makeAccessor();
  return p;
}

bool InterpolatedVolume::loadCell(const CellIndex& c, CellData& out, VolumeAccessor* accessor) const {
  auto* pa = static_cast<PairAccessor*>(accessor);
  CellData b;
  const bool okA = m_a->loadCell(c, out, pa ? pa->a.get() : nullptr);
  const bool okB = m_b->loadCell(c, b, pa ? pa->b.get() : nullptr);
  if (!okA || !okB) return false;
  const float w = float(m_w), u = 1.0f - w;
  for (int n = 0; n < 8; ++n) {
    out.value[n] = u * out.value[n] + w * b.value[n];
    out.gradient[n] = out.gradient[n] * u + b.gradient[n] * w;
  }
  return true;
}

bool InterpolatedVolume::loadCellValues(const CellIndex& c, float value[8], VolumeAccessor* accessor) const {
  auto* pa = static_cast<PairAccessor*>(accessor);
  float b[8];
  const bool okA = m_a->loadCellValues(c, value, pa ? pa->a.get() : nullptr);
  const bool okB = m_b->loadCellValues(c, b, pa ? pa->b.get() : nullptr);
  if (!okA || !okB) return false;
  const float w = float(m_w), u = 1.0f - w;
  for (int n = 0; n < 8; ++n) value[n] = u * value[n] + w * b[n];
  return true;
}

bool InterpolatedVolume::loadNodes(const CellIndex& first, const CellIndex& count, float* values,
                                   Vec3f* gradients, VolumeAccessor* accessor) const {
  auto* pa = static_cast<PairAccessor*>(accessor);
  const std::size_t n = std::size_t(count[0]) * std::size_t(count[1]) * std::size_t(count[2]);
  thread_local std::vector<float> valuesB;
  thread_local std::vector<Vec3f> gradientsB;
  valuesB.resize(n);
  if (gradients) gradientsB.resize(n);
  if (!m_a->loadNodes(first, count, values, gradients, pa ? pa->a.get() : nullptr) ||
      !m_b->loadNodes(first, count, valuesB.data(), gradients ? gradientsB.data() : nullptr,
                      pa ? pa->b.get() : nullptr))
    return false;
  const float w = float(m_w), u = 1.0f - w;  // the blend loadCell uses
  for (std::size_t i = 0; i < n; ++i) {
    values[i] = u * values[i] + w * valuesB[i];
    if (gradients) gradients[i] = gradients[i] * u + gradientsB[i] * w;
  }
  return true;
}

BlockRange InterpolatedVolume::blockRange(const CellIndex& first, const CellIndex& end, bool withGradient,
                                          VolumeAccessor* accessor) const {
  auto* pa = static_cast<PairAccessor*>(accessor);
  const BlockRange a = m_a->blockRange(first, end, withGradient, pa ? pa->a.get() : nullptr);
  const BlockRange b = m_b->blockRange(first, end, withGradient, pa ? pa->b.get() : nullptr);
  BlockRange r;
  r.anyData = a.anyData && b.anyData;
  r.allData = a.allData && b.allData;
  r.lo = std::min(a.lo, b.lo);
  r.hi = std::max(a.hi, b.hi);
  r.maxGradient = std::max(a.maxGradient, b.maxGradient);
  return r;
}

float InterpolatedVolume::valueAt(const Vec3& p, VolumeAccessor* accessor) const {
  auto* pa = static_cast<PairAccessor*>(accessor);
  const float a = m_a->valueAt(p, pa ? pa->a.get() : nullptr),
              b = m_b->valueAt(p, pa ? pa->b.get() : nullptr);
  return float((1.0 - m_w) * a + m_w * b);
}

}  // namespace voxsurf
