#include "pipeline/FrameWriter.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "base/Error.h"
#include "imageio/PngWriter.h"
#include "render/Camera.h"

namespace voxsurf {

Imath::M44f worldToCameraMatrix(const CameraDesc& desc) {
  const Camera cam(desc, 1, 1);
  const Vec3 axes[3] = {cam.right(), cam.up(), cam.forward()};
  Imath::M44f m;  // identity
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) m[i][j] = float(axes[j][std::size_t(i)]);
    m[3][j] = float(-dot(desc.position, axes[j]));
    m[j][3] = 0;
  }
  m[3][3] = 1;
  return m;
}

Imath::M44f worldToNdcMatrix(const CameraDesc& desc, int width, int height) {
  const double aspect = double(width) / double(height);
  Imath::M44f p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p[i][j] = 0;
  if (desc.projection == CameraDesc::Projection::Perspective) {
    const double hh = std::tan(desc.fovYDegrees * std::numbers::pi / 360.0), hw = hh * aspect;
    p[0][0] = float(0.5 / hw);
    p[2][0] = float(0.5 - 0.5 * desc.shiftX * hh / hw);
    p[1][1] = float(-0.5 / hh);
    p[2][1] = float(0.5 + 0.5 * desc.shiftY);
    p[2][2] = 1;
    p[2][3] = 1;  // w = z_camera
  } else {
    const double hh = desc.orthoHeight * 0.5, hw = hh * aspect;
    p[0][0] = float(0.5 / hw);
    p[3][0] = float(0.5 - 0.5 * desc.shiftX * hh / hw);
    p[1][1] = float(-0.5 / hh);
    p[3][1] = float(0.5 + 0.5 * desc.shiftY);
    p[2][2] = 1;
    p[3][3] = 1;
  }
  return worldToCameraMatrix(desc) * p;
}

std::string stepsAttribute(const StepSample& steps) {
  std::ostringstream os;
  for (std::size_t i = 0; i < steps.steps.size(); ++i)
    os << (i ? "," : "") << steps.steps[i].first << ":" << steps.steps[i].second;
  return os.str();
}

void addErrorAttributes(const ErrorEstimate& e, const std::string& prefix,
                        std::map<std::string, ExrAttribute>& attributes) {
  attributes[prefix + "voxsurf:step"] = e.step;
  if (!e.valid) return;
  attributes[prefix + "voxsurf:errorRMSE"] = e.rmse;
  attributes[prefix + "voxsurf:errorMax"] = e.maxAbs;
  attributes[prefix + "voxsurf:errorOrder"] = e.order;
  attributes[prefix + "voxsurf:errorPixels"] = e.pixels;
}

void writeFrameOutputs(const FrameJob& job, const std::vector<Image>& views,
                       const FrameOutputOptions& options, const std::vector<ErrorEstimate>& errors) {
  if (views.size() != job.views.size() || views.empty())
    throw RenderError("frame " + std::to_string(job.frame) + ": view count mismatch");
  if (!errors.empty() && errors.size() != views.size())
    throw RenderError("frame " + std::to_string(job.frame) + ": error estimate count mismatch");
  auto frameFor = [&](std::size_t first, std::size_t count) {
    ExrFrame f;
    for (std::size_t v = first; v < first + count; ++v) {
      const CameraDesc& c = job.views[v].camera;
      f.views.push_back({job.views[v].name, &views[v], worldToCameraMatrix(c),
                         worldToNdcMatrix(c, views[v].width, views[v].height)});
    }
    const CameraDesc& cam = job.views[first].camera;
    f.worldToCamera = worldToCameraMatrix(cam);
    f.worldToNDC = worldToNdcMatrix(cam, views[first].width, views[first].height);
    f.framesPerSecond = FrameRate::fromDouble(options.fps);
    f.attributes["voxsurf:frame"] = job.frame;
    f.attributes["voxsurf:time"] = job.time;
    f.attributes["voxsurf:timeSteps"] = stepsAttribute(job.steps);
    if (!errors.empty()) {
      // Unprefixed: the default (first) view's, as for worldToCamera; in a multi-view file
      // every view's own under its name too.
      addErrorAttributes(errors[first], "", f.attributes);
      if (count > 1)
        for (std::size_t v = first; v < first + count; ++v)
          addErrorAttributes(errors[v], job.views[v].name + ".", f.attributes);
    }
    return f;
  };
  // EXR first, preview last: a preview under its final name always has its EXR beside it (a
  // failed EXR write leaves no preview). A preview that fails after its EXR leaves the frame
  // incomplete for --resume and `verify` (they expect the preview too), so it is redone.
  if (!job.output.empty()) {
    writeExr(job.output, frameFor(0, views.size()), options.exr);
  } else {
    for (std::size_t v = 0; v < views.size(); ++v)
      if (!job.views[v].output.empty()) writeExr(job.views[v].output, frameFor(v, 1), options.exr);
  }
  PreviewOverlay overlay;
  overlay.colorBar = options.colorBar;
  if (options.burnIn) overlay.lines = options.burnIn(job);
  if (!job.png.empty()) writePngPreview(job.png, views[0], options.previewBackground, overlay);
  for (std::size_t v = 0; v < views.size(); ++v)
    if (!job.views[v].png.empty())
      writePngPreview(job.views[v].png, views[v], options.previewBackground, overlay);
}

}  // namespace voxsurf
