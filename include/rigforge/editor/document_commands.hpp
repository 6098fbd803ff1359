#pragma once

#include <string>

#include "rigforge/editor/command.hpp"

namespace rigforge::editor {

// Opens a character in the document (a loaded file or a made one): it gets the next id, is selected, and
// takes the primary role when none is set, else the secondary when that is free, so that the first two files
// opened are the retarget source and target. A retarget result (`retargeted` set) gets the next run number.
class AddCharacter : public Command {
 public:
  explicit AddCharacter(DocumentCharacter added) : added_(std::move(added)) {}
  std::string label() const override;
  Status apply(Document& document) override;
  void revert(Document& document) override;
  // The id the character got (kNoCharacter before apply).
  CharacterId id() const { return added_.id; }

 private:
  DocumentCharacter added_;
  Selection previousSelection_;
  CharacterId previousPrimary_ = kNoCharacter;
  CharacterId previousSecondary_ = kNoCharacter;
  CharacterId previousNextId_ = 1;
  int previousRetargetRuns_ = 0;
};

// Closes a character; the selection and roles that named it are cleared. Undo puts it back where it was.
class RemoveCharacter : public Command {
 public:
  explicit RemoveCharacter(CharacterId id) : id_(id) {}
  std::string label() const override;
  Status apply(Document& document) override;
  void revert(Document& document) override;

 private:
  CharacterId id_;
  int index_ = -1;
  DocumentCharacter removed_;
  Selection previousSelection_;
  CharacterId previousPrimary_ = kNoCharacter;
  CharacterId previousSecondary_ = kNoCharacter;
};

// Selects a character, one of its joints, or nothing (an empty selection). Fails on a character that is not
// open or a joint it does not have. Successive selections fold into one undo step.
class Select : public Command {
 public:
  explicit Select(Selection selection) : selection_(selection) {}
  std::string label() const override;
  Status apply(Document& document) override;
  void revert(Document& document) override;
  bool absorb(const Command& next) override;

 private:
  Selection selection_;
  Selection previous_;
};

// Shows or hides a character in the viewport.
class SetVisibility : public Command {
 public:
  SetVisibility(CharacterId id, bool visible) : id_(id), visible_(visible) {}
  std::string label() const override;
  Status apply(Document& document) override;
  void revert(Document& document) override;

 private:
  CharacterId id_;
  bool visible_;
  bool previous_ = true;
};

// Which role a character plays in retargeting.
enum class CharacterRole { kPrimary, kSecondary };

// Gives a character the primary (source) or secondary (target) role; a character that held the other role
// swaps with the one that held this one.
class SetRole : public Command {
 public:
  SetRole(CharacterId id, CharacterRole role) : id_(id), role_(role) {}
  std::string label() const override;
  Status apply(Document& document) override;
  void revert(Document& document) override;

 private:
  CharacterId id_;
  CharacterRole role_;
  CharacterId previousPrimary_ = kNoCharacter;
  CharacterId previousSecondary_ = kNoCharacter;
};

// Shows one of a character's clips (-1: its rest pose).
class ShowClip : public Command {
 public:
  ShowClip(CharacterId id, int clip) : id_(id), clip_(clip) {}
  std::string label() const override;
  Status apply(Document& document) override;
  void revert(Document& document) override;

 private:
  CharacterId id_;
  int clip_;
  int previous_ = -1;
};

// Moves a joint of a character's first skeleton in its rest pose (the gizmo on a rig being fitted): `local`
// is the joint's new rest transform in its parent's space. Successive moves of the same joint fold into one
// undo step, so a drag is undone at once.
class SetJointRest : public Command {
 public:
  SetJointRest(CharacterId id, int joint, const Transform& local) : id_(id), joint_(joint), local_(local) {}
  std::string label() const override;
  Status apply(Document& document) override;
  void revert(Document& document) override;
  bool absorb(const Command& next) override;

 private:
  CharacterId id_;
  int joint_;
  Transform local_;
  Transform previous_;
  std::string jointName_;
};

}  // namespace rigforge::editor
