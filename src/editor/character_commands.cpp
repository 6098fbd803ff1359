#include "rigforge/editor/character_commands.hpp"

#include <utility>

namespace rigforge::editor {

Status ReplaceCharacterContent::apply(Document& document) {
  DocumentCharacter* character = document.find(id_);
  if (character == nullptr) {
    return makeError(ErrorCode::kUsage, "expected an open character, found id " + std::to_string(id_));
  }
  if (Status valid = content_.validate(); !valid) return valid;
  previous_ = std::move(character->character);
  previousClip_ = character->clip;
  previousIk_ = character->ik;
  previousSelection_ = document.selection;
  character->character = content_;
  if (character->clip >= static_cast<int>(character->character.clips.size())) character->clip = -1;
  // Chains name joints by index: a new skeleton keeps them only when it has the same joints.
  if (character->character.skeletons.empty() || previous_.skeletons.empty() ||
      character->character.skeletons[0].jointNames != previous_.skeletons[0].jointNames) {
    character->ik = IkArmature{};
  }
  if (document.selection.character == id_ && !character->character.skeletons.empty() &&
      document.selection.joint >= character->character.skeletons[0].jointCount()) {
    document.selection.joint = -1;
  }
  return {};
}

void ReplaceCharacterContent::revert(Document& document) {
  DocumentCharacter* character = document.find(id_);
  if (character == nullptr) return;
  character->character = std::move(previous_);
  character->clip = previousClip_;
  character->ik = previousIk_;
  document.selection = previousSelection_;
}

}  // namespace rigforge::editor
