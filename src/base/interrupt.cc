#include "src/base/interrupt.h"

#include <atomic>
#include <csignal>

namespace safetrack {
namespace {

// Lock-free, so touching it from a signal handler is safe.
std::atomic<bool> interrupt_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void HandleInterrupt(int signal_number) {
  interrupt_requested.store(true, std::memory_order_relaxed);
  // The next signal of this kind gets the default action: termination.
  std::signal(signal_number, SIG_DFL);
}

}  // namespace

void InstallInterruptHandlers() {
  std::signal(SIGINT, HandleInterrupt);
  std::signal(SIGTERM, HandleInterrupt);
}

ScopedInterruptHandler::ScopedInterruptHandler() {
  interrupt_requested.store(false, std::memory_order_relaxed);
  struct sigaction handler {};
  handler.sa_handler = HandleInterrupt;
  sigemptyset(&handler.sa_mask);
  sigaction(SIGINT, &handler, &previous_);
}

ScopedInterruptHandler::~ScopedInterruptHandler() {
  sigaction(SIGINT, &previous_, nullptr);
}

bool InterruptRequested() {
  return interrupt_requested.load(std::memory_order_relaxed);
}

void ThrowIfInterrupted() {
  if (InterruptRequested()) throw Interrupted();
}

}  // namespace safetrack
