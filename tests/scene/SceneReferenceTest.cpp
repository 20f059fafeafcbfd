// docs/scene-reference.md documents exactly the keys the loader accepts, and its full example
// is a valid scene.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "scene/SceneLoader.h"
#include "scene/SceneTestFiles.h"
#include "surface/IndexBuilder.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;

fs::path referencePage() {
  return fs::path(__FILE__).parent_path() / ".." / ".." / "docs" / "scene-reference.md";
}

std::vector<std::string> referenceLines() {
  std::ifstream in(referencePage());
  EXPECT_TRUE(in.good()) << "cannot open " << referencePage();
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// First-column keys of every Markdown table whose header's first cell is "key".
std::set<std::string> documentedKeys(const std::vector<std::string>& lines) {
  static const std::regex header(R"(^\|\s*key\s*\|)");
  static const std::regex row(R"(^\|\s*`([^`]+)`\s*\|)");
  std::set<std::string> keys;
  bool inKeyTable = false;
  for (const std::string& line : lines) {
    if (line.empty() || line[0] != '|') {
      inKeyTable = false;
      continue;
    }
    std::smatch m;
    if (std::regex_search(line, header)) {
      inKeyTable = true;
    } else if (inKeyTable && std::regex_search(line, m, row)) {
      EXPECT_TRUE(keys.insert(m[1]).second) << "documented twice: " << m[1];
    }
  }
  return keys;
}

/// The ```yaml blocks of the page, in order.
std::vector<std::string> yamlBlocks(const std::vector<std::string>& lines) {
  std::vector<std::string> blocks;
  bool inBlock = false;
  for (const std::string& line : lines) {
    if (!inBlock && line == "```yaml") {
      inBlock = true;
      blocks.emplace_back();
    } else if (inBlock && line == "```") {
      inBlock = false;
    } else if (inBlock) {
      blocks.back() += line + "\n";
    }
  }
  return blocks;
}

std::string firstYamlBlock(const std::vector<std::string>& lines) {
  const std::vector<std::string> blocks = yamlBlocks(lines);
  return blocks.empty() ? std::string() : blocks.front();
}

TEST(SceneReference, DocumentsExactlyTheKeysTheLoaderAccepts) {
  const std::set<std::string> documented = documentedKeys(referenceLines());
  const std::vector<std::string> knownList = knownSceneKeys();
  const std::set<std::string> known(knownList.begin(), knownList.end());
  for (const std::string& k : known) EXPECT_TRUE(documented.count(k)) << "not documented: " << k;
  for (const std::string& k : documented) EXPECT_TRUE(known.count(k)) << "documented but not accepted: " << k;
}

/// The cells of the key table row for `key` ("| `key` | type | default | values | meaning |").
std::vector<std::string> rowOf(const std::vector<std::string>& lines, const std::string& key) {
  for (const std::string& line : lines) {
    if (line.rfind("| `" + key + "` |", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');) cells.push_back(cell);
    return cells;
  }
  ADD_FAILURE() << "no row for " << key << " in " << referencePage();
  return {};
}

/// The `quoted` words of a table cell, in order.
std::vector<std::string> quotedWords(const std::string& cell) {
  static const std::regex word("`([^`]+)`");
  std::vector<std::string> words;
  for (auto it = std::sregex_iterator(cell.begin(), cell.end(), word); it != std::sregex_iterator(); ++it)
    words.push_back((*it)[1]);
  return words;
}

TEST(SceneReference, DocumentsTheIndexBuildersByTheirNames) {
  const std::vector<std::string> row = rowOf(referenceLines(), "render.index");
  ASSERT_GE(row.size(), 4u);
  EXPECT_EQ(quotedWords(row[2]), std::vector<std::string>{toString(RenderSettings{}.indexBuilder)});
  EXPECT_EQ(quotedWords(row[3]), indexBuilderNames());
}

TEST(SceneReference, FullExampleIsAValidScene) {
  const std::string example = firstYamlBlock(referenceLines());
  ASSERT_FALSE(example.empty()) << "no ```yaml block in " << referencePage();
  const fs::path dir = test::testDir();
  test::writeTinyVtk(dir / "booth.vtk", "dust");
  test::writeTetraObj(dir / "table.obj");
  const Scene s = parseScene(example, dir, "booth.yaml");
  ASSERT_TRUE(s.animation.volume.has_value());
  EXPECT_EQ(s.animation.volume->path, dir / "booth.vtk");
  EXPECT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.output.exr, dir / "out/booth.exr");
}

TEST(SceneReference, AnimationExampleIsAValidScene) {
  const std::vector<std::string> blocks = yamlBlocks(referenceLines());
  ASSERT_GE(blocks.size(), 2u) << "no animation example (second ```yaml block) in " << referencePage();
  const fs::path dir = test::testDir();
  test::writeTetraObj(dir / "table.obj");  // the sequences are not read by the loader
  const Scene s = parseScene(blocks[1], dir, "plume.yaml");
  ASSERT_TRUE(s.animation.volume.has_value());
  EXPECT_EQ(s.animation.volume->source, AnimatedVolumeDesc::Source::Sequence);
  EXPECT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.animation.meshes.size(), 2u);
  ASSERT_TRUE(s.animation.cameraPath.has_value());
  EXPECT_EQ(s.animation.cameraPath->keys.size(), 3u);
  ASSERT_TRUE(s.animation.stereo.has_value());
  EXPECT_EQ(s.animation.stereo->layout, StereoDesc::Layout::Separate);
}

}  // namespace
}  // namespace voxsurf
