#include "meshio/OpenMeshLog.h"

#include <OpenMesh/Core/System/omstream.hh>
#include <iostream>
#include <mutex>
#include <streambuf>

namespace voxsurf::detail {
namespace {

std::mutex& readLock() {
  static std::mutex m;
  return m;
}

/// Collects whole lines; keeps distinct ones with repeat counts, bounded in memory.
class LineCollector final : public std::streambuf {
 public:
  std::vector<LoggedLine> lines;
  std::size_t dropped = 0;

  void flushPartial() {
    if (!m_current.empty()) finishLine();
  }

 protected:
  int_type overflow(int_type c) override {
    if (c != traits_type::eof()) put(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    for (std::streamsize i = 0; i < n; ++i) put(s[i]);
    return n;
  }

 private:
  void put(char c) {
    if (c == '\n') {
      finishLine();
    } else if (m_current.size() < 200) {
      m_current += c;
    }
  }
  void finishLine() {
    while (!m_current.empty() && (m_current.back() == '\r' || m_current.back() == ' ')) m_current.pop_back();
    if (!m_current.empty()) {
      bool found = false;
      for (LoggedLine& l : lines) {
        if (l.text == m_current) {
          ++l.repeats;
          found = true;
          break;
        }
      }
      if (!found && lines.size() < 20) {
        lines.push_back({m_current, 1});
      } else if (!found) {
        ++dropped;
      }
    }
    m_current.clear();
  }
  std::string m_current;
};

}  // namespace

struct OpenMeshLogCapture::State {
  std::unique_lock<std::mutex> lock{readLock()};
  LineCollector collector;
  std::streambuf* cerrBuf = nullptr;
  std::streambuf* clogBuf = nullptr;
  std::streambuf* coutBuf = nullptr;
  bool errEnabled = true, logEnabled = true, outEnabled = true;
};

OpenMeshLogCapture::OpenMeshLogCapture() : m_state(std::make_unique<State>()) {
  State& s = *m_state;
  s.errEnabled = omerr().is_enabled();
  s.logEnabled = omlog().is_enabled();
  s.outEnabled = omout().is_enabled();
  std::cout.flush();
  std::cerr.flush();
  s.cerrBuf = std::cerr.rdbuf(&s.collector);
  s.clogBuf = std::clog.rdbuf(&s.collector);
  s.coutBuf = std::cout.rdbuf(&s.collector);
}

OpenMeshLogCapture::~OpenMeshLogCapture() {
  State& s = *m_state;
  omerr().flush();
  omlog().flush();
  omout().flush();
  std::cerr.rdbuf(s.cerrBuf);
  std::clog.rdbuf(s.clogBuf);
  std::cout.rdbuf(s.coutBuf);
  // A reader may have disabled a stream and been interrupted before enabling it again.
  s.errEnabled ? omerr().enable() : omerr().disable();
  s.logEnabled ? omlog().enable() : omlog().disable();
  s.outEnabled ? omout().enable() : omout().disable();
}

const std::vector<LoggedLine>& OpenMeshLogCapture::lines() const {
  m_state->collector.flushPartial();
  return m_state->collector.lines;
}

std::size_t OpenMeshLogCapture::droppedLines() const { return m_state->collector.dropped; }

std::string describe(const std::vector<LoggedLine>& lines, std::size_t max) {
  std::string out;
  for (std::size_t i = 0; i < lines.size() && i < max; ++i) {
    out += (i == 0 ? "OpenMesh said: '" : "; '") + lines[i].text + "'";
    if (lines[i].repeats > 1) out += " (x" + std::to_string(lines[i].repeats) + ")";
  }
  if (lines.size() > max) out += "; and " + std::to_string(lines.size() - max) + " more";
  return out;
}

}  // namespace voxsurf::detail
