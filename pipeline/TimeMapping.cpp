#include "pipeline/TimeMapping.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "base/Error.h"

namespace voxsurf {
namespace {

std::string num(double v) {
  std::string s = std::to_string(v);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

/// r reduced to [0, period).
double wrap(double r, double period) {
  r -= period * std::floor(r / period);
  return r >= period ? 0.0 : r;
}

}  // namespace

TimeMapping::TimeMapping(std::vector<double> stepFrames, StepInterpolation interpolation, SequenceEnd end)
    : m_stepFrames(std::move(stepFrames)), m_interpolation(interpolation), m_end(end) {
  if (m_stepFrames.empty()) throw InputError("time steps: a sequence needs at least one step");
  double minSpacing = std::numeric_limits<double>::infinity(), maxAbs = 0;
  for (std::size_t i = 0; i < m_stepFrames.size(); ++i) {
    const double f = m_stepFrames[i];
    if (!std::isfinite(f))
      throw InputError("time steps: step " + std::to_string(i) + " is not at a finite frame");
    if (i > 0 && !(f > m_stepFrames[i - 1]))
      throw InputError("time steps: steps must be strictly increasing in time, but step " +
                       std::to_string(i) + " (frame " + num(f) + ") does not come after step " +
                       std::to_string(i - 1) + " (frame " + num(m_stepFrames[i - 1]) + ")");
    if (i > 0) minSpacing = std::min(minSpacing, f - m_stepFrames[i - 1]);
    maxAbs = std::max(maxAbs, std::abs(f));
  }
  // Absorbs the rounding of t * fps and of the period reduction, far below any sub-frame a user
  // would ask for, and well inside the closest pair of steps.
  m_tolerance = std::min(1e-9 * std::max(1.0, maxAbs), 1e-6 * minSpacing);
}

TimeMapping TimeMapping::fromTimes(const std::vector<double>& stepTimes, double fps, double frameOffset,
                                   StepInterpolation interpolation, SequenceEnd end) {
  if (!(fps > 0) || !std::isfinite(fps)) throw InputError("time steps: fps must be > 0, got " + num(fps));
  if (!std::isfinite(frameOffset)) throw InputError("time steps: frame_offset must be finite");
  std::vector<double> frames;
  frames.reserve(stepTimes.size());
  for (std::size_t i = 0; i < stepTimes.size(); ++i) {
    if (!std::isfinite(stepTimes[i]))
      throw InputError("time steps: the time of step " + std::to_string(i) + " is not finite");
    if (i > 0 && !(stepTimes[i] > stepTimes[i - 1]))
      throw InputError("time steps: step times must increase strictly, but step " + std::to_string(i) +
                       " (t = " + num(stepTimes[i]) + " s) does not come after step " +
                       std::to_string(i - 1) + " (t = " + num(stepTimes[i - 1]) + " s)");
    frames.push_back(frameOffset + stepTimes[i] * fps);
  }
  return TimeMapping(std::move(frames), interpolation, end);
}

TimeMapping TimeMapping::uniformTimes(int stepCount, double t0, double dt, double fps, double frameOffset,
                                      StepInterpolation interpolation, SequenceEnd end) {
  if (stepCount < 1) throw InputError("time steps: a sequence needs at least one step");
  if (!(dt > 0) || !std::isfinite(dt) || !std::isfinite(t0))
    throw InputError("time steps: the step interval dt must be > 0 and t0 finite");
  std::vector<double> times(static_cast<std::size_t>(stepCount));
  for (int i = 0; i < stepCount; ++i) times[std::size_t(i)] = t0 + double(i) * dt;
  return fromTimes(times, fps, frameOffset, interpolation, end);
}

TimeMapping TimeMapping::uniformFrames(int stepCount, double frameStart, double frameStep,
                                       StepInterpolation interpolation, SequenceEnd end) {
  if (stepCount < 1) throw InputError("time steps: a sequence needs at least one step");
  if (!(frameStep > 0) || !std::isfinite(frameStep) || !std::isfinite(frameStart))
    throw InputError("time steps: frame_step must be > 0 and frame_start finite");
  std::vector<double> frames(static_cast<std::size_t>(stepCount));
  for (int i = 0; i < stepCount; ++i) frames[std::size_t(i)] = frameStart + double(i) * frameStep;
  return TimeMapping(std::move(frames), interpolation, end);
}

StepSample TimeMapping::resolve(int a, int b, double w) const {
  switch (m_interpolation) {
    case StepInterpolation::Hold:
      return {{{a, 1.0}}};
    case StepInterpolation::Nearest:
      return {{{w >= 0.5 ? b : a, 1.0}}};
    case StepInterpolation::Linear:
      break;
  }
  return {{{a, 1.0 - w}, {b, w}}};
}

StepSample TimeMapping::inRange(double u, bool backwards) const {
  const std::vector<double>& F = m_stepFrames;
  const int n = stepCount();
  const int i = std::clamp(int(std::upper_bound(F.begin(), F.end(), u) - F.begin()) - 1, 0, n - 2);
  if (std::abs(u - F[std::size_t(i)]) <= m_tolerance) return {{{i, 1.0}}};
  if (std::abs(u - F[std::size_t(i + 1)]) <= m_tolerance) return {{{i + 1, 1.0}}};
  const double w = (u - F[std::size_t(i)]) / (F[std::size_t(i + 1)] - F[std::size_t(i)]);
  return backwards ? resolve(i + 1, i, 1.0 - w) : resolve(i, i + 1, w);
}

StepSample TimeMapping::sample(double frame) const {
  if (!std::isfinite(frame)) throw InputError("time steps: frame " + num(frame) + " is not finite");
  const std::vector<double>& F = m_stepFrames;
  const int n = stepCount();
  const double first = F.front(), last = F.back(), span = last - first, tol = m_tolerance;
  if (n == 1) {
    if (m_end == SequenceEnd::Clip && std::abs(frame - first) > tol) return {};
    return {{{0, 1.0}}};
  }
  switch (m_end) {
    case SequenceEnd::Clip:
      if (frame < first - tol || frame > last + tol) return {};
      return inRange(std::clamp(frame, first, last), false);
    case SequenceEnd::Extend:
      return inRange(std::clamp(frame, first, last), false);
    case SequenceEnd::Repeat: {
      const double gap =
          span / double(n - 1);  // the last step is followed by the first after one mean spacing
      const double period = span + gap;
      double r = wrap(frame - first, period);
      if (period - r <= tol) r = 0;
      if (r <= span + tol) return inRange(first + std::min(r, span), false);
      return resolve(n - 1, 0, (r - span) / gap);
    }
    case SequenceEnd::PingPong: {
      const double period = 2.0 * span;
      double r = wrap(frame - first, period);
      if (period - r <= tol) r = 0;
      if (r <= span) return inRange(first + r, false);
      return inRange(last - (r - span), true);
    }
  }
  return {};
}

StepInterpolation parseStepInterpolation(std::string_view name, std::string_view what) {
  if (name == "hold") return StepInterpolation::Hold;
  if (name == "nearest") return StepInterpolation::Nearest;
  if (name == "linear") return StepInterpolation::Linear;
  throw InputError(std::string(what) + ": '" + std::string(name) +
                   "' is not a time interpolation; use hold, nearest or linear");
}

SequenceEnd parseSequenceEnd(std::string_view name, std::string_view what) {
  if (name == "clip") return SequenceEnd::Clip;
  if (name == "extend") return SequenceEnd::Extend;
  if (name == "repeat") return SequenceEnd::Repeat;
  if (name == "ping_pong") return SequenceEnd::PingPong;
  throw InputError(std::string(what) + ": '" + std::string(name) +
                   "' is not a sequence end mode; use clip, extend, repeat or ping_pong");
}

}  // namespace voxsurf
