#pragma once
// The floor: a straightforward, well-written ray march over a dense float array, what a
// volume renderer without polygons, non-uniform cells, sparse storage or shading costs.
//   - rays from the same voxsurf Camera (so the pixels match), clipped to the array's box;
//   - fixed step, samples at the midpoints t = (k + 1/2) step of the global step lattice
//     inside the box;
//   - trilinear interpolation of the 8 surrounding nodes (float);
//   - a 1-D look-up table (kTableSize entries, linear between entries) of premultiplied
//     colour and opacity with the opacity correction alpha = 1 - exp(-sigma step) baked in,
//     built from voxsurf's TransferFunction (the same sigma and colour the integrator sees);
//   - front-to-back compositing, early termination once accumulated opacity >= terminate;
//   - no shading, no polygons, no empty-space skipping;
//   - TBB parallel over 16 x 16 pixel tiles.
#include <cstdint>

#include "peer/DenseGrid.h"
#include "base/Image.h"
#include "render/Camera.h"
#include "shading/TransferFunctionDesc.h"

namespace voxsurf::peer {

struct BareKernelSettings {
  int width = 640, height = 480;
  double step = 0.5;
  float terminate = 0.999f;
  int threads = 0;  ///< 0: all
  int tile = 16;
};

struct BareKernelStats {
  double seconds = 0;         ///< the march only (table built before the clock starts)
  std::uint64_t samples = 0;  ///< trilinear samples taken
};

inline constexpr int kBareTableSize = 4096;

Image renderBareKernel(const DenseGrid& grid, const TransferFunctionDesc& transfer, const CameraDesc& camera,
                       const BareKernelSettings& settings, BareKernelStats* stats = nullptr);

}  // namespace voxsurf::peer
