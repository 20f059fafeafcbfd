#include "volumeio/VtrDataArray.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <type_traits>

#include "volumeio/VtkBinary.h"
#include "volumeio/VtkText.h"
#include "volumeio/VtrBase64.h"

namespace voxsurf::detail {
namespace {

// Deflate cannot expand data more than about 1032:1; a header that claims more is corrupt
// (the check also keeps a lying header from triggering a huge allocation).

/// The array being decoded, for messages.
class ArrayContext {
 public:
  ArrayContext(const XmlSource& src, const VtrArrayRequest& request) : m_src(src), m_req(request) {}
  [[noreturn]] void fail(const std::string& problem) const {
    m_src.fail(m_req.element->offset, m_req.what + ": " + problem);
  }
  const VtrArrayRequest& request() const { return m_req; }

 private:
  const XmlSource& m_src;
  const VtrArrayRequest& m_req;
};

std::string bytesText(std::uint64_t n) { return std::to_string(n) + (n == 1 ? " byte" : " bytes"); }

// --- Byte sources ---------------------------------------------------------------------------

/// Raw appended bytes; reads are views into the file.
class RawReader {
 public:
  explicit RawReader(std::string_view data) : m_data(data) {}
  std::size_t available() const { return m_data.size() - m_pos; }
  std::string_view read(std::size_t n) {
    n = std::min(n, available());
    const std::string_view v = m_data.substr(m_pos, n);
    m_pos += n;
    return v;
  }
  bool atEnd() { return true; }  // appended arrays are followed by other arrays: not checkable

 private:
  std::string_view m_data;
  std::size_t m_pos = 0;
};

std::uint64_t headerWord(const char* p, std::size_t size, bool bigEndian) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const auto byte = static_cast<unsigned char>(p[bigEndian ? i : size - 1 - i]);
    v = v << 8 | byte;
  }
  return v;
}

// --- Binary payloads -----------------------------------------------------------------------

template <class T>
class BinaryDecoder {
 public:
  BinaryDecoder(const ArrayContext& ctx, const VtrEncodingInfo& enc, VtkType type, const char* where)
      : m_ctx(ctx), m_enc(enc), m_type(type), m_where(where) {}

  template <class Source>
  std::vector<T> decode(Source& in, bool checkEnd) {
    const VtrArrayRequest& req = m_ctx.request();
    std::size_t expected = 0;
    if (__builtin_mul_overflow(req.count, vtkBinarySize(m_type), &expected))
      m_ctx.fail("the value count " + std::to_string(req.count) + " is too large");
    std::vector<T> out =
        m_enc.compressor != VtrCompressor::None ? inflate(in, expected) : plain(in, expected);
    if (checkEnd && !in.atEnd()) {
      m_ctx.fail("more data follows the " + bytesText(expected) +
                 " its header gives; the header is wrong (a lying header); re-export the file");
    }
    return out;
  }

 private:
  template <class Source>
  std::vector<std::uint64_t> words(Source& in, std::size_t n, const char* what) {
    const std::size_t size = m_enc.header64 ? 8 : 4;
    if (n > in.available() / size) truncated("the data ends inside " + std::string(what));
    const std::string_view b = in.read(n * size);
    if (b.size() < n * size) truncated("the data ends inside " + std::string(what));
    std::vector<std::uint64_t> w(n);
    for (std::size_t i = 0; i < n; ++i) w[i] = headerWord(b.data() + i * size, size, m_enc.bigEndian);
    return w;
  }

  template <class Source>
  std::vector<T> plain(Source& in, std::size_t expected) {
    const std::uint64_t bytes = words(in, 1, "its header")[0];
    if (bytes != expected) countMismatch("its header gives " + bytesText(bytes), bytes, expected);
    const std::string_view data = in.read(expected);
    if (data.size() < expected) {
      truncated("its header gives " + bytesText(expected) + " but only " + bytesText(data.size()) +
                " follow before the end of " + m_where);
    }
    std::vector<T> out(m_ctx.request().count);
    convertValues(m_type, data.data(), out.size(), swap(), out.data());
    return out;
  }

