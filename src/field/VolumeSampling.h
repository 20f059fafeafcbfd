#pragma once
// Sampling any Volume at a point through its cell interface: locate the cell, load its corners,
// blend trilinearly on the real (non-uniform) corner coordinates. Slower than a sampler that
// keeps a cell loaded; for the odd sample that falls outside the cells at hand.
#include "field/Volume.h"

namespace voxsurf {

/// Value (and, with `withGradient`, the blended node gradient) at volume-space point p; false
/// outside the lattice or in a cell without data.
bool sampleVolumeAt(const Volume& volume, const Vec3& p, bool withGradient, float& value, Vec3f& gradient,
                    VolumeAccessor* accessor);

}  // namespace voxsurf
