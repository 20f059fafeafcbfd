#include "pipeline/AnimationPlan.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "base/Error.h"
#include "pipeline/CameraPath.h"
#include "pipeline/FramePattern.h"
#include "pipeline/MeshTrack.h"
#include "pipeline/StereoRig.h"
#include "scene/VolumeFile.h"
#include "volumeio/PvdReader.h"

namespace voxsurf {

namespace {

std::vector<StepFile> listSteps(const AnimatedVolumeDesc& v, double fps) {
  std::vector<StepFile> steps;
  switch (v.source) {
    case AnimatedVolumeDesc::Source::File:
      steps.push_back({v.path, 0.0, 0});
      break;
    case AnimatedVolumeDesc::Source::Sequence: {
      const auto found = findSequence(v.path);
      if (found.empty())
        throw InputError(v.pathLoc.where() + ": volume.sequence: no files match '" + v.path.string() + "'");
      const double dt = v.stepIntervalSeconds > 0 ? v.stepIntervalSeconds : 1.0 / fps;
      for (std::size_t i = 0; i < found.size(); ++i)
        steps.push_back({found[i].second, v.firstStepTime + double(i) * dt, found[i].first});
      break;
    }
    case AnimatedVolumeDesc::Source::Pvd: {
      std::vector<PvdEntry> entries;
      try {
        entries = readPvd(v.path);
      } catch (const InputError& e) {
        throw InputError(v.pathLoc.where() + ": volume.pvd: " + e.what());
      }
      if (entries.empty())
        throw InputError(v.pathLoc.where() + ": volume.pvd: the collection lists no data sets");
      int n = 0;
      for (const auto& e : entries)
        if (e.part == entries.front().part) steps.push_back({e.file, e.time, n++});
      break;
    }
  }
  return steps;
}

StepInterpolation interpolationOf(AnimatedVolumeDesc::Interpolation i) {
  switch (i) {
    case AnimatedVolumeDesc::Interpolation::Hold:
      return StepInterpolation::Hold;
    case AnimatedVolumeDesc::Interpolation::Nearest:
      return StepInterpolation::Nearest;
    case AnimatedVolumeDesc::Interpolation::Linear:
      return StepInterpolation::Linear;
  }
  return StepInterpolation::Hold;
}

SequenceEnd endOf(AnimatedVolumeDesc::SequenceEnd e) {
  switch (e) {
    case AnimatedVolumeDesc::SequenceEnd::Clip:
      return SequenceEnd::Clip;
    case AnimatedVolumeDesc::SequenceEnd::Extend:
      return SequenceEnd::Extend;
    case AnimatedVolumeDesc::SequenceEnd::Repeat:
      return SequenceEnd::Repeat;
    case AnimatedVolumeDesc::SequenceEnd::PingPong:
      return SequenceEnd::PingPong;
  }
  return SequenceEnd::Extend;
}

// Camera for a frame: path, orbit or the static camera.
struct CameraTrack {
  std::optional<CameraPath> path;
  std::optional<CameraOrbit> orbit;
  CameraDesc base;

