#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <utility>

#include "rigforge/core/progress.hpp"

namespace rigforge::python {

// The bridge between a Python progress callable, `progress(fraction: float, stage: str) -> bool | None`, and
// the library's ProgressCallback, for calls that run without the GIL: the callback takes the GIL for each
// report, a return of False cancels the call (which then raises rigforge.CancelledError), and an exception
// the callable raises cancels it too and is raised again in place of that error. None for the callable gives
// an empty callback (no reports, no GIL taken). Keep the PythonProgress alive for as long as the call runs.
class PythonProgress {
 public:
  explicit PythonProgress(pybind11::object callable);
  ~PythonProgress();
  PythonProgress(const PythonProgress&) = delete;
  PythonProgress& operator=(const PythonProgress&) = delete;

  ProgressCallback callback() const;
  // Raises again what the callable raised, if it did. Needs the GIL.
  void rethrowIfRaised();

 private:
  struct State;
  std::shared_ptr<State> state_;
};

// Runs `work` with the GIL released (Python threads run meanwhile) and returns its value.
template <typename Work>
auto withoutGil(Work&& work) {
  pybind11::gil_scoped_release release;
  return std::forward<Work>(work)();
}

}  // namespace rigforge::python
