#pragma once

#include <string>

#include "rigforge/core/character.hpp"
#include "rigforge/editor/command.hpp"

namespace rigforge::editor {

// Replaces what a character is (its skeletons, meshes, skins, clips) with `content`, keeping its id, path,
// placement and roles: new skin weights, a re-fitted skeleton. The shown clip is kept when `content` has it,
// else the rest pose is shown. Undo puts the old content back.
class ReplaceCharacterContent : public Command {
 public:
  ReplaceCharacterContent(CharacterId id, Character content, std::string what)
      : id_(id), content_(std::move(content)), what_(std::move(what)) {}
  std::string label() const override { return what_; }
  Status apply(Document& document) override;
  void revert(Document& document) override;

 private:
  CharacterId id_;
  Character content_;
  std::string what_;
  Character previous_;
  int previousClip_ = -1;
  IkArmature previousIk_;
  Selection previousSelection_;
};

}  // namespace rigforge::editor
