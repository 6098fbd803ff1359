#pragma once

#include <Eigen/Geometry>
#include <string>

#include "rigforge/core/character.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/editor/document.hpp"
#include "rigforge/editor/history.hpp"
#include "rigforge/editor/message_log.hpp"
#include "rigforge/io/options.hpp"

namespace rigforge::editor {

// The box around a character in its rest pose (joints and mesh vertices), model space, metres; empty for a
// character with neither.
Eigen::AlignedBox3f restBounds(const Character& character);

// Where a character newly opened stands in the viewport: at the origin when the document is empty, else to
// the right (+X) of everything open, a gap of a quarter of the taller one's height between them.
Vec3 placementBeside(const Document& document, const Character& character);

// Opens any file loadCharacter reads as a new character of the document, through an AddCharacter command
// (so it is undone like any edit), placed beside those open. The importer's warnings and what was opened go
// to the log; a file that fails to load logs its error, and the document stays unchanged.
Result<CharacterId> openCharacterFile(Document& document, History& history, MessageLog& log,
                                      const std::string& path, const ImportOptions& options = {});

// Writes a character as glTF, GLB or BVH (by the extension), atomically, and logs it. Saving changes nothing
// in the document; the caller marks the history saved.
Status exportCharacterFile(const Document& document, CharacterId id, MessageLog& log,
                           const std::string& path);

}  // namespace rigforge::editor
