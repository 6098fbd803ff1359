#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/editor/retarget_setup.hpp"
#include "rigforge/ik/ik_armature.hpp"

namespace rigforge::editor {

// Names a character of a document for as long as the document lives: indices shift when characters are
// closed or reordered, ids never do, so selections, roles and undo records hold ids.
using CharacterId = std::uint32_t;
inline constexpr CharacterId kNoCharacter = 0;

// One character open in the editor: what was loaded (or made), where from, and how it is shown.
struct DocumentCharacter {
  CharacterId id = kNoCharacter;
  Character character;
  std::string path;               // file it was opened from or last saved to, "" for one made in the editor
  bool visible = true;            // drawn in the viewport
  int clip = -1;                  // index of the clip shown and played, -1 for the rest pose
  Vec3 placement = Vec3::Zero();  // world space, metres: where the viewport shows the character's origin, so
                                  // that characters opened together stand side by side
  std::optional<RetargetProvenance> retargeted;  // set on the result of a retarget run
  IkArmature ik;  // the IK chains the user made on the first skeleton, how they solve together
};

// What the user has selected: a character, or one joint of its first skeleton.
struct Selection {
  CharacterId character = kNoCharacter;
  int joint = -1;  // -1 when the character itself is selected

  bool empty() const { return character == kNoCharacter; }
  bool operator==(const Selection&) const = default;
};

// The editor's whole state that commands change and undo restores: the open characters in outliner order, the
// selection, and which characters are the primary (the retarget source) and the secondary (the target). The
// app draws it and turns input into commands; it holds no state of its own beyond the window.
struct Document {
  std::vector<DocumentCharacter> characters;
  Selection selection;
  CharacterId primary = kNoCharacter;    // retarget source, kNoCharacter when unset
  CharacterId secondary = kNoCharacter;  // retarget target, kNoCharacter when unset
  CharacterId nextId = 1;                // the id the next added character gets
  RetargetSetup retarget;                // the retarget panel's chain map and options
  int retargetRuns = 0;                  // retarget results made so far (numbers the next one)
  std::uint64_t revision = 0;            // changes whenever a command applies or reverts (views re-read then)

  const DocumentCharacter* find(CharacterId id) const;
  DocumentCharacter* find(CharacterId id);
  // Position of `id` in `characters`, -1 when absent.
  int indexOf(CharacterId id) const;
  // The ids are unique, non-zero and below nextId; the selection, the roles and every shown clip refer to
  // what exists; primary and secondary differ unless both are unset. The error names the broken invariant.
  Status validate() const;
};

}  // namespace rigforge::editor
