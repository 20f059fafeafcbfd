// Frame -> time-step mapping. The reference unrolls the playback order into an explicit list of
// (frame, step) events over several periods (0 1 2 3 0 1 2 3 ... for repeat, 0 1 2 3 2 1 0 1 ...
// for ping-pong) and looks the frame up by a linear scan: no modular arithmetic shared with the
// implementation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "base/Error.h"
#include "pipeline/TimeMapping.h"

namespace voxsurf {
namespace {

struct Event {
  double frame;
  int step;
};

std::vector<Event> unroll(const std::vector<double>& F, SequenceEnd end) {
  const int n = int(F.size());
  const double span = F.back() - F.front();
  std::vector<Event> events;
  if (end == SequenceEnd::Clip || end == SequenceEnd::Extend || n == 1) {
    for (int j = 0; j < n; ++j) events.push_back({F[std::size_t(j)], j});
    return events;
  }
  std::vector<Event> turn;  // one period, starting at F[0]
  double period = 0;
  if (end == SequenceEnd::Repeat) {
    for (int j = 0; j < n; ++j) turn.push_back({F[std::size_t(j)], j});
    period = span + span / (n - 1);
  } else {
    for (int j = 0; j < n; ++j) turn.push_back({F[std::size_t(j)], j});
    for (int j = n - 2; j >= 1; --j) turn.push_back({F.back() + (F.back() - F[std::size_t(j)]), j});
    period = 2 * span;
  }
  for (int k = -4; k <= 4; ++k)
    for (const Event& e : turn) events.push_back({e.frame + k * period, e.step});
  return events;
}

StepSample reference(const std::vector<double>& F, StepInterpolation interp, SequenceEnd end, double frame) {
  const double tol = 1e-9;
  if (end == SequenceEnd::Clip && (frame < F.front() - tol || frame > F.back() + tol)) return {};
  if (end == SequenceEnd::Extend || (end == SequenceEnd::Clip))
    frame = std::clamp(frame, F.front(), F.back());
  const std::vector<Event> events = unroll(F, end);
  if (events.size() == 1) return {{{0, 1.0}}};
  for (const Event& e : events)
    if (std::abs(e.frame - frame) <= tol) return {{{e.step, 1.0}}};
  for (std::size_t i = 0; i + 1 < events.size(); ++i) {
    const Event &a = events[i], &b = events[i + 1];
    if (!(a.frame < frame && frame < b.frame)) continue;
    const double w = (frame - a.frame) / (b.frame - a.frame);
    switch (interp) {
      case StepInterpolation::Hold:
        return {{{a.step, 1.0}}};
      case StepInterpolation::Nearest:
        return {{{w >= 0.5 ? b.step : a.step, 1.0}}};
      case StepInterpolation::Linear:
        return {{{a.step, 1.0 - w}, {b.step, w}}};
    }
  }
  ADD_FAILURE() << "reference: frame " << frame << " outside the unrolled events";
  return {};
}

void expectSame(const StepSample& got, const StepSample& want, const std::string& what) {
  ASSERT_EQ(got.steps.size(), want.steps.size()) << what;
  double sum = 0;
  for (std::size_t i = 0; i < got.steps.size(); ++i) {
    EXPECT_EQ(got.steps[i].first, want.steps[i].first) << what;
    EXPECT_NEAR(got.steps[i].second, want.steps[i].second, 1e-9) << what;
    EXPECT_GT(got.steps[i].second, 0.0) << what;
    sum += got.steps[i].second;
  }
  if (!got.empty()) {
    EXPECT_NEAR(sum, 1.0, 1e-12) << what;
  }
}

constexpr StepInterpolation kInterps[] = {StepInterpolation::Hold, StepInterpolation::Nearest,
                                          StepInterpolation::Linear};
constexpr SequenceEnd kEnds[] = {SequenceEnd::Clip, SequenceEnd::Extend, SequenceEnd::Repeat,
                                 SequenceEnd::PingPong};

/// Every mode x end against the reference, at every event frame (exactly at a step), at
/// fractions between events, and far outside the range.
void sweep(const std::vector<double>& F) {
  for (StepInterpolation interp : kInterps)
    for (SequenceEnd end : kEnds) {
      const TimeMapping m(F, interp, end);
      const double span = F.back() - F.front();
      std::vector<double> frames{F.front() - 3.3 * span, F.back() + 3.1 * span};
      std::vector<Event> ev = unroll(F, SequenceEnd::PingPong);  // densest event list, all ends
      const std::vector<Event> rep = unroll(F, SequenceEnd::Repeat);
      ev.insert(ev.end(), rep.begin(), rep.end());
      std::sort(ev.begin(), ev.end(), [](const Event& a, const Event& b) { return a.frame < b.frame; });
      for (std::size_t i = 0; i + 1 < ev.size(); ++i) {
        if (ev[i].frame < F.front() - 2.5 * span || ev[i].frame > F.back() + 2.5 * span) continue;
        frames.push_back(ev[i].frame);
        const double gap = ev[i + 1].frame - ev[i].frame;
        if (gap > 1e-6)
          for (double f : {0.25, 0.4, 0.6, 0.73}) frames.push_back(ev[i].frame + f * gap);
      }
      for (double frame : frames)
        expectSame(m.sample(frame), reference(F, interp, end, frame),
                   "interp " + std::to_string(int(interp)) + " end " + std::to_string(int(end)) + " frame " +
                       std::to_string(frame));
    }
}

TEST(TimeMapping, EveryModeAndEndUniformSteps) {
  sweep(TimeMapping::uniformFrames(5, 10, 2, {}, {}).stepFrames());
}

TEST(TimeMapping, EveryModeAndEndNonUniformSteps) {
  sweep(TimeMapping::fromTimes({0, 0.5, 1.5, 3.0}, 24, 1, {}, {}).stepFrames());
}

TEST(TimeMapping, EveryModeAndEndTwoSteps) { sweep({3.0, 7.5}); }

TEST(TimeMapping, StepFramesFromTimes) {
  EXPECT_EQ(TimeMapping::fromTimes({0, 0.5, 1.5, 3.0}, 24, 1, {}, {}).stepFrames(),
            (std::vector<double>{1, 13, 37, 73}));
  EXPECT_EQ(TimeMapping::uniformTimes(4, 0.5, 0.25, 8, -2, {}, {}).stepFrames(),
            (std::vector<double>{2, 4, 6, 8}));
  EXPECT_EQ(TimeMapping::uniformFrames(3, 1, 2.5, {}, {}).stepFrames(), (std::vector<double>{1, 3.5, 6}));
}

TEST(TimeMapping, ExactAtStepTimesDespiteRounding) {
  // 1.1 * 50 = 55.00000000000001 and 2.3 * 50 = 114.99999999999999 in doubles.
  for (StepInterpolation interp : kInterps)
    for (SequenceEnd end : kEnds) {
      const TimeMapping m = TimeMapping::fromTimes({0, 1.1, 2.3}, 50, 0, interp, end);
      expectSame(m.sample(55), {{{1, 1.0}}}, "frame 55");
      expectSame(m.sample(115), {{{2, 1.0}}}, "frame 115");
      expectSame(m.sample(0), {{{0, 1.0}}}, "frame 0");
    }
}

TEST(TimeMapping, PerFrameSequenceSpotChecks) {
  using SI = StepInterpolation;
  using SE = SequenceEnd;
  auto steps = [](SI i, SE e, std::vector<double> frames) {
    const TimeMapping m = TimeMapping::uniformFrames(5, 1, 1, i, e);
    std::vector<int> out;
    for (double f : frames) {
      const StepSample s = m.sample(f);
      out.push_back(s.empty() ? -1 : s.steps[0].first);
    }
    return out;
  };
  const std::vector<double> frames{-1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  EXPECT_EQ(steps(SI::Hold, SE::Clip, frames),
            (std::vector<int>{-1, -1, 0, 1, 2, 3, 4, -1, -1, -1, -1, -1, -1}));
  EXPECT_EQ(steps(SI::Hold, SE::Extend, frames), (std::vector<int>{0, 0, 0, 1, 2, 3, 4, 4, 4, 4, 4, 4, 4}));
  EXPECT_EQ(steps(SI::Hold, SE::Repeat, frames), (std::vector<int>{3, 4, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0}));
  EXPECT_EQ(steps(SI::Hold, SE::PingPong, frames), (std::vector<int>{2, 1, 0, 1, 2, 3, 4, 3, 2, 1, 0, 1, 2}));
  // Sub-frames: clip ends exactly at the last step; hold on the way back shows the step just passed.
  EXPECT_EQ(steps(SI::Hold, SE::Clip, {5.5, 0.5}), (std::vector<int>{-1, -1}));
  EXPECT_EQ(steps(SI::Hold, SE::PingPong, {5.5, 6.25}), (std::vector<int>{4, 3}));
  EXPECT_EQ(steps(SI::Nearest, SE::PingPong, {5.5, 5.25}),
            (std::vector<int>{3, 4}));  // half-way: later in playback
  EXPECT_EQ(steps(SI::Nearest, SE::Extend, {1.5, 1.25}), (std::vector<int>{1, 0}));
  EXPECT_EQ(steps(SI::Hold, SE::Repeat, {5.5}), (std::vector<int>{4}));
  EXPECT_EQ(steps(SI::Nearest, SE::Repeat, {5.5}), (std::vector<int>{0}));
}

TEST(TimeMapping, LinearWeights) {
  const TimeMapping m = TimeMapping::uniformFrames(5, 1, 1, StepInterpolation::Linear, SequenceEnd::Repeat);
  expectSame(m.sample(1.25), {{{0, 0.75}, {1, 0.25}}}, "1.25");
  expectSame(m.sample(5.75), {{{4, 0.25}, {0, 0.75}}}, "wrap");
  const TimeMapping p = TimeMapping::uniformFrames(5, 1, 1, StepInterpolation::Linear, SequenceEnd::PingPong);
  expectSame(p.sample(5.25), {{{4, 0.75}, {3, 0.25}}}, "ping-pong back");
}

TEST(TimeMapping, SingleStep) {
  for (StepInterpolation interp : kInterps) {
    EXPECT_TRUE(TimeMapping({4.0}, interp, SequenceEnd::Clip).sample(5).empty());
    expectSame(TimeMapping({4.0}, interp, SequenceEnd::Clip).sample(4), {{{0, 1.0}}}, "clip at the step");
    for (SequenceEnd end : {SequenceEnd::Extend, SequenceEnd::Repeat, SequenceEnd::PingPong})
      for (double f : {-100.0, 4.0, 4.5, 1e6})
        expectSame(TimeMapping({4.0}, interp, end).sample(f), {{{0, 1.0}}}, "one step");
  }
}

TEST(TimeMapping, FarFramesStayExact) {
  const TimeMapping m = TimeMapping::uniformFrames(4, 1, 1, StepInterpolation::Linear, SequenceEnd::Repeat);
  expectSame(m.sample(1 + 4.0 * 100000 + 2), {{{2, 1.0}}}, "400000 periods on");
  expectSame(m.sample(1 - 4.0 * 100000 + 3), {{{3, 1.0}}}, "400000 periods back");
}

TEST(TimeMapping, Errors) {
  EXPECT_THROW(TimeMapping({}, {}, {}), InputError);
  EXPECT_THROW(TimeMapping({1, 1}, {}, {}), InputError);
  EXPECT_THROW(TimeMapping({2, 1}, {}, {}), InputError);
  EXPECT_THROW(TimeMapping({1, NAN}, {}, {}), InputError);
  EXPECT_THROW(TimeMapping::fromTimes({0, 1}, 0, 0, {}, {}), InputError);
  EXPECT_THROW(TimeMapping::fromTimes({0, 1}, -24, 0, {}, {}), InputError);
  EXPECT_THROW(TimeMapping::fromTimes({0, 0}, 24, 0, {}, {}), InputError);
  EXPECT_THROW(TimeMapping::uniformTimes(0, 0, 1, 24, 0, {}, {}), InputError);
  EXPECT_THROW(TimeMapping::uniformTimes(3, 0, 0, 24, 0, {}, {}), InputError);
  EXPECT_THROW(TimeMapping::uniformFrames(3, 0, -1, {}, {}), InputError);
  EXPECT_THROW(TimeMapping({1, 2}, {}, {}).sample(INFINITY), InputError);
}

TEST(TimeMapping, SceneNames) {
  EXPECT_EQ(parseStepInterpolation("hold", "k"), StepInterpolation::Hold);
  EXPECT_EQ(parseStepInterpolation("nearest", "k"), StepInterpolation::Nearest);
  EXPECT_EQ(parseStepInterpolation("linear", "k"), StepInterpolation::Linear);
  EXPECT_EQ(parseSequenceEnd("clip", "k"), SequenceEnd::Clip);
  EXPECT_EQ(parseSequenceEnd("extend", "k"), SequenceEnd::Extend);
  EXPECT_EQ(parseSequenceEnd("repeat", "k"), SequenceEnd::Repeat);
  EXPECT_EQ(parseSequenceEnd("ping_pong", "k"), SequenceEnd::PingPong);
  EXPECT_THROW(parseStepInterpolation("cubic", "k"), InputError);
  EXPECT_THROW(parseSequenceEnd("pingpong", "k"), InputError);
}

}  // namespace
}  // namespace voxsurf
