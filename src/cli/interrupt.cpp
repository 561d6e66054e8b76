#include "cli/interrupt.hpp"

#include <unistd.h>

#include <csignal>

#include "geometry/stop.hpp"

namespace quatray {

namespace {
std::atomic<bool> raised{false};
std::atomic<int> at_once_scopes{0};
volatile std::sig_atomic_t which = 0;

const char kStopMessage[] =
    "quatray: interrupted; finished frames are kept, nothing partial was written\n";

/// A second signal ends the process at once: the first one's clean stop waits for the
/// tile in hand, and a user (or a scheduler's KillWait) pressing again means now.
extern "C" void on_signal(int signal) {
  if (raised.load()) {
    static const char message[] = "quatray: interrupted again: stopping at once\n";
    (void)!write(STDERR_FILENO, message, sizeof message - 1);
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  if (at_once_scopes.load() > 0) {
    // Ended by the signal itself, as a second one is: no exit handlers (nor the
    // sanitizers' leak check, which _exit would run) in the middle of a build.
    (void)!write(STDERR_FILENO, kStopMessage, sizeof kStopMessage - 1);
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  which = signal;
  raised.store(true);
}
}  // namespace

StopAtOnce::StopAtOnce() {
  if (interrupt_flag().load()) throw Interrupted();
  ++at_once_scopes;
}

StopAtOnce::~StopAtOnce() {
  --at_once_scopes;
}

const char* stop_message() {
  return kStopMessage;
}

const std::atomic<bool>& interrupt_flag() {
  static const bool installed = [] {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    set_stop_flag(&raised);  // tessellation and BVH builds poll it too
    return true;
  }();
  (void)installed;
  return raised;
}

int interrupt_signal() {
  return which;
}

}  // namespace quatray