  template <class Source>
  std::vector<T> inflate(Source& in, std::size_t expected) {
    const std::vector<std::uint64_t> h = words(in, 3, "its compression header");
    const std::uint64_t blocks = h[0], blockSize = h[1], last = h[2];
    const std::string layout = std::to_string(blocks) + " block(s) of " + bytesText(blockSize) +
                               ", the last of " + bytesText(last == 0 ? blockSize : last);
    if (blocks > 0 && blockSize == 0)
      m_ctx.fail("its compression header gives a block size of 0; the header is corrupt; re-export the file");
    if (last > blockSize) {
      m_ctx.fail("its compression header gives a last block of " + bytesText(last) +
                 ", larger than the block size " + bytesText(blockSize) +
                 "; the header is corrupt; re-export the file");
    }
    std::uint64_t total = 0;
    if (blocks > 0 && (__builtin_mul_overflow(blocks - 1, blockSize, &total) ||
                       __builtin_add_overflow(total, last == 0 ? blockSize : last, &total)))
      m_ctx.fail("its compression header describes more data than fits in memory (" + layout +
                 "); the header is corrupt");
    if (total != expected)
      countMismatch("its compression header describes " + bytesText(total) + " (" + layout + ")", total,
                    expected);
    const std::vector<std::uint64_t> sizes = words(in, std::size_t(blocks), "its compression header");
    std::uint64_t compressed = 0;
    for (const std::uint64_t s : sizes)
      if (__builtin_add_overflow(compressed, s, &compressed)) compressed = UINT64_MAX;
    const std::string codec = vtrCodecName(m_enc.compressor);
    const std::uint64_t ratio = vtrMaxRatio(m_enc.compressor);
    if (ratio > 0 && compressed < UINT64_MAX / ratio && compressed * ratio < expected) {
      m_ctx.fail("its compression header gives " + bytesText(compressed) + " of " + codec + " data for " +
                 bytesText(expected) + ", more than " + codec +
                 " can ever inflate to; the header is corrupt (a lying header); re-export the file");
    }
    std::vector<T> out(m_ctx.request().count);
    const bool direct = !swap() && sizeof(T) == vtkBinarySize(m_type) &&
                        (m_type == (std::is_same_v<T, float> ? VtkType::Float : VtkType::Double));
    std::string scratch(direct ? 0 : expected, '\0');
    auto* dst = reinterpret_cast<unsigned char*>(direct ? static_cast<void*>(out.data()) : scratch.data());
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      const std::string block = codec + " block " + std::to_string(i + 1) + " of " + std::to_string(blocks);
      const std::uint64_t want = i + 1 == sizes.size() && last != 0 ? last : blockSize;
      const std::string_view z = in.read(std::size_t(sizes[i]));
      if (z.size() < sizes[i]) {
        truncated(block + " has " + bytesText(sizes[i]) + " by the header but only " + bytesText(z.size()) +
                  " follow before the end of " + m_where);
      }
      const BlockResult r = decompressVtrBlock(m_enc.compressor, z, dst + i * blockSize, std::size_t(want));
      if (r.status == BlockResult::Status::TooLarge) {
        m_ctx.fail(block + " inflates to more than the " + bytesText(want) +
                   " the compression header gives (a lying header); re-export the file");
      }
      if (r.status == BlockResult::Status::Corrupt) {
        m_ctx.fail("decompression failed: " + block + " is not valid " + codec + " data (" + r.detail +
                   "); the file is damaged; re-export it");
      }
      const std::uint64_t got = r.bytes;
      if (got != want) {
        m_ctx.fail(block + " inflates to " + bytesText(got) + ", but the compression header gives " +
                   bytesText(want) + " (a lying header); re-export the file");
      }
    }
    if (!direct) convertValues(m_type, scratch.data(), out.size(), swap(), out.data());
    return out;
  }

  bool swap() const { return m_enc.bigEndian != (std::endian::native == std::endian::big); }

  [[noreturn]] void countMismatch(const std::string& claim, std::uint64_t bytes,
                                  std::uint64_t expected) const {
    const std::size_t size = vtkBinarySize(m_type);
    const std::string type = vtrTypeName(m_type);
    if (bytes % size != 0) {
      m_ctx.fail(claim + ", which is not a whole number of " + std::to_string(size) + "-byte " + type +
                 " values; the header is corrupt (a lying header); re-export the file");
    }
    m_ctx.fail(claim + " = " + std::to_string(bytes / size) + " " + type + " values, but " +
               m_ctx.request().countWhy + " (" + bytesText(expected) +
               "); the data count does not match the grid (a lying header or a "
               "wrong Extent); re-export the file");
  }

  [[noreturn]] void truncated(const std::string& detail) const {
    m_ctx.fail("truncated data: " + detail +
               "; the file is cut short or was not completely written; re-export it");
  }

  const ArrayContext& m_ctx;
  const VtrEncodingInfo& m_enc;
  VtkType m_type;
  const char* m_where;
};

