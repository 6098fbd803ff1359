#include "rigforge/editor/viewport_scene.hpp"

#include <algorithm>
#include <array>

#include "rigforge/editor/picking.hpp"

namespace rigforge::editor {
namespace {

const Vec4 kSelectedJointColor(1.0f, 0.55f, 0.1f, 1.0f);
const Vec4 kHoveredJointColor(0.45f, 0.85f, 1.0f, 1.0f);
const Vec4 kPrimaryBoxColor(1.0f, 0.75f, 0.3f, 1.0f);
const Vec4 kSecondaryBoxColor(1.0f, 0.75f, 0.3f, 0.35f);
const Vec4 kSelectedBoneColor(1.0f, 0.6f, 0.2f, 1.0f);
constexpr float kPrimaryBoxWidth = 2.5f;    // pixels
constexpr float kSecondaryBoxWidth = 1.0f;  // pixels

void viewportAppendBox(const Eigen::AlignedBox3f& box, SceneLines& lines) {
  const Vec3& lo = box.min();
  const Vec3& hi = box.max();
  const std::array<Vec3, 8> corner = {Vec3(lo.x(), lo.y(), lo.z()), Vec3(hi.x(), lo.y(), lo.z()),
                                      Vec3(hi.x(), hi.y(), lo.z()), Vec3(lo.x(), hi.y(), lo.z()),
                                      Vec3(lo.x(), lo.y(), hi.z()), Vec3(hi.x(), lo.y(), hi.z()),
                                      Vec3(hi.x(), hi.y(), hi.z()), Vec3(lo.x(), hi.y(), hi.z())};
  constexpr int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                 {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (const auto& edge : kEdges) {
    lines.segments.push_back(corner[edge[0]]);
    lines.segments.push_back(corner[edge[1]]);
  }
}

// Where each mesh a CharacterPoser draws for `character` comes from, in its order: every instance's
// primitives, then the primitives of meshes no instance places.
void viewportDrawnMeshes(const DocumentCharacter& character, std::vector<SceneMeshSource>& drawn) {
  const Character& c = character.character;
  std::vector<bool> placed(c.meshes.size(), false);
  for (const MeshInstance& instance : c.instances) {
    placed[static_cast<size_t>(instance.mesh)] = true;
    const Skin* skin = instance.skin >= 0 ? &c.skins[static_cast<size_t>(instance.skin)] : nullptr;
    for (const Primitive& primitive : c.meshes[static_cast<size_t>(instance.mesh)].primitives) {
      drawn.push_back({character.id, &primitive, skin, instance.node});
    }
  }
  for (size_t m = 0; m < c.meshes.size(); ++m) {
    if (placed[m]) continue;
    for (const Primitive& primitive : c.meshes[m].primitives)
      drawn.push_back({character.id, &primitive, nullptr, -1});
  }
}

float viewportJointRadius(const PosedCharacter& posed) { return jointPickRadius(posed.joints, 0.01f); }

}  // namespace

Status ViewportScene::update(const Document& document, float timeSeconds,
                             const ViewportHighlights& highlights) {
  Status firstError;
  const Selection weights = highlights.weightsOfSelection ? document.selection : Selection{};
  if (posedRevision_ != document.revision || !(posedWeights_ == weights)) {
    posers_.clear();
    scene_ = Scene{};
    drawn_.clear();
    for (const DocumentCharacter& each : document.characters) {
      CharacterSceneOptions options;
      options.clip = each.clip;
      if (weights.character == each.id && weights.joint >= 0 && !each.character.skeletons.empty()) {
        CharacterSceneOptions heat = options;
        heat.weightsJoint = each.character.skeletons[0].jointNames[static_cast<size_t>(weights.joint)];
        // A joint that weights no vertex keeps the material colours.
        if (!each.character.skins.empty() && CharacterPoser::create(each.character, heat)) options = heat;
      }
      Result<std::unique_ptr<CharacterPoser>> poser = CharacterPoser::create(each.character, options);
      CharacterPosers& entry = posers_.emplace_back();
      entry.id = each.id;
      if (!poser) {
        if (firstError) firstError = poser.error();
        continue;
      }
      entry.poser = std::move(*poser);
      // Slots in the scene for the visible characters only (showing or hiding one is an edit: it comes here).
      if (!each.visible) continue;
      entry.meshStart = scene_.meshes.size();
      entry.skeletonStart = scene_.skeletons.size();
      scene_.meshes.resize(entry.meshStart + static_cast<size_t>(entry.poser->meshCount()));
      scene_.skeletons.resize(entry.skeletonStart + static_cast<size_t>(entry.poser->skeletonCount()));
      entry.drawn = true;
      viewportDrawnMeshes(each, drawn_);
    }
    posedRevision_ = document.revision;
    posedWeights_ = weights;
  }

  posed_.clear();
  scene_.markers.clear();
  scene_.lines.clear();
  bvhStale_ = bvhStale_ || timeSeconds != posedTime_;
  posedTime_ = timeSeconds;
  for (const CharacterPosers& entry : posers_) {
    const DocumentCharacter* each = document.find(entry.id);
    if (each == nullptr || !entry.drawn) continue;
    const std::span<SceneMesh> meshes(scene_.meshes.data() + entry.meshStart,
                                      static_cast<size_t>(entry.poser->meshCount()));
    const std::span<SceneSkeleton> skeletons(scene_.skeletons.data() + entry.skeletonStart,
                                             static_cast<size_t>(entry.poser->skeletonCount()));
    entry.poser->poseInto(timeSeconds, meshes, skeletons);
    PosedCharacter& posed = posed_.emplace_back();
    posed.id = each->id;
    for (SceneMesh& mesh : meshes) {
      for (Vec3& position : mesh.positions) {
        position += each->placement;
        posed.bounds.extend(position);
      }
    }
    for (size_t s = 0; s < skeletons.size(); ++s) {
      SceneSkeleton& skeleton = skeletons[s];
      for (Vec3& joint : skeleton.jointPositions) {
        joint += each->placement;
        posed.bounds.extend(joint);
      }
      if (s == 0) {
        posed.joints = skeleton.jointPositions;
        posed.hidden = skeleton.hidden;
        if (document.selection.character == each->id && document.selection.joint < 0) {
          skeleton.boneColor = kSelectedBoneColor;
        }
      }
    }
    const bool primary = document.primary == each->id;
    if ((primary || document.secondary == each->id) && !posed.bounds.isEmpty()) {
      SceneLines& box = scene_.lines.emplace_back();
      box.color = primary ? kPrimaryBoxColor : kSecondaryBoxColor;
      box.width = primary ? kPrimaryBoxWidth : kSecondaryBoxWidth;
      viewportAppendBox(posed.bounds, box);
    }
    const float radius = viewportJointRadius(posed);
    const auto mark = [&](const Selection& which, const Vec4& color, float scale) {
      if (which.character != each->id || which.joint < 0 ||
          which.joint >= static_cast<int>(posed.joints.size())) {
        return;
      }
      scene_.markers.push_back(SceneMarker{posed.joints[which.joint], radius * scale, color});
    };
    mark(highlights.hover, kHoveredJointColor, 1.1f);
    mark(document.selection, kSelectedJointColor, 1.3f);
  }

  const Eigen::AlignedBox3f all = bounds();
  if (!all.isEmpty()) {
    const float extent = std::max(all.sizes().x(), all.sizes().z());
    scene_.grid.halfExtent = std::max(2.0f, 0.75f * extent + 1.0f);
    scene_.grid.centre =
        Vec3(0.5f * (all.min().x() + all.max().x()), 0.0f, 0.5f * (all.min().z() + all.max().z()));
    scene_.grid.spacing = scene_.grid.halfExtent > 8.0f ? 1.0f : 0.5f;
  }
  return firstError;
}

const PosedCharacter* ViewportScene::find(CharacterId id) const {
  for (const PosedCharacter& posed : posed_) {
    if (posed.id == id) return &posed;
  }
  return nullptr;
}

Eigen::AlignedBox3f ViewportScene::bounds() const {
  Eigen::AlignedBox3f box;
  for (const PosedCharacter& posed : posed_) {
    if (!posed.bounds.isEmpty()) box.extend(posed.bounds);
  }
  return box;
}

JointPick ViewportScene::pickJoint(const Ray& ray) const {
  JointPick best;
  for (const PosedCharacter& posed : posed_) {
    const PickHit hit = pickJointSphere(ray, posed.joints, viewportJointRadius(posed), posed.hidden);
    if (hit.hit() && (!best.hit() || hit.distance < best.distance)) {
      best = JointPick{posed.id, hit.index, hit.distance};
    }
  }
  return best;
}

MeshPick ViewportScene::pickMesh(const Ray& ray) {
  if (drawn_.size() != scene_.meshes.size()) return {};
  if (bvhRevision_ != posedRevision_ || meshBvhs_.size() != scene_.meshes.size()) {
    meshBvhs_.clear();
    for (const SceneMesh& mesh : scene_.meshes) {
      Result<TriangleBvh> bvh = TriangleBvh::build(mesh.positions, mesh.indices);
      meshBvhs_.push_back(bvh ? std::move(*bvh) : TriangleBvh{});
    }
    bvhRevision_ = posedRevision_;
    bvhStale_ = false;
  } else if (bvhStale_) {
    for (size_t m = 0; m < meshBvhs_.size(); ++m) (void)meshBvhs_[m].refit(scene_.meshes[m].positions);
    bvhStale_ = false;
  }
  MeshPick best;
  for (size_t m = 0; m < meshBvhs_.size(); ++m) {
    const TrianglePick hit = meshBvhs_[m].pick(ray);
    if (!hit.hit() || (best.hit() && hit.distance >= best.distance)) continue;
    const SceneMeshSource& source = drawn_[m];
    best.character = source.character;
    best.distance = hit.distance;
    best.joint = source.node;
    const VertexInfluences& influences = source.primitive->influences;
    if (source.skin != nullptr && !influences.empty()) {
      const int vertex = nearestVertexOfTriangle(scene_.meshes[m].positions, scene_.meshes[m].indices, hit);
      if (vertex >= 0 && vertex < influences.vertexCount()) {
        const std::uint16_t slot = influences.joints[static_cast<size_t>(vertex * influences.perVertex)];
        if (slot < source.skin->joints.size()) best.joint = source.skin->joints[slot];
      }
    }
  }
  return best;
}

}  // namespace rigforge::editor
