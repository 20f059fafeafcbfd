#include "field/Volume.h"

#include <algorithm>
#include <cmath>

namespace voxsurf {

bool Volume::loadCellValues(const CellIndex& c, float value[8], VolumeAccessor* accessor) const {
  CellData d;
  const bool ok = loadCell(c, d, accessor);
  std::copy(d.value, d.value + 8, value);
  return ok;
}

BlockRange Volume::blockRange(const CellIndex& first, const CellIndex& end, bool withGradient,
                              VolumeAccessor* accessor) const {
  BlockRange r;
  CellData d;
  for (int k = first[2]; k < end[2]; ++k)
    for (int j = first[1]; j < end[1]; ++j)
      for (int i = first[0]; i < end[0]; ++i) {
        if (!loadCell({i, j, k}, d, accessor)) {
          r.allData = false;
          continue;
        }
        r.anyData = true;
        for (int n = 0; n < 8; ++n) {
          r.lo = std::min(r.lo, d.value[n]);
          r.hi = std::max(r.hi, d.value[n]);
          if (withGradient) r.maxGradient = std::max(r.maxGradient, length(d.gradient[n]));
        }
      }
  return r;
}

}  // namespace voxsurf
