#pragma once
// An independent reference for the volume integral the renderer converges to, for the tests
// and the bench. It shares no sampling code with src/render: it finds the cells a ray crosses
// from every grid plane crossing (sorted), evaluates the trilinear value and gradient of each
// cell itself, and integrates, cell by cell, the optical depth tau = int sigma dt and the
// emission int T sigma C dt (T = exp(-tau)) with adaptive Gauss-Legendre quadrature (5 points
// per panel, a panel split in two until both halves agree with it to `tolerance`). Along a ray
// inside one cell the trilinear field is a cubic in t. Each cell's segment is first cut where an
// iso contour's opacity has a kink: its value's crossings and its shell's edges, outside which
// the opacity is 0 (a shell entering a panel by a sliver between the last node and the panel's
// end was missed by the panel and both halves alike). The only non-smooth points left are the
// transfer function's table entries, which the adaptive split resolves.
//
// The model is the renderer's own (docs/algorithm.md): sigma and colour from
// TransferFunction::evaluate (with iso contours, |gradient|) or lookup, the sample colour from
// Shader::shadeVolume (eq. 1, depth cue at t), samples from camera.near on, nothing where a
// cell has no data, and the ray stops where the transmittance reaches
// 1 - render.termination_opacity (the limit of the renderer's early termination). Volumes
// only: a scene with surfaces is refused (std::invalid_argument).
#include "base/Image.h"
#include "render/Camera.h"
#include "render/RenderScene.h"
#include "render/RenderSettings.h"

namespace voxsurf::reference {

struct ReferenceOptions {
  double tolerance = 1e-9;  ///< per panel, absolute, on tau and on the emission
  int maxDepth = 40;        ///< panel splits
};

/// Premultiplied RGBA of one ray (dir unit length, world space), from tStart on.
Rgba traceReference(const RenderScene& scene, const RenderSettings& settings, const Vec3& origin,
                    const Vec3& dir, double tStart, const ReferenceOptions& options = {});

/// The image renderImage converges to as the step goes to 0 (depth is not computed: +inf).
Image renderReference(const RenderScene& scene, const CameraDesc& camera, const RenderSettings& settings,
                      const ReferenceOptions& options = {});

}  // namespace voxsurf::reference
