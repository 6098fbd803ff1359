#include "rigforge/editor/playback.hpp"

#include <algorithm>
#include <cmath>

namespace rigforge::editor {

void Playback::advance(float wallSeconds, float start, float end) {
  if (!playing) return;
  const float length = end - start;
  if (!(length > 0.0f) || !std::isfinite(wallSeconds)) {
    time = start;
    return;
  }
  const float moved = time + std::max(0.0f, wallSeconds) * std::max(speed, 0.0f);
  if (moved <= end) {
    time = std::max(moved, start);
  } else if (loop) {
    time = start + std::fmod(moved - start, length);
  } else {
    time = end;
    playing = false;
  }
}

void Playback::step(int frames, float fps, float start, float end) {
  playing = false;
  const float frameSeconds = fps > 0.0f ? 1.0f / fps : 0.0f;
  // Snap to the frame grid first so that stepping from between two frames lands on one.
  const float frame = frameSeconds > 0.0f ? std::round((time - start) / frameSeconds) : 0.0f;
  seek(start + (frame + static_cast<float>(frames)) * frameSeconds, start, end);
}

void Playback::seek(float seconds, float start, float end) {
  time = std::isfinite(seconds) ? std::clamp(seconds, start, std::max(start, end)) : start;
}

}  // namespace rigforge::editor
