#pragma once
// Validate step: rules across keys (sorted transfer function, camera geometry, material
// references, something to render) and the existence of referenced files. Resolves material
// names into the meshes' materials; touches no file contents.
#include "scene/SceneDesc.h"

namespace voxsurf::detail::scene {

/// Throws InputError "file:line:col: ..." for the first violated rule.
void validateSceneDesc(SceneDesc& desc);

}  // namespace voxsurf::detail::scene
