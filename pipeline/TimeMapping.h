#pragma once
// Which time step(s) of a time-series volume an animation frame shows.
//
// Every step gets a position on the frame axis ("step frame"): from simulation times,
// stepFrame = frameOffset + t * fps (frameOffset is the frame that shows simulation time 0, so
// sequences with different start times stay on one clock), or directly (step i at
// frameStart + i * frameStep). A frame is first brought into the steps' range by the sequence-end
// mode, then resolved to steps by the interpolation mode. Frames are doubles so that sub-frames
// (motion blur) work the same way. Full description: docs/pipeline-model.md.
#include <string_view>
#include <utility>
#include <vector>

namespace voxsurf {

enum class StepInterpolation {
  Hold,     ///< the step most recently reached in playback order (the "earlier" step)
  Nearest,  ///< the closer step; half-way picks the later one in playback order
  Linear,   ///< the two enclosing steps, weights (1 - w, w)
};

/// What frames outside [first step frame, last step frame] show (Blender's VDB sequence modes).
enum class SequenceEnd {
  Clip,      ///< nothing: an empty StepSample (no volume in that frame)
  Extend,    ///< the first / last step
  Repeat,    ///< loop; after the last step comes the first, one mean step spacing later
  PingPong,  ///< forwards then backwards, the end steps shown once per turn: 0 1 2 1 0 1 ...
};

struct StepSample {
  /// (step index, weight): weights are > 0 and sum to 1. One entry with weight 1 when the frame
  /// is at a step (within 1e-9 frames) or the mode is Hold / Nearest; empty when clipped.
  std::vector<std::pair<int, double>> steps;
  bool empty() const { return steps.empty(); }
};

class TimeMapping {
 public:
  /// Steps at the given frame positions, strictly increasing and finite. Throws InputError.
  TimeMapping(std::vector<double> stepFrames, StepInterpolation interpolation, SequenceEnd end);

  /// Steps at simulation times `stepTimes` (seconds, e.g. from a .pvd), shown at
  /// frameOffset + t * fps. Throws InputError unless fps > 0 and the times increase strictly.
  static TimeMapping fromTimes(const std::vector<double>& stepTimes, double fps, double frameOffset,
                               StepInterpolation interpolation, SequenceEnd end);
  /// `stepCount` steps at times t0 + i * dt (dt > 0), shown as in fromTimes.
  static TimeMapping uniformTimes(int stepCount, double t0, double dt, double fps, double frameOffset,
                                  StepInterpolation interpolation, SequenceEnd end);
  /// `stepCount` steps, step i shown at frame frameStart + i * frameStep (frameStep > 0).
  static TimeMapping uniformFrames(int stepCount, double frameStart, double frameStep,
                                   StepInterpolation interpolation, SequenceEnd end);

  /// The step(s) frame `frame` shows. Throws InputError if frame is not finite.
  StepSample sample(double frame) const;

  const std::vector<double>& stepFrames() const { return m_stepFrames; }
  int stepCount() const { return int(m_stepFrames.size()); }

 private:
  StepSample resolve(int a, int b, double w) const;
  StepSample inRange(double u, bool backwards) const;

  std::vector<double> m_stepFrames;
  StepInterpolation m_interpolation;
  SequenceEnd m_end;
  double m_tolerance = 0;  ///< frames closer than this to a step frame are at that step
};

/// Scene-file names: "hold", "nearest", "linear" and "clip", "extend", "repeat", "ping_pong".
/// Throw InputError listing the valid names; `what` names the key.
StepInterpolation parseStepInterpolation(std::string_view name, std::string_view what);
SequenceEnd parseSequenceEnd(std::string_view name, std::string_view what);

}  // namespace voxsurf
