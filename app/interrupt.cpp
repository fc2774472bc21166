#include "app/interrupt.hpp"

#include <signal.h>

#include <atomic>

namespace divesim::app {
namespace {

// Lock-free, so writing it is async-signal-safe.
std::atomic<int> received{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void record_signal(int number) {
  received.store(number, std::memory_order_relaxed);
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = record_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = static_cast<int>(
      SA_RESETHAND);  // the second signal takes the default action: a way out if writing hangs
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int interrupt_signal() {
  return received.load(std::memory_order_relaxed);
}

std::string interrupt_name(int number) {
  switch (number) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "signal " + std::to_string(number);
  }
}

}  // namespace divesim::app
