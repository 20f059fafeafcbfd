#include "pipeline/FrameRange.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "base/Error.h"

namespace voxsurf {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

/// Reads an optionally negative decimal integer at the front of `s` (after whitespace) and drops
/// it from `s`. Returns false if there is none or it does not fit an int (`overflow` set).
bool readInt(std::string_view& s, int& value, bool& overflow) {
  s = trim(s);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec == std::errc::result_out_of_range) overflow = true;
  if (ec != std::errc()) return false;
  s.remove_prefix(std::size_t(end - s.data()));
  return true;
}

bool readChar(std::string_view& s, char c) {
  s = trim(s);
  if (s.empty() || s.front() != c) return false;
  s.remove_prefix(1);
  return true;
}

struct Item {
  int first = 0, last = 0, step = 1;
};

[[noreturn]] void badItem(std::string_view what, std::string_view item, std::string_view spec) {
  std::string msg = std::string(what) + ": '" + std::string(item) + "' is not a frame range";
  if (trim(spec) != item) msg += " (in '" + std::string(spec) + "')";
  throw InputError(msg + "; use e.g. 1-240x2 or 1,5,10-20");
}

Item parseItem(std::string_view item, std::string_view what, std::string_view spec) {
  Item r;
  std::string_view s = item;
  bool overflow = false;
  auto fail = [&]() {
    if (overflow)
      throw InputError(std::string(what) + ": a frame number in '" + std::string(item) +
                       "' is out of range (frames are 32-bit integers)");
    badItem(what, item, spec);
  };
  if (!readInt(s, r.first, overflow)) fail();
  r.last = r.first;
  if (trim(s).empty()) return r;
  if (!readChar(s, '-') || !readInt(s, r.last, overflow)) fail();
  if (readChar(s, 'x') && !readInt(s, r.step, overflow)) fail();
  if (!trim(s).empty()) fail();
  if (r.last < r.first)
    throw InputError(std::string(what) + ": '" + std::string(item) +
                     "' counts down; write the smaller frame first (" + std::to_string(r.last) + "-" +
                     std::to_string(r.first) + ")");
  if (r.step < 1)
    throw InputError(std::string(what) + ": '" + std::string(item) + "': the step after 'x' must be >= 1");
  return r;
}

}  // namespace

std::vector<int> parseFrameRange(std::string_view spec, std::string_view what) {
  if (trim(spec).empty())
    throw InputError(std::string(what) + ": no frames given; use e.g. 1-240x2 or 1,5,10-20");
  std::vector<Item> items;
  std::uint64_t total = 0;
  std::string_view rest = spec;
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = trim(rest.substr(0, comma));
    if (item.empty())
      throw InputError(std::string(what) + ": empty item in '" + std::string(spec) +
                       "' (two commas, or a comma at an end)");
    items.push_back(parseItem(item, what, spec));
    const Item& it = items.back();
    total += std::uint64_t((std::int64_t(it.last) - it.first) / it.step) + 1;
    if (total > kMaxFrameCount)
      throw InputError(std::string(what) + ": '" + std::string(spec) + "' has more than " +
                       std::to_string(kMaxFrameCount) + " frames");
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  std::vector<int> frames;
  frames.reserve(std::size_t(total));
  for (const Item& it : items)
    for (std::int64_t f = it.first; f <= it.last; f += it.step) frames.push_back(int(f));
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

std::vector<int> chunk(const std::vector<int>& frames, int index, int count) {
  if (count < 1) throw InputError("--chunk: the chunk count must be >= 1, got " + std::to_string(count));
  if (index < 1 || index > count) {
    std::string msg =
        "--chunk: chunk index " + std::to_string(index) + " is not in 1.." + std::to_string(count);
    if (index == 0)
      msg += " (chunk indices are 1-based; for a SLURM array use --array=1-" + std::to_string(count) + ")";
    throw InputError(msg);
  }
  // Chunk k (0-based) is [k*n/N, (k+1)*n/N) rounded up: the first n % N chunks get one more frame.
  const std::int64_t n = std::int64_t(frames.size()), k = index - 1, N = count;
  const std::int64_t base = n / N, extra = n % N;
  const std::int64_t begin = k * base + std::min(k, extra);
  const std::int64_t size = base + (k < extra ? 1 : 0);
  return std::vector<int>(frames.begin() + begin, frames.begin() + begin + size);
}

ChunkSpec parseChunk(std::string_view spec, std::string_view what) {
  std::string_view s = spec;
  ChunkSpec c;
  bool overflow = false;
  if (!readInt(s, c.index, overflow) || !readChar(s, '/') || !readInt(s, c.count, overflow) ||
      !trim(s).empty())
    throw InputError(std::string(what) + ": '" + std::string(spec) +
                     "' is not a chunk; use I/N, e.g. 3/8 for the third of eight chunks");
  if (c.count < 1 || c.index < 1 || c.index > c.count)
    throw InputError(std::string(what) + ": '" + std::string(spec) + "': need 1 <= I <= N in I/N");
  return c;
}

int chunkIndexFromEnv(const char* var) {
  const char* value = std::getenv(var);
  const std::string name = var;
  if (value == nullptr || trim(value).empty())
    throw InputError("--chunk: environment variable " + name + " is not set (is this an array job?)");
  std::string_view s = value;
  int index = 0;
  bool overflow = false;
  if (!readInt(s, index, overflow) || !trim(s).empty())
    throw InputError("--chunk: environment variable " + name + "='" + value + "' is not an integer");
  return index;
}

}  // namespace voxsurf
