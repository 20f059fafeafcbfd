#include "volumeio/VtrXml.h"

#include <algorithm>
#include <charconv>

#include "base/Error.h"
#include "volumeio/VtkText.h"

namespace voxsurf::detail {
namespace {

constexpr std::size_t kMaxDepth = 64;  // VTK files nest 6 deep; this only guards the stack

bool isNameEnd(char c) { return isSpace(c) || c == '/' || c == '>' || c == '=' || c == '<'; }

void appendUtf8(std::string& out, unsigned long cp) {
  if (cp < 0x80) {
    out.push_back(char(cp));
  } else if (cp < 0x800) {
    out.push_back(char(0xC0 | (cp >> 6)));
    out.push_back(char(0x80 | (cp & 0x3F)));
  } else if (cp < 0x10000) {
    out.push_back(char(0xE0 | (cp >> 12)));
    out.push_back(char(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(char(0x80 | (cp & 0x3F)));
  } else {
    out.push_back(char(0xF0 | (cp >> 18)));
    out.push_back(char(0x80 | ((cp >> 12) & 0x3F)));
    out.push_back(char(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(char(0x80 | (cp & 0x3F)));
  }
}

class XmlParser {
 public:
  explicit XmlParser(const XmlSource& source) : m_src(source), m_text(source.text()) {}

  XmlDocument parse() {
    if (m_text.substr(0, 3) == "\xEF\xBB\xBF") m_pos = 3;  // UTF-8 byte order mark
    while (m_pos < m_text.size() && !m_stopped) {
      if (m_text[m_pos] != '<') {
        characterData();
      } else if (startsWith("<?")) {
        skipPast("?>", "processing instruction '<?...?>'");
      } else if (startsWith("<!--")) {
        skipPast("-->", "comment '<!-- ... -->'");
      } else if (startsWith("<![CDATA[")) {
        const std::size_t begin = m_pos + 9;
        skipPast("]]>", "CDATA section");
        addText(m_text.substr(begin, m_pos - 3 - begin), begin);
      } else if (startsWith("<!")) {
        skipPast(">", "declaration '<!...>'");
      } else if (startsWith("</")) {
        endTag();
      } else {
        startTag();
      }
    }
    if (!m_stack.empty()) {
      const XmlElement& open = *m_stack.back();
      m_src.fail(m_text.size(), "the file ends inside " + describeElement(open) + " (opened at " +
                                    m_src.lineOf(open.offset) +
                                    "); the file is truncated or a closing tag is missing");
    }
    if (!m_haveRoot) m_src.fail("no XML element found; expected a VTK XML file starting with <VTKFile>");
    return std::move(m_doc);
  }

 private:
  bool startsWith(std::string_view s) const { return m_text.compare(m_pos, s.size(), s) == 0; }

  void skipPast(std::string_view end, const char* what) {
    const std::size_t at = m_text.find(end, m_pos);
    if (at == std::string_view::npos)
      m_src.fail(m_pos, std::string("unterminated ") + what + "; the file is truncated");
    m_pos = at + end.size();
  }

  void characterData() {
    const std::size_t lt = m_text.find('<', m_pos);
    const std::size_t end = lt == std::string_view::npos ? m_text.size() : lt;
    addText(m_text.substr(m_pos, end - m_pos), m_pos);
    m_pos = end;
  }

  void addText(std::string_view run, std::size_t at) {
    const std::size_t first = run.find_first_not_of(kSpaceChars);
    if (first == std::string_view::npos) return;
    run = trimmed(run);
    if (m_stack.empty()) {
      m_src.fail(at + first, "text " + quoteForMessage(run) +
                                 " outside the root element; the file is not well-formed XML");
    }
    m_stack.back()->text.push_back(run);
  }

  std::string name() {
    const std::size_t begin = m_pos;
    while (m_pos < m_text.size() && !isNameEnd(m_text[m_pos])) ++m_pos;
    if (m_pos == begin)
      m_src.fail(begin, "expected an element or attribute name after '<'; the file is not well-formed XML");
    return std::string(m_text.substr(begin, m_pos - begin));
  }

  void skipSpace() {
    while (m_pos < m_text.size() && isSpace(m_text[m_pos])) ++m_pos;
  }

  void endTag() {
    const std::size_t at = m_pos;
    m_pos += 2;
    const std::string n = name();
    skipSpace();
    if (m_pos >= m_text.size() || m_text[m_pos] != '>')
      m_src.fail(at, "malformed closing tag </" + n + "; expected '>'");
    ++m_pos;
    if (m_stack.empty()) m_src.fail(at, "closing tag </" + n + "> without an opening tag");
    const XmlElement& open = *m_stack.back();
    if (open.name != n) {
      m_src.fail(at, "closing tag </" + n + "> does not match <" + open.name + "> opened at " +
                         m_src.lineOf(open.offset) + "; the file is not well-formed XML");
    }
    m_stack.pop_back();
  }

  void startTag() {
    XmlElement e;
    e.offset = m_pos;
    ++m_pos;
    e.name = name();
    bool selfClosing = false;
    for (;;) {
      skipSpace();
      if (m_pos >= m_text.size())
        m_src.fail(e.offset, "the file ends inside the tag <" + e.name + "; the file is truncated");
      if (m_text[m_pos] == '>') {
        ++m_pos;
        break;
      }
      if (startsWith("/>")) {
        m_pos += 2;
        selfClosing = true;
        break;
      }
      attribute(e);
    }
    XmlElement* placed;
    if (m_stack.empty()) {
      if (m_haveRoot) {
        m_src.fail(e.offset, "a second root element <" + e.name + "> after </" + m_doc.root.name +
                                 ">; the file is not well-formed XML");
      }
      m_haveRoot = true;
      m_doc.root = std::move(e);
      placed = &m_doc.root;
    } else {
      // Pointers on the stack stay valid: only the innermost open element gains children.
      m_stack.back()->children.push_back(std::move(e));
      placed = &m_stack.back()->children.back();
    }
    if (placed->name == "AppendedData") {
      appendedData(*placed, selfClosing);
      return;
    }
    if (selfClosing) return;
    if (m_stack.size() >= kMaxDepth)
      m_src.fail(placed->offset, "elements are nested more than " + std::to_string(kMaxDepth) + " deep");
    m_stack.push_back(placed);
  }

  void attribute(XmlElement& e) {
    const std::size_t at = m_pos;
    XmlAttribute a;
    a.name = name();
    skipSpace();
    if (m_pos >= m_text.size() || m_text[m_pos] != '=')
      m_src.fail(at, "attribute '" + a.name + "' of <" + e.name + "> has no '=\"value\"'");
    ++m_pos;
    skipSpace();
    const char quote = m_pos < m_text.size() ? m_text[m_pos] : '\0';
    if (quote != '"' && quote != '\'')
      m_src.fail(at, "the value of attribute '" + a.name + "' of <" + e.name + "> is not in quotes");
    const std::size_t close = m_text.find(quote, m_pos + 1);
    if (close == std::string_view::npos)
      m_src.fail(at, "the value of attribute '" + a.name + "' of <" + e.name + "> has no closing quote");
    a.value = decodeEntities(m_text.substr(m_pos + 1, close - m_pos - 1), at);
    m_pos = close + 1;
    for (const auto& other : e.attributes)
      if (other.name == a.name)
        m_src.fail(at, "attribute '" + a.name + "' appears twice in <" + e.name + ">");
    e.attributes.push_back(std::move(a));
  }

  std::string decodeEntities(std::string_view s, std::size_t at) const {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i] != '&') {
        out.push_back(s[i]);
        continue;
      }
      const std::size_t semi = s.find(';', i);
      if (semi == std::string_view::npos)
        m_src.fail(at, "'&' without ';' in an attribute value; write '&amp;' for a literal '&'");
      const std::string_view ent = s.substr(i + 1, semi - i - 1);
      if (ent == "lt") {
        out.push_back('<');
      } else if (ent == "gt") {
        out.push_back('>');
      } else if (ent == "amp") {
        out.push_back('&');
      } else if (ent == "quot") {
        out.push_back('"');
      } else if (ent == "apos") {
        out.push_back('\'');
      } else if (ent.size() > 1 && ent[0] == '#') {
        const bool hex = ent[1] == 'x' || ent[1] == 'X';
        const std::string_view digits = ent.substr(hex ? 2 : 1);
        unsigned long cp = 0;
        const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), cp, hex ? 16 : 10);
        if (digits.empty() || r.ec != std::errc() || r.ptr != digits.data() + digits.size() || cp > 0x10FFFF)
          m_src.fail(at, "bad character reference '&" + std::string(ent) + ";' in an attribute value");
        appendUtf8(out, cp);
      } else {
        m_src.fail(at, "unknown entity '&" + std::string(ent) +
                           ";' in an attribute value; XML knows &lt; &gt; &amp; &quot; &apos;");
      }
      i = semi;
    }
    return out;
  }

