#pragma once
namespace voxsurf {
/// How the voxel-polygon index is built (see SurfaceIndex.h). None = brute force reference.
enum class IndexBuilder { Exact, MinMax, None };
}  // namespace voxsurf
