#include "rigforge/editor/document_commands.hpp"

#include <algorithm>

namespace rigforge::editor {

namespace {

Error notOpen(CharacterId id) {
  return makeError(ErrorCode::kUsage, "expected an open character, found id " + std::to_string(id));
}

std::string nameOf(const DocumentCharacter& each) {
  return each.character.name.empty() ? "character " + std::to_string(each.id) : each.character.name;
}

}  // namespace

std::string AddCharacter::label() const {
  return (added_.retargeted ? "Retarget onto " : "Open ") + nameOf(added_);
}

Status AddCharacter::apply(Document& document) {
  previousRetargetRuns_ = document.retargetRuns;
  previousSelection_ = document.selection;
  previousPrimary_ = document.primary;
  previousSecondary_ = document.secondary;
  previousNextId_ = document.nextId;
  if (added_.id == kNoCharacter) added_.id = document.nextId;
  if (document.find(added_.id) != nullptr) {
    return makeError(ErrorCode::kUsage,
                     "expected a new character, found id " + std::to_string(added_.id) + " already open");
  }
  if (added_.clip >= static_cast<int>(added_.character.clips.size())) added_.clip = -1;
  document.nextId = std::max(document.nextId, added_.id + 1);
  if (added_.retargeted) added_.retargeted->run = ++document.retargetRuns;
  document.characters.push_back(added_);
  document.selection = Selection{added_.id, -1};
  if (document.primary == kNoCharacter) {
    document.primary = added_.id;
  } else if (document.secondary == kNoCharacter) {
    document.secondary = added_.id;
  }
  return {};
}

void AddCharacter::revert(Document& document) {
  const int index = document.indexOf(added_.id);
  if (index >= 0) document.characters.erase(document.characters.begin() + index);
  document.selection = previousSelection_;
  document.primary = previousPrimary_;
  document.secondary = previousSecondary_;
  document.nextId = previousNextId_;
  document.retargetRuns = previousRetargetRuns_;
}

std::string RemoveCharacter::label() const { return "Close " + nameOf(removed_); }

Status RemoveCharacter::apply(Document& document) {
  index_ = document.indexOf(id_);
  if (index_ < 0) return notOpen(id_);
  previousSelection_ = document.selection;
  previousPrimary_ = document.primary;
  previousSecondary_ = document.secondary;
  removed_ = std::move(document.characters[static_cast<size_t>(index_)]);
  document.characters.erase(document.characters.begin() + index_);
  if (document.selection.character == id_) document.selection = {};
  if (document.primary == id_) document.primary = kNoCharacter;
  if (document.secondary == id_) document.secondary = kNoCharacter;
  return {};
}

void RemoveCharacter::revert(Document& document) {
  document.characters.insert(document.characters.begin() + index_, removed_);
  document.selection = previousSelection_;
  document.primary = previousPrimary_;
  document.secondary = previousSecondary_;
}

std::string Select::label() const { return "Select"; }

Status Select::apply(Document& document) {
  if (!selection_.empty()) {
    const DocumentCharacter* selected = document.find(selection_.character);
    if (selected == nullptr) return notOpen(selection_.character);
    const int joints =
        selected->character.skeletons.empty() ? 0 : selected->character.skeletons[0].jointCount();
    if (selection_.joint < -1 || selection_.joint >= joints) {
      return makeError(ErrorCode::kUsage, "expected a joint below " + std::to_string(joints) + " of " +
                                              nameOf(*selected) + ", found " +
                                              std::to_string(selection_.joint));
    }
  } else if (selection_.joint != -1) {
    return makeError(ErrorCode::kUsage, "expected a character for joint " + std::to_string(selection_.joint));
  }
  previous_ = document.selection;
  document.selection = selection_;
  return {};
}

void Select::revert(Document& document) { document.selection = previous_; }

bool Select::absorb(const Command& next) {
  const auto* select = dynamic_cast<const Select*>(&next);
  if (select == nullptr) return false;
  selection_ = select->selection_;
  return true;
}

std::string SetVisibility::label() const { return visible_ ? "Show" : "Hide"; }

Status SetVisibility::apply(Document& document) {
  DocumentCharacter* each = document.find(id_);
  if (each == nullptr) return notOpen(id_);
  previous_ = each->visible;
  each->visible = visible_;
  return {};
}

void SetVisibility::revert(Document& document) {
  if (DocumentCharacter* each = document.find(id_)) each->visible = previous_;
}

std::string SetRole::label() const {
  return role_ == CharacterRole::kPrimary ? "Make primary" : "Make secondary";
}

Status SetRole::apply(Document& document) {
  if (document.find(id_) == nullptr) return notOpen(id_);
  previousPrimary_ = document.primary;
  previousSecondary_ = document.secondary;
  CharacterId& mine = role_ == CharacterRole::kPrimary ? document.primary : document.secondary;
  CharacterId& other = role_ == CharacterRole::kPrimary ? document.secondary : document.primary;
  if (other == id_) other = mine;
  mine = id_;
  return {};
}

void SetRole::revert(Document& document) {
  document.primary = previousPrimary_;
  document.secondary = previousSecondary_;
}

std::string ShowClip::label() const { return clip_ < 0 ? "Show rest pose" : "Show clip"; }

Status ShowClip::apply(Document& document) {
  DocumentCharacter* each = document.find(id_);
  if (each == nullptr) return notOpen(id_);
  if (clip_ < -1 || clip_ >= static_cast<int>(each->character.clips.size())) {
    return makeError(ErrorCode::kUsage, "expected a clip below " +
                                            std::to_string(each->character.clips.size()) + " of " +
                                            nameOf(*each) + ", found " + std::to_string(clip_));
  }
  previous_ = each->clip;
  each->clip = clip_;
  return {};
}

void ShowClip::revert(Document& document) {
  if (DocumentCharacter* each = document.find(id_)) each->clip = previous_;
}

std::string SetJointRest::label() const { return "Move " + jointName_; }

Status SetJointRest::apply(Document& document) {
  DocumentCharacter* each = document.find(id_);
  if (each == nullptr) return notOpen(id_);
  if (each->character.skeletons.empty() || joint_ < 0 ||
      joint_ >= each->character.skeletons[0].jointCount()) {
    return makeError(ErrorCode::kUsage,
                     "expected a joint of " + nameOf(*each) + ", found " + std::to_string(joint_));
  }
  if (!isFinite(local_)) {
    return makeError(ErrorCode::kUsage, "expected a finite joint transform, found NaN or infinity");
  }
  Skeleton& skeleton = each->character.skeletons[0];
  jointName_ = skeleton.jointNames[static_cast<size_t>(joint_)];
  previous_ = skeleton.restPose[static_cast<size_t>(joint_)];
  skeleton.restPose[static_cast<size_t>(joint_)] = local_;
  return {};
}

void SetJointRest::revert(Document& document) {
  DocumentCharacter* each = document.find(id_);
  if (each == nullptr || each->character.skeletons.empty()) return;
  each->character.skeletons[0].restPose[static_cast<size_t>(joint_)] = previous_;
}

bool SetJointRest::absorb(const Command& next) {
  const auto* move = dynamic_cast<const SetJointRest*>(&next);
  if (move == nullptr || move->id_ != id_ || move->joint_ != joint_) return false;
  local_ = move->local_;
  return true;
}

}  // namespace rigforge::editor
