#pragma once

// SIGINT and SIGTERM during a long command: the first one asks the work to stop cleanly (the
// frame being rendered is abandoned, frames already finished are written out whole), and the
// command ends with the shell's status for that signal, 128 + signal (130 for SIGINT, 143 for
// SIGTERM). A second one ends the process at once, still with that status; any temporary file
// it leaves is never under a frame name and the next --resume removes it.

#include <atomic>
#include <stdexcept>
#include <string>

namespace flypath::app {

// While alive, SIGINT and SIGTERM set stopRequested() instead of killing the process, and
// SIGXFSZ is ignored so that a write past `ulimit -f` fails with EFBIG (reported as a full
// disk) rather than killing the process. The previous handlers come back on destruction.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The flag the renderer polls between tiles (RenderOptions::cancel).
  static const std::atomic<bool>& stopRequested();
  // The signal that asked to stop (SIGINT or SIGTERM), 0 if none.
  static int signal();
};

// Thrown by a command that stopped for a signal; main exits with exitStatus().
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& summary)
      : std::runtime_error(summary), signal_(signal) {}
  int signal() const { return signal_; }
  int exitStatus() const { return 128 + signal_; }

 private:
  int signal_;
};

// "SIGINT", "SIGTERM".
std::string signalName(int signal);

}  // namespace flypath::app
