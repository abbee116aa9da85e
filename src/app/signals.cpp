#include "app/signals.h"

#include <signal.h>
#include <unistd.h>

namespace flypath::app {

namespace {

std::atomic<bool> gStop{false};
std::atomic<int> gSignal{0};
struct sigaction gOldInt, gOldTerm, gOldXfsz;

// Async-signal-safe: atomics and _exit only.
void onStopSignal(int signal) {
  int none = 0;
  if (!gSignal.compare_exchange_strong(none, signal)) _exit(128 + gSignal.load());
  gStop.store(true);
}

}  // namespace

StopSignals::StopSignals() {
  gStop.store(false);
  gSignal.store(0);
  struct sigaction action {};
  action.sa_handler = &onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &gOldInt);
  sigaction(SIGTERM, &action, &gOldTerm);
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGXFSZ, &ignore, &gOldXfsz);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &gOldInt, nullptr);
  sigaction(SIGTERM, &gOldTerm, nullptr);
  sigaction(SIGXFSZ, &gOldXfsz, nullptr);
}

const std::atomic<bool>& StopSignals::stopRequested() {
  return gStop;
}

int StopSignals::signal() {
  return gSignal.load();
}

std::string signalName(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
  }
  return "signal " + std::to_string(signal);
}

}  // namespace flypath::app
