#pragma once
// Stopping long work cleanly on SIGINT and SIGTERM: the handlers only raise a flag,
// the renderer checks it between tiles, and the command exits with 128 + the signal
// after finished frames are safely written and no temporary file is left. A second
// signal ends the process at once, as the default action would.

#include <atomic>

namespace quatray {

/// Installs the handlers (once) and returns the flag they raise.
const std::atomic<bool>& interrupt_flag();

/// The signal that raised the flag (0: none).
int interrupt_signal();

/// What a stopped command prints (one line, with its newline).
const char* stop_message();

/// While one lives, nothing is being written, so a signal ends the process at once
/// (with the clean stop's message and exit status) instead of waiting for the next
/// poll of the flag: loading and building run code that cannot poll (tinyobjloader's
/// parse, Embree creating a million instances, copies of large meshes), and a stop
/// must answer within a second. Throws Interrupted if the flag is already raised.

class StopAtOnce {
 public:
  StopAtOnce();
  ~StopAtOnce();
  StopAtOnce(const StopAtOnce&) = delete;
  StopAtOnce& operator=(const StopAtOnce&) = delete;
};

}  // namespace quatray
