#pragma once
// The animation frame pipeline as a oneTBB flow graph:
//
//   frames --> [limiter: resident frames] --> load steps --> build/reuse index --> render views --> write
//                  ^                                                                                |
//                  +----------------------------- frame done -----------------------------------------+
//
// Loads run ahead of rendering and writes behind it, up to `residentFrames` frames in flight;
// each in-flight frame holds its 1-2 volume steps, and a step is kept only while an in-flight
// frame or the next frame to load needs it, so at most `residentFrames` steps are resident with
// hold/nearest mapping (`residentFrames` + 1 with linear). The index is rebuilt only when the
// volume's lattice/transform or the frame's surfaces change: a static scene builds it once.
// Each stage is serial; rendering is parallel inside (tiles), so every frame is bit-identical
// to rendering it alone.
#include <atomic>
#include <functional>
#include <vector>

#include "pipeline/FrameSource.h"
#include "render/ErrorEstimate.h"
#include "render/Renderer.h"
#include "surface/SurfaceIndex.h"

namespace voxsurf {

/// What one frame cost, for the per-frame log line and the single-frame summary.
struct FrameReport {
  double loadSeconds = 0;     ///< loading this frame's volume steps (0 when all were resident)
  double prepareSeconds = 0;  ///< building surfaces and index (0 when reused)
  bool indexBuilt = false;    ///< false: the previous frame's index was reused
  /// All views, median over FrameGraphOptions::repeat renders; repeatSeconds has every render.
  double renderSeconds = 0;
  std::vector<double> repeatSeconds;  ///< sorted
  RenderStats render;                 ///< summed over the views (of the last repeat)
  SurfaceIndexStats index;            ///< of the index this frame used
  IndexBuilder indexBuilder = IndexBuilder::Exact;
  int indexCells[3] = {0, 0, 0};  ///< cells of the walk lattice per axis
  std::size_t triangles = 0, degenerateTriangles = 0;
  /// Per view: its error estimate (valid false with render.error_estimate off), step always
  /// set. Not part of renderSeconds; its cost is in each estimate's seconds.
  std::vector<ErrorEstimate> errors;
  /// render.target_error: the step search run on this frame (trials 0 when the shot's step was
  /// reused, or without a target).
  StepChoiceResult stepChoice;
};

struct FrameGraphOptions {
  int residentFrames = 2;  ///< >= 1
  /// Set (e.g. by SIGTERM): no new frame starts, and a frame being rendered is abandoned at its
  /// next tile (not written); frames already rendered are still written.
  const std::atomic<bool>* cancel = nullptr;
  int repeat = 1;  ///< render every view this many times (benchmarking); the median is reported
  /// Fraction of the current frame's tiles done, from worker threads (must be thread-safe).
  ProgressFn renderProgress;
  /// Called after each frame is written (from the write stage).
  std::function<void(const FrameJob&, const FrameReport&)> onFrameWritten;
};

struct FrameGraphStats {
  int framesWritten = 0;
  int stepLoads = 0;
  int indexBuilds = 0;
  int peakResidentSteps = 0;
  std::size_t peakResidentBytes = 0;
  double seconds = 0;
  bool cancelled = false;
};

/// Runs `jobs` in order. An error in any stage stops the graph: every frame before the failing
/// one is still written, none after it; the error is rethrown once the graph has drained.
FrameGraphStats runFrameGraph(const std::vector<FrameJob>& jobs, FrameSource& source,
                              const FrameGraphOptions& options);

/// The same frames one after another with no overlap (the reference for the graph's
/// throughput and for bit-identity tests). Honours options.cancel and options.onFrameWritten;
/// residentFrames is irrelevant (one frame at a time).
FrameGraphStats runFramesSequentially(const std::vector<FrameJob>& jobs, FrameSource& source,
                                      const FrameGraphOptions& options = {});

}  // namespace voxsurf
