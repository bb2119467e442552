#pragma once
// Output files are written under a temporary name and renamed into place when whole
// (docs/errors.md). A run stopped by a signal while writing one must not leave that temporary file
// behind: the writers register it here, and the handlers (installed once by the program) remove
// every registered file before the signal ends the process with its usual status.
//
// A long computation that can stop cleanly (a DEM run, which then closes its series and writes its
// summary) defers the signals instead: while a DeferSignals scope is alive the first signal is
// only recorded, the computation polls stop_signal() at a safe point, stops, writes what it must
// and calls end_by_signal(); a second signal ends the process at once as without the scope.

namespace chute {

/// Registers `path` (the temporary name, at most 4095 bytes) while it is written; returns a slot
/// to release, or -1 when every slot is taken (the file is then simply not cleaned up on a
/// signal).
int register_partial_file(const char* path);
/// The file was renamed into place or removed: no cleanup needed.
void release_partial_file(int slot);

/// Installs handlers for SIGTERM, SIGINT and SIGHUP that unlink every registered file, restore
/// the default action and re-raise the signal. Idempotent.
void remove_partial_files_on_signals();

/// While alive, SIGTERM, SIGINT and SIGHUP are recorded for stop_signal() instead of ending the
/// process (the handlers are installed if they were not); a second signal, or one arriving after
/// the last scope ended, ends the process as remove_partial_files_on_signals() describes. Scopes
/// nest; the record is the process's.
class DeferSignals {
public:
  DeferSignals();
  ~DeferSignals();
  DeferSignals(const DeferSignals&) = delete;
  DeferSignals& operator=(const DeferSignals&) = delete;
};

/// The deferred signal received, or 0 (also 0 without a DeferSignals scope). Async-signal-safe
/// to read; cheap enough to poll at every step.
int stop_signal();

/// The usual name of a signal number ("SIGTERM"), for messages.
const char* signal_name(int signal_number);

/// Removes the registered files and ends the process by `signal_number` with its default action
/// (the status a shell reports as killed by it).
[[noreturn]] void end_by_signal(int signal_number);

/// A registration for the lifetime of a scope.
class PartialFileGuard {
public:
  explicit PartialFileGuard(const char* path) : slot_(register_partial_file(path)) {}
  ~PartialFileGuard() { release_partial_file(slot_); }
  PartialFileGuard(const PartialFileGuard&) = delete;
  PartialFileGuard& operator=(const PartialFileGuard&) = delete;

private:
  int slot_;
};

} // namespace chute
