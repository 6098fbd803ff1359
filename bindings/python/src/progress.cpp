#include "progress.hpp"

#include <optional>
#include <string>

namespace py = pybind11;

namespace rigforge::python {

struct PythonProgress::State {
  py::object callable;
  std::optional<py::error_already_set> raised;
};

PythonProgress::PythonProgress(py::object callable) : state_(std::make_shared<State>()) {
  if (!callable.is_none()) state_->callable = std::move(callable);
}

PythonProgress::~PythonProgress() = default;

ProgressCallback PythonProgress::callback() const {
  if (!state_->callable) return {};
  return [state = state_](float fraction, std::string_view stage) {
    py::gil_scoped_acquire gil;
    if (state->raised) return false;
    try {
      py::object answer = state->callable(fraction, std::string(stage));
      return answer.is_none() || answer.cast<bool>();
    } catch (py::error_already_set& error) {
      state->raised.emplace(std::move(error));
    } catch (const py::cast_error&) {
      PyErr_SetString(PyExc_TypeError, "progress callback: expected True, False or None as its return value");
      state->raised.emplace();
    }
    return false;
  };
}

void PythonProgress::rethrowIfRaised() {
  if (!state_->raised) return;
  py::error_already_set raised = std::move(*state_->raised);
  state_->raised.reset();
  throw raised;
}

}  // namespace rigforge::python
