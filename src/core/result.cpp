#include "rigforge/core/result.hpp"

namespace rigforge {

std::string Error::toString() const {
  std::string text;
  if (!file.empty()) {
    text += file;
    text += location.empty() ? ": " : ":";
  }
  if (!location.empty()) {
    text += location;
    text += ": ";
  }
  text += message;
  return text;
}

Error makeError(ErrorCode code, std::string message, std::string file, std::string location) {
  return Error{code, std::move(file), std::move(location), std::move(message)};
}

}  // namespace rigforge
