#include "errors.hpp"

#include <array>

namespace py = pybind11;

namespace rigforge::python {
namespace {

// The Python class of each ErrorCode, in the enum's order, and rigforge.Warning; set once by bindErrors.
struct ErrorClasses {
  std::array<py::object, 6> byCode;
  py::object warning;
};

ErrorClasses& errorClasses() {
  static ErrorClasses* classes =
      new ErrorClasses();  // never destroyed: Python objects outlive static teardown
  return *classes;
}

const char* codeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::kIo:
      return "io";
    case ErrorCode::kParse:
      return "parse";
    case ErrorCode::kInvalidData:
      return "invalid-data";
    case ErrorCode::kUnsupported:
      return "unsupported";
    case ErrorCode::kUsage:
      return "usage";
    case ErrorCode::kCancelled:
      return "cancelled";
  }
  return "invalid-data";
}

// Text from the library as a Python str: messages may quote a file's bytes, which need not be UTF-8, so
// invalid bytes become U+FFFD instead of a UnicodeDecodeError in place of the real error.
py::str textOf(const std::string& text) {
  return py::reinterpret_steal<py::str>(
      PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "replace"));
}

void raise(const Error& error) {
  const py::object& type = errorClasses().byCode[static_cast<size_t>(error.code)];
  py::object instance = type(textOf(error.toString()));
  instance.attr("code") = codeName(error.code);
  instance.attr("file") = textOf(error.file);
  instance.attr("location") = textOf(error.location);
  instance.attr("message") = textOf(error.message);
  PyErr_SetObject(type.ptr(), instance.ptr());
}

}  // namespace

void bindErrors(py::module_& module) {
  py::object base = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc("rigforge.Error",
                                "A RigForge call failed on its input. Attributes: code ('io', 'parse', "
                                "'invalid-data', 'unsupported', 'usage', 'cancelled'), file (the path "
                                "concerned or ''), location (a line number or JSON path, or ''), message.",
                                PyExc_RuntimeError, nullptr));
  module.attr("Error") = base;
  constexpr std::array<std::pair<const char*, const char*>, 6> kClasses = {{
      {"IoError", "A file could not be opened, read, written or renamed."},
      {"ParseError", "The bytes are not valid in the file's format."},
      {"InvalidDataError",
       "Well-formed but inconsistent data (an index out of range, NaN, a broken hierarchy)."},
      {"UnsupportedError", "Valid input RigForge does not handle."},
      {"UsageError", "The caller asked for something impossible (an unknown name, a bad option value)."},
      {"CancelledError", "The progress callback returned False (or raised) and the call stopped."},
  }};
  ErrorClasses& classes = errorClasses();
  for (size_t i = 0; i < kClasses.size(); ++i) {
    const std::string qualified = std::string("rigforge.") + kClasses[i].first;
    classes.byCode[i] = py::reinterpret_steal<py::object>(
        PyErr_NewExceptionWithDoc(qualified.c_str(), kClasses[i].second, base.ptr(), nullptr));
    module.attr(kClasses[i].first) = classes.byCode[i];
  }
  classes.warning = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "rigforge.Warning", "Something RigForge repaired, dropped or assumed on the way (see the message).",
      PyExc_UserWarning, nullptr));
  module.attr("Warning") = classes.warning;
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const ErrorException& e) {
      raise(e.error);
    }
  });
}

std::string reprOf(pybind11::handle value) { return pybind11::repr(value).cast<std::string>(); }

void throwUsage(std::string message) {
  throw ErrorException{makeError(ErrorCode::kUsage, std::move(message))};
}

void warnEach(const std::vector<std::string>& sentences) {
  for (const std::string& sentence : sentences) {
    const py::str text = textOf(sentence);
    if (PyErr_WarnEx(errorClasses().warning.ptr(), text.cast<std::string>().c_str(), 1) != 0)
      throw py::error_already_set();
  }
}

}  // namespace rigforge::python
