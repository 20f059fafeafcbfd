#include "cli/StopSignals.h"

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

StopSignals::StopSignals() {
  g_requested = false;
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &m_oldInt);
  sigaction(SIGTERM, &sa, &m_oldTerm);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &m_oldInt, nullptr);
  sigaction(SIGTERM, &m_oldTerm, nullptr);
}

const std::atomic<bool>& StopSignals::requested() const { return g_requested; }

int StopSignals::exitCode() const {
  const int sig = g_signal.load();
  return sig ? 128 + sig : 0;
}

}  // namespace voxsurf::cli
