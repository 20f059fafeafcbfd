#pragma once
// A dense float array on the integer index box [0, n-1]^3 (voxel size 1, x fastest): the
// generated fog as the bare kernel and the rectilinear copy see it.
#include <array>
#include <cstddef>
#include <vector>

namespace voxsurf::peer {

struct DenseGrid {
  std::array<int, 3> n{0, 0, 0};  ///< nodes per axis; node (i,j,k) sits at world (i,j,k)
  std::vector<float> values;      ///< n[0]*n[1]*n[2], x fastest

  std::size_t index(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(n[0]) * (std::size_t(j) + std::size_t(n[1]) * std::size_t(k));
  }
};

}  // namespace voxsurf::peer