  // <AppendedData encoding="raw"> whitespace '_' bytes... </AppendedData>. The bytes may
  // contain anything, so the end is the last closing tag in the file.
  void appendedData(const XmlElement& e, bool selfClosing) {
    m_doc.hasAppended = true;
    m_doc.appendedOffset = e.offset;
    if (const std::string* enc = e.attribute("encoding")) m_doc.appendedEncoding = *enc;
    m_stopped = true;
    if (selfClosing) return;
    skipSpace();
    if (m_pos >= m_text.size() || m_text[m_pos] != '_') {
      m_src.fail(e.offset, "<AppendedData> must start with '_' before its data, found " +
                               (m_pos >= m_text.size() ? std::string("the end of the file")
                                                       : quoteForMessage(m_text.substr(m_pos, 10))));
    }
    const std::size_t begin = m_pos + 1;
    const std::size_t close = m_text.rfind("</AppendedData>");
    const std::size_t end = close != std::string_view::npos && close >= begin ? close : m_text.size();
    m_doc.appended = m_text.substr(begin, end - begin);
    m_stack.clear();  // the rest of the file is data; closing tags are not checked
  }

  const XmlSource& m_src;
  std::string_view m_text;
  std::size_t m_pos = 0;
  XmlDocument m_doc;
  bool m_haveRoot = false;
  bool m_stopped = false;
  std::vector<XmlElement*> m_stack;
};

}  // namespace

