#pragma once
// The animation keys of a scene file, parsed and validated but not expanded: which frames,
// which volume time steps, mesh sequences and keyframes, the camera path or orbit, stereo.
// The scene module loads none of the files named here and interpolates nothing; the frame
// pipeline does both. Every key is documented in docs/scene-reference.md.
//
// Time convention: frame f shows scene time timeOfFrame(f) = timeOffset + (f - 1) / fps
// (seconds), so frame 1 is at timeOffset.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "base/Vec3.h"
#include "meshio/Transform.h"
#include "shading/Material.h"
#include "volumeio/RectilinearVolume.h"

namespace voxsurf {

/// Where a value came from, so the pipeline can report problems (a frame spec it cannot parse,
/// a sequence without files) as `scene.yaml:12:9: ...` like the loader does.
struct SceneFileLocation {
  std::string file;  ///< the scene's name as the loader's messages show it
  int line = 0;      ///< 1-based; 0 means unknown
  int column = 0;    ///< 1-based

  bool known() const { return line > 0; }
  /// "scene.yaml:12:9", or just the file when the line is unknown.
  std::string where() const {
    return known() ? file + ":" + std::to_string(line) + ":" + std::to_string(column) : file;
  }
};

/// The scene's volume as the scene file names it: one file (.vtk, .vtr or .vdb), a numbered
/// sequence, or a .pvd collection. Never loaded by loadScene(): the frame pipeline loads the
/// steps the planned frames need.
struct AnimatedVolumeDesc {
  enum class Source {
    File,      ///< `volume.file`: one step, shown in every frame
    Sequence,  ///< `volume.sequence`: numbered files, one step each
    Pvd,       ///< `volume.pvd`: steps and their times from a ParaView collection
  };
  enum class Format { LegacyVtk, Vtr, Vdb };
  enum class Interpolation { Hold, Nearest, Linear };
  enum class SequenceEnd { Clip, Extend, Repeat, PingPong };
  /// `volume.inactive` (.vdb only): an inactive voxel holds its stored value (the background or
  /// its tile's value, as OpenVDB reads it) or no data (never sampled).
  enum class Inactive { Value, NoData };

