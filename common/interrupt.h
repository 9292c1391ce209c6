#pragma once
// SIGINT and SIGTERM end a command cleanly: the handler only records the signal; long loops
// (the closed loop's steps, the suite's process pool) call ThrowIfInterrupted() or poll
// InterruptSignal(), and the exception unwinds through the destructors that remove temporary
// directories and stop child processes. `main` turns it into exit status 128 + signal
// (130 for SIGINT, 143 for SIGTERM).
//
// SIGABRT (a failed assertion inside libsumo, seen on OpenStreetMap nets) cannot unwind: its
// handler removes the paths registered with RemoveOnAbort, says so on stderr and lets the
// process die of the signal as before. Best effort: removing a directory tree is not
// async-signal-safe, which matters only when the abort comes from a corrupted heap.

#include <stdexcept>
#include <string>

namespace clearance {

class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }
  int exit_status() const { return 128 + signal_; }

 private:
  int signal_;
};

/// Installs the SIGINT/SIGTERM handlers (idempotent).
void InstallInterruptHandlers();
/// The first SIGINT/SIGTERM received since start, 0 if none.
int InterruptSignal();
/// Throws Interrupted when a signal was received.
void ThrowIfInterrupted();

/// Removes `path` (recursively) should the process abort; installs the SIGABRT handler.
/// Main thread only, like everything that registers or forgets a path.
void RemoveOnAbort(const std::string& path);
/// Forgets `path` (it was renamed into place, or removed already).
void ForgetOnAbort(const std::string& path);
/// Installs the SIGABRT handler again (after a library that sets its own, as SUMO does for SIGINT).
void InstallAbortHandler();

}  // namespace clearance
