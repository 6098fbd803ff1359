#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "rigforge/core/result.hpp"
#include "rigforge/editor/document.hpp"
#include "rigforge/editor/orbit_camera.hpp"
#include "rigforge/editor/triangle_bvh.hpp"
#include "rigforge/render/character_scene.hpp"
#include "rigforge/render/scene.hpp"

namespace rigforge::editor {

// One visible character as the viewport shows it at the current time: its first skeleton's posed joints
// and its posed bounds, world space (placement applied), for picking and framing.
struct PosedCharacter {
  CharacterId id = kNoCharacter;
  std::vector<Vec3> joints;          // #J world space, metres
  std::vector<std::uint8_t> hidden;  // #J 1 = a helper joint the viewport neither draws nor picks
  Eigen::AlignedBox3f bounds;        // world space, metres: joints and skinned vertices
};

// A joint under the mouse.
struct JointPick {
  CharacterId character = kNoCharacter;
  int joint = -1;
  float distance = 0.0f;  // metres along the ray
  bool hit() const { return character != kNoCharacter; }
};

// Where one mesh of the viewport's scene comes from, for the joint a mesh pick names. The pointers are into
// the document's character and valid until its next change.
struct SceneMeshSource {
  CharacterId character = kNoCharacter;
  const Primitive* primitive = nullptr;
  const Skin* skin = nullptr;  // nullptr for a rigid mesh
  int node = -1;               // the joint a rigid mesh hangs from, -1 for none
};

// A mesh triangle under the mouse and the joint that moves the vertex nearest the hit most.
struct MeshPick {
  CharacterId character = kNoCharacter;
  int joint = -1;         // the nearest vertex's strongest influence (or the joint a rigid mesh hangs from)
  float distance = 0.0f;  // metres along the ray
  bool hit() const { return character != kNoCharacter; }
};

// What the viewport draws over the characters besides the selection: the joint under the mouse, and whether
// the selected joint's skin weights colour its character's meshes as a heat map.
struct ViewportHighlights {
  Selection hover;  // the character or joint under the mouse, or empty
  bool weightsOfSelection = false;
};

// The viewport's picture of the document at one time: the render layer's Scene of every visible character
// (sampled, skinned and placed), the selection, the hover and the two roles drawn over it (the selected joint
// as a bright ball, the primary character in a solid box, the secondary in a faint one), and the posed
// joints for picking. It keeps one CharacterPoser per character and makes them again when the document's
// revision changes, so an unchanged document is only re-posed, into the same buffers (no allocation per
// frame).
class ViewportScene {
 public:
  // Poses every visible character at `timeSeconds` of its shown clip. Fails (naming the character) only on
  // a character the poser refuses (an invalid one); the others are still drawn.
  Status update(const Document& document, float timeSeconds, const ViewportHighlights& highlights);

  const Scene& scene() const { return scene_; }
  const std::vector<PosedCharacter>& characters() const { return posed_; }
  const PosedCharacter* find(CharacterId id) const;
  // World-space box around every visible character (empty when none is visible).
  Eigen::AlignedBox3f bounds() const;

  // The nearest visible joint whose pick sphere the ray meets.
  JointPick pickJoint(const Ray& ray) const;
  // The nearest triangle of a visible character's meshes the ray meets, through a TriangleBvh per mesh made
  // at the first pick after an edit and refitted at the first pick after the pose changed.
  MeshPick pickMesh(const Ray& ray);

 private:
  // One character's poser and where in scene_ it draws.
  struct CharacterPosers {
    CharacterId id = kNoCharacter;
    std::unique_ptr<CharacterPoser> poser;
    bool drawn = false;        // visible: it has slots in scene_
    size_t meshStart = 0;      // its first mesh in scene_.meshes
    size_t skeletonStart = 0;  // its first skeleton in scene_.skeletons
  };
  std::uint64_t posedRevision_ = ~std::uint64_t{0};
  Selection posedWeights_;  // the joint whose weights the posers colour, or empty
  std::vector<CharacterPosers> posers_;
  std::vector<SceneMeshSource> drawn_;  // one per scene_.meshes entry
  std::vector<TriangleBvh> meshBvhs_;   // one per scene_.meshes entry once picked; empty before
  std::uint64_t bvhRevision_ = ~std::uint64_t{0};
  bool bvhStale_ = true;     // the meshes moved since the hierarchies were fitted
  float posedTime_ = -1.0f;  // seconds: the time scene_ was posed at
  std::vector<PosedCharacter> posed_;
  Scene scene_;
};

}  // namespace rigforge::editor
