#include "gyrorig/core/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace gyrorig::core {
namespace {

// Lock-free atomics are async-signal-safe; nothing else is touched in the handler.
std::atomic<int> g_signal{0};
std::atomic<bool> g_requested{false};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free);

extern "C" void on_signal(int sig) {
  g_signal.store(sig);
  g_requested.store(true);
  // SA_RESETHAND restored the default action: a second signal ends the process.
}

}  // namespace

Interrupted::Interrupted() : std::runtime_error("interrupted") {}

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool interrupt_requested() { return g_requested.load(); }

void throw_if_interrupted() {
  if (interrupt_requested()) throw Interrupted();
}

void request_interrupt() { g_requested.store(true); }

void clear_interrupt() {
  g_requested.store(false);
  g_signal.store(0);
}

int interrupt_signal() { return g_signal.load(); }

}  // namespace gyrorig::core
