#pragma once
// Long calls from Python (loading, rendering, exporting) run with the GIL released, and
// Ctrl-C stops them. Python runs its SIGINT handler only on the main thread and only
// when that thread asks (between bytecodes, or in PyErr_CheckSignals), never while it
// is inside C++; so the work runs on a thread of its own while the caller's thread
// waits, looking for a pending signal every 20 ms. On one, the stop flag the renderer
// checks between tiles (and the flag tessellation and BVH builds poll) is raised, the
// work ends at its next check, and the call raises KeyboardInterrupt.

#include <atomic>
#include <functional>

namespace quatray::python {

/// Makes the builds' stop flag (geometry/stop.hpp) this module's: once, at import.
void install_stop_flag();

/// Runs `work(stop)` with the GIL released; `stop` is raised on Ctrl-C (pass it to
/// RenderSettings::stop). Call with the GIL held. Rethrows what `work` threw; throws
/// pybind11::error_already_set (KeyboardInterrupt, or whatever the signal handler raised)
/// when a signal stopped it.
void run_released(const std::function<void(const std::atomic<bool>& stop)>& work);

}  // namespace quatray::python
