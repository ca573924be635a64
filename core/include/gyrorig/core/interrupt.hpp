#pragma once
// Ctrl-C and SIGTERM as a request, not a kill: the handler only raises a flag, and long work
// polls it at its progress points and unwinds with Interrupted, so output folders are removed
// unpublished by their destructors instead of being left half written. A second signal ends
// the process at once (the default action): a staging folder may then be left, hidden, for
// the next run into that folder to remove.
#include <stdexcept>

namespace gyrorig::core {

class Interrupted : public std::runtime_error {
 public:
  Interrupted();
};

// Installs the handlers for SIGINT and SIGTERM (idempotent).
void install_interrupt_handlers();

// Whether a signal arrived since the start (or the last clear_interrupt).
bool interrupt_requested();

// Throws Interrupted if a signal arrived.
void throw_if_interrupted();

// For tests and embedding (Python maps KeyboardInterrupt onto it): raise or clear the flag.
void request_interrupt();
void clear_interrupt();

// The signal that raised the flag (SIGINT or SIGTERM), 0 for request_interrupt or none.
int interrupt_signal();

}  // namespace gyrorig::core
