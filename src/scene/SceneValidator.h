#pragma once
// Validate step: rules across keys (sorted transfer function, camera geometry of the static
// camera and of every path key, path keys and mesh keyframes in order, stereo against camera
// and output, material references, something to render) and the existence of referenced
// files (not of sequence files: the pipeline finds those). Resolves material names into the
// meshes' materials; touches no file contents.
#include "scene/SceneDesc.h"

namespace voxsurf::detail::scene {

/// Throws InputError "file:line:col: ..." for the first violated rule.
void validateSceneDesc(SceneDesc& desc);

}  // namespace voxsurf::detail::scene
