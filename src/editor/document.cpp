#include "rigforge/editor/document.hpp"

#include <algorithm>
#include <set>

namespace rigforge::editor {

const DocumentCharacter* Document::find(CharacterId id) const {
  const int index = indexOf(id);
  return index < 0 ? nullptr : &characters[static_cast<size_t>(index)];
}

DocumentCharacter* Document::find(CharacterId id) {
  const int index = indexOf(id);
  return index < 0 ? nullptr : &characters[static_cast<size_t>(index)];
}

int Document::indexOf(CharacterId id) const {
  if (id == kNoCharacter) return -1;
  const auto at = std::find_if(characters.begin(), characters.end(),
                               [id](const DocumentCharacter& each) { return each.id == id; });
  return at == characters.end() ? -1 : static_cast<int>(at - characters.begin());
}

Status Document::validate() const {
  std::set<CharacterId> ids;
  for (const DocumentCharacter& each : characters) {
    if (each.id == kNoCharacter || each.id >= nextId || !ids.insert(each.id).second) {
      return makeError(ErrorCode::kInvalidData, "document: expected unique character ids from 1 to " +
                                                    std::to_string(nextId - 1) + ", found " +
                                                    std::to_string(each.id));
    }
    if (each.clip < -1 || each.clip >= static_cast<int>(each.character.clips.size())) {
      return makeError(ErrorCode::kInvalidData, "document: character " + std::to_string(each.id) +
                                                    " shows clip " + std::to_string(each.clip) + " of " +
                                                    std::to_string(each.character.clips.size()));
    }
  }
  if (!selection.empty()) {
    const DocumentCharacter* selected = find(selection.character);
    if (selected == nullptr) {
      return makeError(ErrorCode::kInvalidData, "document: the selection names character " +
                                                    std::to_string(selection.character) +
                                                    ", which is not open");
    }
    const int joints =
        selected->character.skeletons.empty() ? 0 : selected->character.skeletons[0].jointCount();
    if (selection.joint < -1 || selection.joint >= joints) {
      return makeError(ErrorCode::kInvalidData, "document: the selection names joint " +
                                                    std::to_string(selection.joint) + " of " +
                                                    std::to_string(joints));
    }
  } else if (selection.joint != -1) {
    return makeError(ErrorCode::kInvalidData, "document: a joint is selected without a character");
  }
  for (const CharacterId role : {primary, secondary}) {
    if (role != kNoCharacter && find(role) == nullptr) {
      return makeError(ErrorCode::kInvalidData,
                       "document: a role names character " + std::to_string(role) + ", which is not open");
    }
  }
  if (primary != kNoCharacter && primary == secondary) {
    return makeError(ErrorCode::kInvalidData, "document: one character is both primary and secondary");
  }
  return {};
}

}  // namespace rigforge::editor
