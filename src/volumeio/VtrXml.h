#pragma once
// Internal to volumeio: the small XML reader behind the VTK XML readers (.vtr, .pvd).
//
// It knows elements, attributes (with the five predefined entities and &#N; references),
// character data, comments, processing instructions, CDATA and DOCTYPE (skipped), and VTK's
// <AppendedData> block: parsing stops at the '_' that starts the block, because what follows
// is raw bytes, not XML. Character data is kept as views into the file, so a large inline
// array is never copied. Not supported (not used by VTK): namespaces, DTD entities.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace voxsurf::detail {

struct XmlAttribute {
  std::string name;
  std::string value;  ///< entities decoded
};

struct XmlElement {
  std::string name;
  std::vector<XmlAttribute> attributes;
  std::vector<XmlElement> children;
  /// Runs of character data directly inside this element, trimmed, blank runs dropped, in
  /// order; views into the file.
  std::vector<std::string_view> text;
  std::size_t offset = 0;  ///< byte offset of the '<' that opens the element (for messages)

  const std::string* attribute(std::string_view attributeName) const;
  const XmlElement* firstChild(std::string_view childName) const;
  std::vector<const XmlElement*> childrenNamed(std::string_view childName) const;
};

struct XmlDocument {
  XmlElement root;
  bool hasAppended = false;        ///< the file has an <AppendedData> element
  std::string appendedEncoding;    ///< its encoding attribute ("raw", "base64"), may be empty
  std::size_t appendedOffset = 0;  ///< byte offset of the <AppendedData> tag
  /// The bytes after the '_' marker, up to the last "</AppendedData>" (or the end of the file).
  std::string_view appended;
};

/// The file being parsed, for error messages.
class XmlSource {
 public:
  XmlSource(std::string_view text, std::filesystem::path file) : m_text(text), m_file(std::move(file)) {}
  std::string_view text() const { return m_text; }
  const std::filesystem::path& file() const { return m_file; }
  /// "line N" of a byte offset.
  std::string lineOf(std::size_t offset) const;
  /// Throws InputError "<file>: line N: <problem>".
  [[noreturn]] void fail(std::size_t offset, const std::string& problem) const;
  /// Throws InputError "<file>: <problem>".
  [[noreturn]] void fail(const std::string& problem) const;

 private:
  std::string_view m_text;
  std::filesystem::path m_file;
};

/// Parses the whole document. Throws InputError naming the file and line on malformed XML
/// (unclosed or mismatched tags, a truncated file, bad attributes or entities).
XmlDocument parseXml(const XmlSource& source);

/// `<Name Name="value">` or `<Name>`, for messages.
std::string describeElement(const XmlElement& e);

}  // namespace voxsurf::detail