template <class T>
std::vector<T> decodeBase64(std::string_view text, const ArrayContext& ctx, const VtrEncodingInfo& enc,
                            VtkType type, const char* where, bool checkEnd) {
  Base64Reader in(text);
  try {
    return BinaryDecoder<T>(ctx, enc, type, where).decode(in, checkEnd);
  } catch (const Base64Error& e) {
    ctx.fail("bad base64: " + std::string(e.what()) + " at character " + std::to_string(e.position()) +
             " of " + where +
             "; the data is corrupt (was the file edited or transferred as text?); re-export it");
  }
}

// --- ASCII -----------------------------------------------------------------------------------

template <class T>
std::vector<T> decodeAscii(const ArrayContext& ctx, VtkType type) {
  const VtrArrayRequest& req = ctx.request();
  std::size_t textSize = 0;
  for (const auto seg : req.element->text) textSize += seg.size();
  std::vector<T> out;
  out.reserve(std::min(req.count, textSize / 2 + 1));
  for (const std::string_view seg : req.element->text) {
    std::size_t i = 0;
    for (std::string_view tok = nextToken(seg, i); !tok.empty(); tok = nextToken(seg, i)) {
      if (out.size() == req.count) {
        ctx.fail("more values than the " + std::to_string(req.count) + " that " + req.countWhy + " (" +
                 quoteForMessage(tok) +
                 " follows them); the data count does not match the grid; re-export the file");
      }
      const bool ok = parseNumberAs(type == VtkType::Float, tok, out.emplace_back());
      if (!ok) {
        ctx.fail("value " + std::to_string(out.size()) + " is " + quoteForMessage(tok) +
                 ", which is not a number; the file is damaged; re-export it");
      }
    }
  }
  if (out.size() < req.count) {
    ctx.fail("truncated data: expected " + std::to_string(req.count) + " values (" + req.countWhy +
             "), found " + std::to_string(out.size()) +
             "; the file is cut short or the Extent is wrong; re-export it");
  }
  return out;
}

}  // namespace

template <class T>
std::vector<T> VtrArrayDecoder::read(const VtrArrayRequest& request) const {
  const ArrayContext ctx(m_src, request);
  const XmlElement& e = *request.element;
  const std::string* typeName = e.attribute("type");
  if (!typeName)
    ctx.fail("has no type attribute; expected type=\"Float32\" (or another of " +
             std::string(vtrTypeNames()) + ")");
  VtkType type;
  if (!parseVtrType(*typeName, type))
    ctx.fail("unsupported data type " + quoteForMessage(*typeName) + "; use one of " +
             std::string(vtrTypeNames()));
  const std::string* format = e.attribute("format");
  if (!format) ctx.fail("has no format attribute; expected format=\"ascii\", \"binary\" or \"appended\"");
  if (*format == "ascii") return decodeAscii<T>(ctx, type);
  if (*format == "binary") {
    std::string joined;  // only when child elements split the text
    for (const auto seg : e.text) joined.append(seg).push_back('\n');
    const std::string_view text = e.text.size() == 1 ? e.text[0] : std::string_view(joined);
    return decodeBase64<T>(text, ctx, m_enc, type, "the inline base64 data", true);
  }
  if (*format != "appended")
    ctx.fail("unsupported format " + quoteForMessage(*format) +
             "; expected \"ascii\", \"binary\" or \"appended\"");
  if (!m_enc.hasAppended) {
    ctx.fail(
        "format=\"appended\", but the file has no <AppendedData> block; the file is cut short or "
        "incomplete; re-export it");
  }
  const std::string* offsetText = e.attribute("offset");
  long long offset = -1;
  if (!offsetText || !parseInteger(*offsetText, offset) || offset < 0)
    ctx.fail("format=\"appended\" needs offset=\"N\" (a non-negative integer), found " +
             (offsetText ? quoteForMessage(*offsetText) : std::string("none")));
  if (std::uint64_t(offset) > m_enc.appended.size()) {
    ctx.fail("truncated data: its offset " + std::to_string(offset) +
             " is past the end of the appended data (" + bytesText(m_enc.appended.size()) +
             "); the file is cut short; re-export it");
  }
  const std::string_view data = m_enc.appended.substr(std::size_t(offset));
  if (m_enc.appendedBase64) {
    return decodeBase64<T>(data, ctx, m_enc, type, "the appended base64 data", false);
  }
  RawReader in(data);
  return BinaryDecoder<T>(ctx, m_enc, type, "the appended data").decode(in, false);
}

std::vector<float> VtrArrayDecoder::readFloats(const VtrArrayRequest& request) const {
  return read<float>(request);
}
std::vector<double> VtrArrayDecoder::readDoubles(const VtrArrayRequest& request) const {
  return read<double>(request);
}

}  // namespace voxsurf::detail
