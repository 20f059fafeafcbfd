#include "shading/StepOpacity.h"

#include <cmath>

namespace voxsurf {

StepOpacity::StepOpacity() : StepOpacity(noTransferFunction(), 1.0) {}

const TransferFunction& StepOpacity::noTransferFunction() {
  static const TransferFunction none;
  return none;
}

StepOpacity::StepOpacity(const TransferFunction& tf, double length)
    : m_tf(&tf),
      m_length(length),
      m_invLength(1.0 / length),
      m_v0(tf.m_v0),
      m_scale(tf.m_scale),
      m_lastEntry(tf.m_lastEntry),
      m_lastSegment(tf.m_lastSegment) {
  const std::vector<double>& sigma = tf.m_sigma;
  m_entries.resize(sigma.size());
  for (std::size_t i = 0; i + 1 < sigma.size(); ++i) {
    Entry& e = m_entries[i];
    e.depth = sigma[i] * length;
    e.ddepth = sigma[i + 1] * length - e.depth;
    e.transmit = std::exp(-e.depth);
    e.fast = std::isfinite(e.depth) && std::isfinite(e.ddepth) && std::abs(e.ddepth) <= 1.0 / 32;
  }
}

}  // namespace voxsurf
