#include "rigforge/core/progress.hpp"

#include <algorithm>
#include <string>

namespace rigforge {

bool reportProgress(const ProgressCallback& progress, float fraction, std::string_view stage) {
  if (!progress) return true;
  return progress(std::clamp(fraction, 0.0f, 1.0f), stage);
}

ProgressCallback progressRange(const ProgressCallback& progress, float begin, float end) {
  if (!progress) return {};
  return [progress, begin, end](float fraction, std::string_view stage) {
    return reportProgress(progress, begin + (end - begin) * std::clamp(fraction, 0.0f, 1.0f), stage);
  };
}

Error cancelledError(std::string_view stage) {
  return makeError(ErrorCode::kCancelled,
                   "expected to run to the end, cancelled by the caller while " + std::string(stage));
}

}  // namespace rigforge
