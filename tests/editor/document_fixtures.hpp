#pragma once

#include <string>

#include "rigforge/editor/document.hpp"
#include "support/humanoid_skeleton.hpp"

namespace rigforge::editor::testing {

// A character to open in a document: the test humanoid skeleton, named `name`, with `clips` empty clips.
inline DocumentCharacter humanoidCharacter(const char* name, int clips = 0) {
  DocumentCharacter each;
  each.character.name = name;
  each.character.skeletons.push_back(rigforge::testing::makeHumanoid());
  for (int c = 0; c < clips; ++c) each.character.clips.emplace_back().name = "clip" + std::to_string(c);
  return each;
}

}  // namespace rigforge::editor::testing
