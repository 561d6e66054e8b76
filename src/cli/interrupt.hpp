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

}  // namespace quatray
