#pragma once
// Ctrl-C and SIGTERM stop a run between steps instead of killing it mid-write: the handler
// only records the signal; the run loop polls stop_signal() after each step, writes a
// checkpoint and returns.
namespace sphcast {

// Installs the handler for SIGINT and SIGTERM (idempotent).
void install_stop_handlers();

// The signal that asked the run to stop, 0 if none.
int stop_signal();

// Forgets a recorded signal (tests that run several cases in one process).
void clear_stop_signal();

}  // namespace sphcast
