#include "vdb/VdbIo.h"

#include <algorithm>
#include <mutex>
#include <sstream>
#include <system_error>
#include <vector>

#include <openvdb/io/File.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "base/Error.h"
#include "vdb/VdbFileCheck.h"

namespace voxsurf {

namespace {

struct GridInfo {
  std::string name;
  std::string valueType;  // "float", "vec3s", ...
  bool isFloat = false;
};

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// Opens `file` for reading; InputError for a missing or non-VDB file. With `delayLoad` the file
// is mapped and a grid read from it has its leaf buffers still on disk (loadLeavesInParallel
// reads them); no private copy of the file is made, as nothing is left unread once the grid is
// returned.
void openForReading(openvdb::io::File& f, const std::filesystem::path& file, bool delayLoad = false) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw InputError("VDB file " + quoted(file) +
                     " does not exist; check the path (relative paths are resolved "
                     "against the current directory or the scene file)");
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError("VDB file " + quoted(file) + " is not a regular file");
  // Before OpenVDB reads a length: past the end of a truncated file it allocates by garbage.
  checkVdbFileFraming(file);
  try {
    if (delayLoad) f.setCopyMaxBytes(0);
    f.open(delayLoad);
  } catch (const openvdb::Exception& e) {
    throw InputError(quoted(file) + " is not a readable OpenVDB file (" + e.what() + ")");
  }
}

std::vector<GridInfo> readGridInfo(openvdb::io::File& f, const std::filesystem::path& file) {
  openvdb::GridPtrVecPtr grids;
  try {
    grids = f.readAllGridMetadata();
  } catch (const openvdb::Exception& e) {
    throw InputError("cannot read the grid list of " + quoted(file) + " (" + e.what() + ")");
  }
  std::vector<GridInfo> out;
  for (const auto& g : *grids) out.push_back({g->getName(), g->valueType(), g->isType<openvdb::FloatGrid>()});
  return out;
}

std::string listGrids(const std::vector<GridInfo>& grids, bool floatsOnly, bool withTypes) {
  std::string s;
  for (const GridInfo& g : grids) {
    if (floatsOnly && !g.isFloat) continue;
    if (!s.empty()) s += ", ";
    s += "'" + g.name + "'";
    if (withTypes) s += " (" + g.valueType + ")";
  }
  return s;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

[[noreturn]] void throwMissingGrid(const std::filesystem::path& file, const std::string& name,
                                   const std::vector<GridInfo>& grids) {
  std::ostringstream os;
  os << quoted(file) << " has no grid named '" << name << "'";
  const GridInfo* best = nullptr;
  std::size_t bestDistance = 0;
  for (const GridInfo& g : grids) {
    if (!g.isFloat) continue;
    const std::size_t d = editDistance(name, g.name);
    if (!best || d < bestDistance) {
      best = &g;
      bestDistance = d;
    }
  }
  if (best && bestDistance <= std::max<std::size_t>(2, name.size() / 3))
    os << "; did you mean '" << best->name << "'? Float grids in the file: ";
  else
    os << "; float grids in the file: ";
  os << listGrids(grids, true, false);
  throw InputError(os.str());
}

// The grid to read: `name`, or the first float grid. Throws with the file's grid list.
const GridInfo& chooseGrid(const std::filesystem::path& file, const std::string& name,
                           const std::vector<GridInfo>& grids) {
  const auto firstFloat =
      std::find_if(grids.begin(), grids.end(), [](const GridInfo& g) { return g.isFloat; });
  if (firstFloat == grids.end()) {
    if (grids.empty()) throw InputError(quoted(file) + " contains no grids");
    throw InputError(quoted(file) + " has no float grid (it holds " + listGrids(grids, false, true) +
                     "); voxsurf renders scalar float grids: convert one to a FloatGrid");
  }
  if (name.empty()) return *firstFloat;
  const auto it = std::find_if(grids.begin(), grids.end(), [&](const GridInfo& g) { return g.name == name; });
  if (it == grids.end()) throwMissingGrid(file, name, grids);
  if (!it->isFloat)
    throw InputError("grid '" + name + "' in " + quoted(file) + " holds " + it->valueType +
                     " values, not float; float grids in the file: " + listGrids(grids, true, false));
  return *it;
}

// Reads every leaf buffer of a grid opened with delayed loading, the leaves in parallel: the
// decompression, not the disk, bounds a VDB read (0.2 s of a 35 MB fog, on one core), and
// io::File reads the leaves of a grid one after another. LeafBuffer loads under its own lock,
// so each leaf is read once whichever thread touches it. Afterwards the grid is fully in
// memory, as a read without delayed loading leaves it, and the file may change.
void loadLeavesInParallel(const openvdb::FloatGrid& grid) {
  std::vector<const openvdb::FloatTree::LeafNodeType*> leaves;
  leaves.reserve(grid.tree().leafCount());
  for (auto it = grid.tree().cbeginLeaf(); it; ++it) leaves.push_back(it.getLeaf());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, leaves.size(), 64),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i) (void)leaves[i]->buffer().data();
                    });
}

}  // namespace

void initializeOpenVdb() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

std::vector<std::string> listFloatGrids(const std::filesystem::path& file) {
  initializeOpenVdb();
  openvdb::io::File f(file.string());
  openForReading(f, file);
  std::vector<std::string> names;
  for (const GridInfo& g : readGridInfo(f, file))
    if (g.isFloat) names.push_back(g.name);
  f.close();
  return names;
}

std::shared_ptr<VdbVolume> loadVdbVolume(const std::filesystem::path& file, const std::string& gridName,
                                         EmptyGridPolicy emptyGrid, VdbInactive inactive) {
  initializeOpenVdb();
  openvdb::io::File f(file.string());
  openForReading(f, file, /*delayLoad=*/true);
  const std::vector<GridInfo> grids = readGridInfo(f, file);
  const GridInfo& chosen = chooseGrid(file, gridName, grids);
  openvdb::FloatGrid::Ptr grid;
  try {
    grid = openvdb::gridPtrCast<openvdb::FloatGrid>(f.readGrid(chosen.name));
    if (grid) loadLeavesInParallel(*grid);
  } catch (const std::exception& e) {  // openvdb::Exception, or a read error from a leaf
    throw InputError("cannot read grid '" + chosen.name + "' from " + quoted(file) + " (" + e.what() + ")");
  }
  f.close();
  if (!grid) throw InputError("grid '" + chosen.name + "' in " + quoted(file) + " is not a float grid");
  if (emptyGrid == EmptyGridPolicy::Error && grid->activeVoxelCount() == 0)
    throw InputError("grid '" + chosen.name + "' in " + quoted(file) +
                     " has no active voxels: nothing to render; choose another grid or file");
  return std::make_shared<VdbVolume>(grid, quoted(file), inactive);
}

void writeVdb(const std::filesystem::path& file, const std::vector<openvdb::GridBase::Ptr>& grids) {
  initializeOpenVdb();
  try {
    openvdb::io::File f(file.string());
    f.write(openvdb::GridCPtrVec(grids.begin(), grids.end()));
    f.close();
  } catch (const openvdb::Exception& e) {
    throw RenderError("cannot write VDB file " + quoted(file) + " (" + e.what() + ")");
  }
}

}  // namespace voxsurf
