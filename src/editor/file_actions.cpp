#include "rigforge/editor/file_actions.hpp"

#include <algorithm>
#include <filesystem>
#include <memory>

#include "rigforge/editor/document_commands.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge::editor {

Eigen::AlignedBox3f restBounds(const Character& character) {
  Eigen::AlignedBox3f box;
  for (const Skeleton& skeleton : character.skeletons) {
    for (const Vec3& joint : computeJointPositions(skeleton, Pose::rest(skeleton))) box.extend(joint);
  }
  for (const Mesh& mesh : character.meshes) {
    for (const Primitive& primitive : mesh.primitives) {
      for (const Vec3& position : primitive.positions) box.extend(position);
    }
  }
  return box;
}

Vec3 placementBeside(const Document& document, const Character& character) {
  const Eigen::AlignedBox3f added = restBounds(character);
  float right = 0.0f;
  float tallest = added.isEmpty() ? 0.0f : added.sizes().y();
  bool any = false;
  for (const DocumentCharacter& open : document.characters) {
    const Eigen::AlignedBox3f box = restBounds(open.character);
    if (box.isEmpty()) continue;
    right = any ? std::max(right, open.placement.x() + box.max().x()) : open.placement.x() + box.max().x();
    tallest = std::max(tallest, box.sizes().y());
    any = true;
  }
  if (!any || added.isEmpty()) return Vec3::Zero();
  const float gap = std::max(0.25f * tallest, 0.1f);
  return Vec3(right + gap - added.min().x(), 0.0f, 0.0f);
}

Result<CharacterId> openCharacterFile(Document& document, History& history, MessageLog& log,
                                      const std::string& path, const ImportOptions& options) {
  Result<Character> loaded = loadCharacter(path, options);
  if (!loaded) {
    log.error(loaded.error().toString());
    return loaded.error();
  }
  for (const std::string& warning : loaded->source.warnings) log.warning(path + ": " + warning);
  DocumentCharacter added;
  added.placement = placementBeside(document, *loaded);
  added.character = std::move(*loaded);
  added.path = path;
  added.clip = added.character.clips.empty() ? -1 : 0;
  auto command = std::make_unique<AddCharacter>(std::move(added));
  AddCharacter& adding = *command;
  if (Status status = history.execute(document, std::move(command)); !status) {
    log.error(status.error().toString());
    return status.error();
  }
  const DocumentCharacter& opened = *document.find(adding.id());
  int joints = 0;
  for (const Skeleton& skeleton : opened.character.skeletons) joints += skeleton.jointCount();
  log.info("opened " + path + ": " + std::to_string(joints) + " joints, " +
           std::to_string(opened.character.meshes.size()) + " meshes, " +
           std::to_string(opened.character.clips.size()) + " clips");
  return adding.id();
}

Status exportCharacterFile(const Document& document, CharacterId id, MessageLog& log,
                           const std::string& path) {
  const DocumentCharacter* character = document.find(id);
  if (character == nullptr) {
    Error error = makeError(ErrorCode::kUsage, "expected an open character to export, found none", path);
    log.error(error.toString());
    return error;
  }
  if (Status status = saveCharacter(character->character, path); !status) {
    log.error(status.error().toString());
    return status;
  }
  log.info("saved " + path);
  return {};
}

}  // namespace rigforge::editor
