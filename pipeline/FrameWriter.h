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
#include "render/ErrorEstimate.h"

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

/// The error attributes of one view (docs/formats/outputs.md): voxsurf:step (e.step) always, and
/// voxsurf:errorRMSE, voxsurf:errorMax, voxsurf:errorOrder, voxsurf:errorPixels when `e` is
/// valid; each name gets `prefix` in front (a view's "right." in a multi-view file).
void addErrorAttributes(const ErrorEstimate& e, const std::string& prefix,
                        std::map<std::string, ExrAttribute>& attributes);

/// `errors`: one per view, or empty (no estimate attributes; voxsurf:step is then not written).
void writeFrameOutputs(const FrameJob& job, const std::vector<Image>& views,
                       const FrameOutputOptions& options, const std::vector<ErrorEstimate>& errors = {});

}  // namespace voxsurf
