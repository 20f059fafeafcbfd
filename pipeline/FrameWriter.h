#pragma once
// Writes a rendered frame: one EXR (mono, or multi-view with views left/right), or one EXR per
// view (stereo 'separate'), with the standard attributes worldToCamera, worldToNDC and
// framesPerSecond plus voxsurf:frame, voxsurf:time and voxsurf:timeSteps; optional PNG preview
// of the first view. Every file is written atomically (temporary name, then rename).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Imath/ImathMatrix.h>

#include "base/Image.h"
#include "imageio/ExrWriter.h"
#include "imageio/PreviewOverlay.h"
#include "pipeline/FrameJob.h"

namespace voxsurf {

struct FrameOutputOptions {
  ExrOptions exr;
  double fps = 24;
  Rgb previewBackground{0, 0, 0};
  std::optional<ColorBar> colorBar;  ///< drawn on PNG previews only
  /// The burn-in lines of a frame (PreviewLabels.h); empty function or lines: none.
  std::function<std::vector<std::string>(const FrameJob&)> burnIn;
};

/// OpenEXR conventions (row vectors, p' = p M): camera space x right, y up, z along the view.
Imath::M44f worldToCameraMatrix(const CameraDesc& camera);
/// NDC (0,0) top-left, (1,1) bottom-right of the image, after dividing by w (perspective).
Imath::M44f worldToNdcMatrix(const CameraDesc& camera, int width, int height);

/// "step:weight,step:weight" for the voxsurf:timeSteps attribute ("" without a volume).
std::string stepsAttribute(const StepSample& steps);

void writeFrameOutputs(const FrameJob& job, const std::vector<Image>& views,
                       const FrameOutputOptions& options);

}  // namespace voxsurf
