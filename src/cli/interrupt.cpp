#include "cli/interrupt.hpp"

#include <csignal>

namespace quatray {

namespace {
std::atomic<bool> raised{false};
volatile std::sig_atomic_t which = 0;

extern "C" void on_signal(int signal) {
  which = signal;
  raised.store(true);
}
}  // namespace

const std::atomic<bool>& interrupt_flag() {
  static const bool installed = [] {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    return true;
  }();
  (void)installed;
  return raised;
}

int interrupt_signal() {
  return which;
}

}  // namespace quatray