  CameraTrack(const Scene& scene, double firstTime, double lastTime) : base(scene.camera) {
    const AnimationDesc& a = scene.animation;
    if (a.cameraPath) {
      std::vector<CameraKey> keys;
      for (const auto& k : a.cameraPath->keys) {
        CameraKey ck;
        ck.time = k.time ? *k.time : a.timeOfFrame(*k.frame);
        ck.position = k.position;
        ck.lookAt = k.lookAt;
        ck.up = k.up;
        ck.fovYDegrees = k.fovYDegrees;
        keys.push_back(ck);
      }
      path.emplace(std::move(keys), base,
                   a.cameraPath->constantSpeed ? PathTiming::ConstantSpeed : PathTiming::KeyTimes);
    } else if (a.cameraOrbit) {
      const auto& o = *a.cameraOrbit;
      OrbitDesc d;
      d.center = o.center;
      d.radius = o.radius;
      d.height = o.height - o.center.z;
      d.targetHeight = o.targetHeight - o.center.z;
      d.startAngleDegrees = o.startDegrees;
      const double duration = std::max(lastTime - firstTime + 1.0 / a.fps, 1e-9);
      d.degreesPerSecond =
          o.degreesPerSecond ? *o.degreesPerSecond : orbitDegreesPerSecond(*o.turns, duration);
      orbit.emplace(d, base);
    }
  }
  CameraDesc at(double time) const {
    if (path) return path->cameraAt(time);
    if (orbit) return orbit->cameraAt(time);
    return base;
  }
};

}  // namespace

AnimationPlan makePlan(const Scene& scene, const PlanOptions& options) {
  const AnimationDesc& a = scene.animation;
  AnimationPlan plan;
  plan.fps = a.fps;
  plan.residentSteps = a.residentSteps;
  plan.stereo = a.stereo.has_value();

  if (a.volume) plan.steps = listSteps(*a.volume, a.fps);
  // An animation: frames asked for, or anything that changes from frame to frame. A still image
  // (a volume of one step, static meshes and camera, mono or stereo) is the one-frame plan of
  // frame 1.
  plan.animated = options.frames || options.chunk || !a.frames.empty() || plan.steps.size() > 1 ||
                  !a.meshes.empty() || a.cameraPath || a.cameraOrbit;

  // Frames.
  std::vector<int> frames = {1};
  if (options.frames) {
    frames = parseFrameRange(*options.frames, "--frames");
  } else if (!a.frames.empty()) {
    try {
      frames = parseFrameRange(a.frames, "animation.frames");
    } catch (const InputError& e) {
      throw InputError(a.framesLoc.where() + ": " + e.what());
    }
  }
  plan.allFrames = frames.size();
  if (options.chunk) frames = taskFrames(frames, *options.chunk);

  // Volume steps and their mapping to frames.
  std::optional<TimeMapping> mapping;
  if (a.volume) {
    std::vector<double> times;
    for (const auto& s : plan.steps) times.push_back(s.time);
    const double frameOffset = 1.0 - a.timeOffset * a.fps;  // the frame that shows scene time 0
    if (times.size() == 1) {
      mapping.emplace(TimeMapping::uniformFrames(1, 1.0, 1.0, StepInterpolation::Hold, SequenceEnd::Extend));
    } else {
      mapping.emplace(TimeMapping::fromTimes(
          times, a.fps, frameOffset, interpolationOf(a.volume->interpolation), endOf(a.volume->sequenceEnd)));
    }
    plan.bytesPerStep = estimateVolumeBytes(plan.steps.front().file, a.volume->grid);
  }

  std::filesystem::path exrPattern = options.outputPattern ? *options.outputPattern : scene.output.exr;
  // The default output (out/<scene stem>.exr) gets a frame placeholder for animations.
  const std::filesystem::path defaultExr =
      (scene.sourceFile.parent_path() / "out" / (scene.sourceFile.stem().string() + ".exr"))
          .lexically_normal();
  if (plan.animated && !options.outputPattern && exrPattern.lexically_normal() == defaultExr &&
      !hasFramePlaceholder(exrPattern.string()))
    exrPattern.replace_extension(".####.exr");
  validateOutputPattern(
      exrPattern.string(), plan.allFrames, plan.stereo && a.stereo->layout == StereoDesc::Layout::Separate,
      options.outputPattern ? "--out" : "output.exr",
      plan.stereo ? "stereo.layout is multiview: both views go into one EXR (layout: separate "
                    "writes a file per view)"
                  : "the render is not stereo");
  const double firstTime = a.timeOfFrame(frames.front()), lastTime = a.timeOfFrame(frames.back());
  const CameraTrack cameras(scene, firstTime, lastTime);
  const MeshTrack meshes(scene);
  std::optional<StereoRig> rig;
  if (a.stereo) rig.emplace(a.stereo->interaxial, a.stereo->convergence);

  std::set<int> needed;
  std::set<std::string> states;
  std::set<std::filesystem::path> meshFiles;
  for (int f : frames) {
    FrameJob job;
    job.frame = f;
    job.time = a.timeOfFrame(f);
    if (mapping) {
      job.steps = mapping->sample(double(f));
      for (const auto& [s, w] : job.steps.steps) needed.insert(s);
    }
    job.meshStateKey = meshes.stateKey(f);
    states.insert(job.meshStateKey);
    for (const auto& file : meshes.filesFor(f)) meshFiles.insert(file);
    const CameraDesc centre = cameras.at(job.time);
    const std::string pattern = exrPattern.string();
    if (rig) {
      const StereoPair pair = rig->pair(centre);
      if (a.stereo->layout == StereoDesc::Layout::Multiview) {
        job.views = {{"left", pair.left, {}, {}}, {"right", pair.right, {}, {}}};
        job.output = expandPattern(pattern, f);
      } else {
        job.views = {{"left", pair.left, expandPattern(pattern, f, "left"), {}},
                     {"right", pair.right, expandPattern(pattern, f, "right"), {}}};
      }
    } else {
      job.views = {{"", centre, {}, {}}};
      job.output = expandPattern(pattern, f);
    }
    if (scene.output.png) job.png = expandPattern(scene.output.png->string(), f, rig ? "left" : "");
    plan.jobs.push_back(std::move(job));
  }
  plan.neededSteps.assign(needed.begin(), needed.end());
  plan.meshFiles.assign(meshFiles.begin(), meshFiles.end());
  plan.meshStates = int(states.size());
  return plan;
}

std::string describePlan(const Scene& scene, const AnimationPlan& plan) {
  std::ostringstream os;
  os << "scene: " << scene.sourceFile.string() << "\n";
  os << "frames: " << plan.jobs.size();
  if (!plan.jobs.empty()) os << " (" << plan.jobs.front().frame << " .. " << plan.jobs.back().frame << ")";
  os << " at " << plan.fps << " fps, " << (plan.stereo ? "stereo (left, right)" : "mono") << ", "
     << scene.settings.width << "x" << scene.settings.height << "\n";
  if (!plan.steps.empty()) {
    os << "volume steps needed: " << plan.neededSteps.size() << " of " << plan.steps.size() << "\n";
    for (int s : plan.neededSteps) {
      const StepFile& f = plan.steps[std::size_t(s)];
      os << "  [" << s << "] t=" << f.time << " s  " << f.file.string() << "\n";
    }
  } else {
    os << "volume: none\n";
  }
  os << "meshes: " << scene.objects.size() << " loaded with the scene";
  if (!plan.meshFiles.empty()) os << ", " << plan.meshFiles.size() << " sequence files";
  os << "\n";
  for (const auto& m : plan.meshFiles) os << "  " << m.string() << "\n";
  os << "index builds: " << plan.meshStates
     << " surface state(s); one build per state while the volume lattice stays the same, plus one per "
        "lattice change\n";
  // Frames in flight hold their steps (one more with linear interpolation) and their images.
  const bool linear = scene.animation.volume &&
                      scene.animation.volume->interpolation == AnimatedVolumeDesc::Interpolation::Linear;
  const std::size_t inFlight = std::min<std::size_t>(std::size_t(plan.residentSteps), plan.jobs.size());
  const std::size_t residentSteps = std::min(inFlight + (linear ? 1 : 0), plan.neededSteps.size());
  const std::size_t resident = plan.bytesPerStep * residentSteps;
  const std::size_t image = std::size_t(scene.settings.width) * std::size_t(scene.settings.height) * 20 *
                            (plan.stereo ? 2 : 1) * inFlight;
  const auto mib = [](std::size_t b) { return double(b) / (1024.0 * 1024.0); };
  os.precision(3);
  os << "memory estimate: " << mib(resident + image) << " MiB (" << residentSteps << " resident step(s) of ~"
     << mib(plan.bytesPerStep) << " MiB + " << mib(image) << " MiB of images)\n";
  os << "outputs:";
  std::size_t shown = 0;
  for (const auto& j : plan.jobs)
    for (const auto& o : j.outputs()) {
      if (shown++ < 4) os << "\n  " << o.string();
    }
  if (shown > 4) os << "\n  ... (" << shown << " files)";
  os << "\n";
  return os.str();
}

}  // namespace voxsurf
