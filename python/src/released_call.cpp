#include "released_call.hpp"

#include <pybind11/pybind11.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "geometry/stop.hpp"

namespace quatray::python {

namespace {
/// Raised while a call stopped by a signal winds down; builds poll it.
std::atomic<bool> builds_stop{false};
}  // namespace

void install_stop_flag() {
  set_stop_flag(&builds_stop);
}

void run_released(const std::function<void(const std::atomic<bool>& stop)>& work) {
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  bool signalled = false;
  {
    pybind11::gil_scoped_release released;
    std::thread worker([&] {
      try {
        work(stop);
      } catch (...) {
        failure = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_one();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!done) {
      if (finished.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; })) break;
      lock.unlock();
      {
        pybind11::gil_scoped_acquire held;
        // Runs the Python handlers of signals that arrived (main thread only; elsewhere
        // it returns 0). Non-zero: a handler raised, KeyboardInterrupt for SIGINT.
        signalled = PyErr_CheckSignals() != 0;
      }
      lock.lock();
      if (signalled) {
        stop = true;
        builds_stop = true;
        break;
      }
    }
    lock.unlock();
    worker.join();
    builds_stop = false;
  }
  if (signalled) throw pybind11::error_already_set();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace quatray::python