  Source source = Source::File;
  /// The file, the pattern ('#' runs / %d / %0Nd in the file name; files not checked to exist)
  /// or the .pvd file (checked to exist), resolved against the scene file's directory.
  std::filesystem::path path;
  SceneFileLocation pathLoc;
  /// By the extension of the file or pattern (.vdb, .vtr, anything else legacy VTK, case
  /// insensitive); nullopt for a .pvd, whose listed files decide.
  std::optional<Format> format;
  std::string grid;                     ///< VDB grid name; empty: the first float grid
  std::string arrayName;                ///< VTK array name; empty: the first scalar array
  Inactive inactive = Inactive::Value;  ///< .vdb: what inactive voxels hold
  /// `volume.cell_data`: what a VTK file's cell-centred array becomes (nodes: averaged to the
  /// nodes, the default; constant: constant per cell). Given (cellDataGiven), a file whose array
  /// is point data is refused at load, with cellDataLoc.
  CellDataMode cellData = CellDataMode::Nodes;
  bool cellDataGiven = false;
  SceneFileLocation cellDataLoc;
  double firstStepTime = 0;        ///< Sequence: scene time of the first file found, seconds
  double stepIntervalSeconds = 0;  ///< Sequence: seconds between files; 0: one file per frame (1 / fps)
  Interpolation interpolation = Interpolation::Hold;  ///< between steps
  SequenceEnd sequenceEnd = SequenceEnd::Extend;      ///< frames outside the steps' time range
};

/// A rigid placement keyframe of a mesh: applied after the mesh's static `transform`
/// (p' = K(frame) T p), interpolated linearly between keyframes, held outside their range.
struct MeshKeyframe {
  double frame = 1;
  Transform transform;  ///< scale, rotate_degrees, translate of the keyframe
  SceneFileLocation loc;
};

/// A `meshes[]` item that is animated: a per-frame mesh `sequence`, or `keyframes`, or both.
struct MeshAnimationDesc {
  std::size_t listIndex = 0;  ///< index in the scene file's `meshes` list
  std::optional<std::size_t>
      objectIndex;  ///< into Scene::objects for a loaded `file` mesh; nullopt for a sequence
  std::string name;
  /// Empty for a `file` mesh; else the pattern (frame placeholder in the file name), resolved
  /// against the scene directory; the files are not checked to exist.
  std::filesystem::path sequence;
  SceneFileLocation sequenceLoc;
  /// What building each frame's mesh of a sequence needs (for a `file` mesh, the loaded
  /// SceneObject already has them applied).
  Material material;  ///< named materials already resolved
  bool sheet = false;
  double creaseAngleDegrees = 30.0;
  Transform transform;                  ///< the static `transform`, applied before the keyframes
  std::vector<MeshKeyframe> keyframes;  ///< strictly increasing frame; empty: no rigid motion
};

/// One key of `camera.path`. Exactly one of frame and time is set.
struct CameraPathKeyDesc {
  std::optional<double> frame;
  std::optional<double> time;  ///< seconds
  Vec3 position{0, 0, 0};
  Vec3 lookAt{0, 0, 0};
  Vec3 up{0, 0, 1};           ///< default: the static camera's `up`
  double fovYDegrees = 40.0;  ///< default: the static camera's `fov_y`
  SceneFileLocation loc;      ///< of the key's map
};

struct CameraPathDesc {
  bool constantSpeed = false;
  std::vector<CameraPathKeyDesc> keys;  ///< >= 1, strictly increasing in time
  SceneFileLocation loc;
};

/// A camera circling the vertical axis through `center`, looking at the axis. Up is +z.
struct CameraOrbitDesc {
  Vec3 center{0, 0, 0};
  double radius = 1;        ///< > 0, horizontal distance of the camera from the axis
  double height = 0;        ///< absolute z of the camera (default center.z)
  double targetHeight = 0;  ///< absolute z of the look-at point on the axis (default center.z)
  double startDegrees =
      0;  ///< angle at time 0: 0 = +x from the center, 90 = +y (counter-clockwise seen from above)
  /// Exactly one is set: a rate, or full turns over the rendered frame range.
  std::optional<double> degreesPerSecond;
  std::optional<double> turns;
  SceneFileLocation loc;
};

struct StereoDesc {
  enum class Layout {
    Multiview,  ///< one EXR per frame with views left and right
    Separate,   ///< one file per view; output.exr (and output.png) contain %V or %v
  };
  double interaxial = 0.065;  ///< eye separation, world units
  double convergence = 3.0;   ///< distance of the zero-parallax plane, world units
  Layout layout = Layout::Multiview;
  SceneFileLocation loc;
};

struct AnimationDesc {
  double fps = 24;
  /// The default frame spec ("1-48"), as written; empty when not given. The CLI's --frames
  /// overrides it. Parsed by the pipeline, which reports errors at framesLoc.
  std::string frames;
  SceneFileLocation framesLoc;
  double timeOffset = 0;  ///< scene time of frame 1, seconds
  int residentSteps = 2;  ///< how many volume time steps may be loaded at once
  /// Set exactly when the scene has a volume.
  std::optional<AnimatedVolumeDesc> volume;
  std::vector<MeshAnimationDesc> meshes;     ///< animated meshes only, in file order
  std::optional<CameraPathDesc> cameraPath;  ///< at most one of cameraPath and cameraOrbit
  std::optional<CameraOrbitDesc> cameraOrbit;
  std::optional<StereoDesc> stereo;

  double timeOfFrame(double frame) const { return timeOffset + (frame - 1) / fps; }
};

}  // namespace voxsurf