const std::string* XmlElement::attribute(std::string_view attributeName) const {
  for (const auto& a : attributes)
    if (a.name == attributeName) return &a.value;
  return nullptr;
}

const XmlElement* XmlElement::firstChild(std::string_view childName) const {
  for (const auto& c : children)
    if (c.name == childName) return &c;
  return nullptr;
}

std::vector<const XmlElement*> XmlElement::childrenNamed(std::string_view childName) const {
  std::vector<const XmlElement*> out;
  for (const auto& c : children)
    if (c.name == childName) out.push_back(&c);
  return out;
}

std::string XmlSource::lineOf(std::size_t offset) const {
  offset = std::min(offset, m_text.size());
  return "line " +
         std::to_string(std::count(m_text.begin(), m_text.begin() + std::ptrdiff_t(offset), '\n') + 1);
}

void XmlSource::fail(std::size_t offset, const std::string& problem) const {
  throw InputError(m_file.string() + ": " + lineOf(offset) + ": " + problem);
}

void XmlSource::fail(const std::string& problem) const { throw InputError(m_file.string() + ": " + problem); }

XmlDocument parseXml(const XmlSource& source) { return XmlParser(source).parse(); }

std::string describeElement(const XmlElement& e) {
  const std::string* n = e.attribute("Name");
  return "<" + e.name + (n ? " Name=\"" + *n + "\"" : std::string()) + ">";
}

}  // namespace voxsurf::detail
