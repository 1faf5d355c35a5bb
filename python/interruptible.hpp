#pragma once
// Private: a long call from Python that Ctrl-C stops.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include <pybind11/pybind11.h>

namespace sepdyn_python {

// Runs `work(interrupt)` without the GIL on a thread of its own while the calling thread watches
// for a signal. Python runs its signal handlers only in the main thread between bytecodes, so a
// call that held the main thread in C++ for the whole run or sweep ignored Ctrl-C until it
// returned. Now a KeyboardInterrupt sets `interrupt` (the engine stops within a step), waits
// for the work to stop, and propagates. `work` must not touch Python objects.
template <typename Work>
auto interruptible(Work&& work) {
  namespace py = pybind11;
  using Result = decltype(work(std::declval<const std::atomic<bool>*>()));
  std::atomic<bool> interrupt{false};
  std::optional<Result> result;
  std::exception_ptr error;
  std::mutex lock;
  std::condition_variable finished;
  bool done = false;
  bool interrupted = false;
  {
    const py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        result.emplace(work(&interrupt));
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard<std::mutex> hold(lock);
      done = true;
      finished.notify_one();
    });
    std::unique_lock<std::mutex> hold(lock);
    while (!finished.wait_for(hold, std::chrono::milliseconds(50), [&] { return done; })) {
      if (interrupted) continue;
      hold.unlock();
      {
        const py::gil_scoped_acquire gil;
        // (0 from a thread other than the main one: its signals are the main thread's)
        interrupted = PyErr_CheckSignals() != 0;
      }
      if (interrupted) interrupt = true;
      hold.lock();
    }
    hold.unlock();
    worker.join();
  }
  if (interrupted) throw py::error_already_set();  // the KeyboardInterrupt the handler raised
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

}  // namespace sepdyn_python
