#include "interruptible.hpp"

#include <pybind11/pybind11.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace py = pybind11;

namespace taut::python {

void run_interruptible(std::atomic<bool>& cancel, const std::function<void()>& work) {
  std::exception_ptr error;
  bool interrupted = false;
  {
    py::gil_scoped_release no_gil;
    std::mutex mu;
    std::condition_variable cv;
    bool done = false;
    std::thread worker([&] {
      try {
        work();
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mu);
      done = true;
      cv.notify_all();
    });
    std::unique_lock<std::mutex> lock(mu);
    while (!done) {
      cv.wait_for(lock, std::chrono::milliseconds(10));
      if (done || interrupted) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire gil;  // signals are only seen on the main thread
        if (PyErr_CheckSignals() != 0) interrupted = true;  // the exception stays set
      }
      if (interrupted) cancel.store(true);
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  if (error) std::rethrow_exception(error);
}

}  // namespace taut::python
