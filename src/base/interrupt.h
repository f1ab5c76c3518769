// Ctrl-C for long jobs. The command line installs a handler for SIGINT and
// SIGTERM that only sets a flag; simulations, GPI solves, sweeps and
// animations look at it at safe points (a step, an iteration, a frame) and
// throw Interrupted, so they stop within a second, temporary files are
// removed on the way out, and main() exits with 130. A second Ctrl-C
// kills the process at once, as the shell's default would.
#ifndef SAFETRACK_SRC_BASE_INTERRUPT_H_
#define SAFETRACK_SRC_BASE_INTERRUPT_H_

#include <csignal>
#include <stdexcept>

namespace safetrack {

class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

// Installs the handlers (once, from main).
void InstallInterruptHandlers();
// Whether an interrupt was asked for.
bool InterruptRequested();
// Throws Interrupted if one was asked for.
void ThrowIfInterrupted();

// Ctrl-C for the length of one call made by a host that has its own SIGINT
// handler (the Python module, whose interpreter cannot see a signal while
// C++ runs): clears any earlier request, installs the flag-setting handler
// for SIGINT and puts the host's handler back when it goes. Construct it on
// the thread the host handles signals on.
class ScopedInterruptHandler {
 public:
  ScopedInterruptHandler();
  ~ScopedInterruptHandler();
  ScopedInterruptHandler(const ScopedInterruptHandler&) = delete;
  ScopedInterruptHandler& operator=(const ScopedInterruptHandler&) = delete;

 private:
  struct sigaction previous_;
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_BASE_INTERRUPT_H_
