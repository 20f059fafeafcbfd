#include "peer/PeerLadder.h"

#include <cmath>

#include "base/Error.h"

namespace voxsurf::peer {

double Ladder::order(std::size_t i, std::size_t j) const {
  const Rung &a = rungs.at(i), &b = rungs.at(j);
  if (!(a.error.rmse > 0 && b.error.rmse > 0) || a.step == b.step) return 0;
  return std::log(a.error.rmse / b.error.rmse) / std::log(a.step / b.step);
}

Ladder ladderAgainst(const std::vector<double>& steps, const std::vector<Image>& images,
                     const Image& reference, double referenceStep) {
  if (steps.size() != images.size()) throw RenderError("ladderAgainst: one image per step");
  Ladder l;
  l.referenceStep = referenceStep;
  for (std::size_t i = 0; i < steps.size(); ++i)
    l.rungs.push_back({steps[i], compareImages(images[i], reference)});
  return l;
}

const Rung* coarsestWithin(const Ladder& ladder, double rmse) {
  const Rung* best = nullptr;
  for (const Rung& r : ladder.rungs)
    if (r.error.rmse <= rmse && (!best || r.step > best->step)) best = &r;
  return best;
}

}  // namespace voxsurf::peer
