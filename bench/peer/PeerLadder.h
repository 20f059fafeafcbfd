#pragma once
// Equal error between renderers that converge to different images: each renderer's error is
// measured against its own converged image (the same renderer at a much finer step), so a
// different look (vdb_render's termination, its boundary voxels) does not count as error, and
// the steps at which two renderers make the same error can be compared (docs/benchmarks-peer.md,
// "Equal error").
#include <vector>

#include "base/Image.h"
#include "peer/ImageCompare.h"

namespace voxsurf::peer {

struct Rung {
  double step = 0;
  ImageDiff error;  ///< against the ladder's reference
};

struct Ladder {
  double referenceStep = 0;
  std::vector<Rung> rungs;  ///< in the order given
  /// The measured order between rungs i and j (log of the RMSE ratio over log of the step ratio).
  double order(std::size_t i, std::size_t j) const;
};

/// images[i] rendered at steps[i] against `reference`, rendered at referenceStep by the same
/// renderer. Throws RenderError when the counts or sizes differ.
Ladder ladderAgainst(const std::vector<double>& steps, const std::vector<Image>& images,
                     const Image& reference, double referenceStep);

/// The coarsest rung whose RMSE is at most `rmse`; null when none is.
const Rung* coarsestWithin(const Ladder& ladder, double rmse);

}  // namespace voxsurf::peer
