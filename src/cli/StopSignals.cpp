#include "cli/StopSignals.h"

#include <unistd.h>

#include <chrono>

namespace voxsurf::cli {

namespace {
std::atomic<bool> g_requested{false};
std::atomic<int> g_signal{0};
extern "C" void onStopSignal(int sig) {
  int none = 0;
  g_signal.compare_exchange_strong(none, sig);
  g_requested = true;
}
}  // namespace

StopSignals::StopSignals(double graceSeconds, GiveUp onGiveUp)
    : m_graceSeconds(graceSeconds), m_onGiveUp(std::move(onGiveUp)) {
  g_requested = false;
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &m_oldInt);
  sigaction(SIGTERM, &sa, &m_oldTerm);
  m_watchdog = std::thread([this] { watch(); });
}

StopSignals::~StopSignals() {
  {
    std::lock_guard lock(m_mutex);
    m_finished = true;
  }
  m_done.notify_all();
  m_watchdog.join();
  sigaction(SIGINT, &m_oldInt, nullptr);
  sigaction(SIGTERM, &m_oldTerm, nullptr);
}

// A signal handler can only set a flag, so a thread watches it: polling every 20 ms costs
// nothing measurable and bounds the reaction time.
void StopSignals::watch() {
  using namespace std::chrono;
  std::unique_lock lock(m_mutex);
  while (!m_done.wait_for(lock, milliseconds(20), [&] { return m_finished || g_requested.load(); })) {
  }
  if (m_finished) return;
  const auto grace = duration<double>(m_graceSeconds);
  if (m_done.wait_for(lock, grace, [&] { return m_finished; })) return;
  const int code = exitCode() != 0 ? exitCode() : 130;
  if (m_onGiveUp) m_onGiveUp(code);
  ::_exit(code);
}

StopSignals::GiveUp StopSignals::setOnGiveUp(GiveUp onGiveUp) {
  std::lock_guard lock(m_mutex);
  std::swap(m_onGiveUp, onGiveUp);
  return onGiveUp;
}

const std::atomic<bool>& StopSignals::requested() const { return g_requested; }

int StopSignals::exitCode() const {
  const int sig = g_signal.load();
  return sig ? 128 + sig : 0;
}

}  // namespace voxsurf::cli
