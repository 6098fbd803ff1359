#pragma once

namespace rigforge::editor {

// The viewport's transport: where in time the shown clips are, whether they play, loop, and how fast. Every
// visible character is posed at the same time, so a retargeted result plays in sync with its source. Playing
// is not an edit: the playback lives beside the document, not in it, and is never undone.
struct Playback {
  float time = 0.0f;  // seconds on the clips' own time line
  bool playing = false;
  bool loop = true;    // wrap to the start at the end; otherwise stop there
  float speed = 1.0f;  // clip seconds per second of wall clock, > 0

  // Moves on by `wallSeconds` of wall clock (× speed) within [start, end]: past the end it wraps when
  // looping, else it stops at the end and stops playing. Nothing happens while paused.
  void advance(float wallSeconds, float start, float end);
  // Steps by `frames` frames of `fps` (negative: backwards), clamped to [start, end]; pauses.
  void step(int frames, float fps, float start, float end);
  // Jumps to `seconds`, clamped to [start, end].
  void seek(float seconds, float start, float end);
};

}  // namespace rigforge::editor
