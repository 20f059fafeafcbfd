#include "volumeio/PvdReader.h"

#include <cctype>

#include <algorithm>
#include <climits>
#include <cmath>
#include <string>
#include <utility>

#include "base/Error.h"
#include "base/FormatNumber.h"
#include "base/FileBytes.h"
#include "volumeio/VtkText.h"
#include "volumeio/VtrXml.h"

namespace voxsurf {
namespace {

struct Located {
  PvdEntry entry;
  std::size_t offset;  ///< of the <DataSet> tag
};

const std::string& required(const detail::XmlSource& src, const detail::XmlElement& e, const char* name) {
  const std::string* v = e.attribute(name);
  if (!v) {
    src.fail(e.offset, std::string("<DataSet> has no ") + name +
                           " attribute; each DataSet needs timestep=\"t\" and file=\"name.vtr\"");
  }
  return *v;
}

Located parseDataSet(const detail::XmlSource& src, const detail::XmlElement& e,
                     const std::filesystem::path& baseDir) {
  Located out{{}, e.offset};
  const std::string& t = required(src, e, "timestep");
  if (!detail::parseNumber(detail::trimmed(t), out.entry.time))
    src.fail(e.offset, "<DataSet> timestep " + detail::quoteForMessage(t) + " is not a number");
  if (!std::isfinite(out.entry.time)) {
    src.fail(e.offset, "<DataSet> timestep " + detail::quoteForMessage(t) +
                           " is not finite; every time step needs a finite time");
  }
  const std::string& f = required(src, e, "file");
  if (detail::trimmed(f).empty())
    src.fail(e.offset, "<DataSet> has an empty file attribute; give the data set's file name");
  const std::filesystem::path p(std::string(detail::trimmed(f)));
  out.entry.file = p.is_absolute() ? p : (baseDir / p).lexically_normal();
  std::string ext = p.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".pvd")
    src.fail(e.offset, "<DataSet> file " + detail::quoteForMessage(f) +
                           " is another ParaView collection (.pvd); collections do not nest: list the "
                           "data file of each time step (.vtr, .vtk or .vdb) here");
  if (const std::string* part = e.attribute("part")) {
    long long v = 0;
    if (!detail::parseInteger(detail::trimmed(*part), v) || v < 0 || v > INT_MAX)
      src.fail(e.offset,
               "<DataSet> part " + detail::quoteForMessage(*part) + " is not a non-negative integer");
    out.entry.part = int(v);
  }
  return out;
}

}  // namespace

std::vector<PvdEntry> readPvd(const std::filesystem::path& file) {
  const FileBytes bytes(file, "a .pvd file");
  const detail::XmlSource src(bytes.bytes(), file);
  if (detail::trimmed(bytes.bytes()).empty())
    src.fail("the file is empty; expected a ParaView collection (.pvd)");
  const detail::XmlDocument doc = detail::parseXml(src);
  const detail::XmlElement& root = doc.root;
  const std::string* type = root.attribute("type");
  if (root.name != "VTKFile" || !type || *type != "Collection") {
    src.fail(root.offset,
             "not a ParaView collection: expected <VTKFile type=\"Collection\">, found <" + root.name +
                 (type ? " type=\"" + *type + "\"" : std::string()) + ">" +
                 (type && root.name == "VTKFile" ? "; this is a data set file, read it directly" : ""));
  }
  const detail::XmlElement* collection = root.firstChild("Collection");
  if (!collection) src.fail(root.offset, "<VTKFile type=\"Collection\"> has no <Collection> element");
  std::vector<Located> sets;
  const std::filesystem::path baseDir = file.parent_path();
  for (const detail::XmlElement* e : collection->childrenNamed("DataSet"))
    sets.push_back(parseDataSet(src, *e, baseDir));
  if (sets.empty())
    src.fail(collection->offset, "the <Collection> has no <DataSet> entries; there is nothing to read");
  std::stable_sort(sets.begin(), sets.end(), [](const Located& a, const Located& b) {
    return a.entry.time < b.entry.time || (a.entry.time == b.entry.time && a.entry.part < b.entry.part);
  });
  for (std::size_t i = 1; i < sets.size(); ++i) {
    const Located &a = sets[i - 1], &b = sets[i];
    if (a.entry.time == b.entry.time && a.entry.part == b.entry.part) {
      const auto& [first, second] = a.offset < b.offset ? std::pair(a, b) : std::pair(b, a);
      src.fail(second.offset, "this <DataSet> repeats timestep " + formatNumber(a.entry.time) + " part " +
                                  std::to_string(a.entry.part) + " of the DataSet at " +
                                  src.lineOf(first.offset) + " ('" + first.entry.file.string() +
                                  "'); each time step may list each part once");
    }
  }
  std::vector<PvdEntry> out;
  out.reserve(sets.size());
  for (auto& s : sets) out.push_back(std::move(s.entry));
  return out;
}

}  // namespace voxsurf
