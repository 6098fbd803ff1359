#include "assimp_skeleton.hpp"

#include <assimp/scene.h>

#include <unordered_set>
#include <utility>

namespace rigforge::assimp_detail {

namespace {

// Largest shear (deviation of the decomposed R·S from the node matrix) that is still rounding noise.
constexpr float kShearTolerance = 1e-4f;

// `base`, or `base_1`, `base_2`, … whichever is not in `taken` yet.
std::string uniqueName(const std::string& base, const std::unordered_set<std::string>& taken) {
  if (!taken.contains(base)) return base;
  for (int suffix = 1;; ++suffix) {
    std::string candidate = base + "_" + std::to_string(suffix);
    if (!taken.contains(candidate)) return candidate;
  }
}

}  // namespace

Status buildSkeleton(ImportContext& context) {
  Skeleton skeleton;
  const aiNode* root = context.scene.mRootNode;
  skeleton.name = root != nullptr && root->mName.length > 0 ? toString(root->mName) : "skeleton";
  std::unordered_set<std::string> taken;
  int unnamed = 0;
  int renamed = 0;
  int sheared = 0;
  std::string firstRenamed;

  // Explicit stack instead of recursion: a hostile file may nest nodes deeply. Children are pushed in reverse
  // so they come out in file order.
  std::vector<std::pair<const aiNode*, int>> stack;
  if (root != nullptr) stack.emplace_back(root, kNoParent);
  while (!stack.empty()) {
    const auto [node, parent] = stack.back();
    stack.pop_back();
    const std::string original = toString(node->mName);
    std::string name = original;
    if (name.empty()) {
      name = "node" + std::to_string(skeleton.jointCount());
      ++unnamed;
    }
    std::string unique = uniqueName(name, taken);
    if (unique != name) {
      if (renamed == 0) firstRenamed = "'" + name + "' → '" + unique + "'";
      ++renamed;
    }
    const Mat4 matrix = toMat4(node->mTransformation);
    if (!matrix.allFinite()) {
      return makeError(ErrorCode::kInvalidData,
                       "expected a finite transformation for node '" + name + "', found NaN or infinity",
                       context.path, "node '" + name + "'");
    }
    float shear = 0.0f;
    const Transform rest = Transform::fromMatrix(matrix, &shear);
    const float size = std::max(1.0f, matrix.topLeftCorner<3, 3>().cwiseAbs().maxCoeff());
    if (shear > kShearTolerance * size) ++sheared;

    taken.insert(unique);
    const int joint = skeleton.addJoint(unique, parent, rest);
    context.nodes.jointOfNode.emplace(node, joint);
    if (!original.empty()) context.nodes.jointOfOriginalName.emplace(original, joint);
    context.nodes.nodeOfJoint.push_back(node);
    for (unsigned child = node->mNumChildren; child-- > 0;) {
      if (node->mChildren[child] != nullptr) stack.emplace_back(node->mChildren[child], joint);
    }
  }

  if (unnamed > 0) {
    context.warn("gave names to " + std::to_string(unnamed) + " unnamed nodes (nodeN, N = joint index)");
  }
  if (renamed > 0) {
    context.warn("renamed " + std::to_string(renamed) + " nodes whose names were already taken, first " +
                 firstRenamed + "; bones and animation channels with such a name bind to the first node");
  }
  if (sheared > 0) {
    context.warn("dropped the shear of " + std::to_string(sheared) +
                 " node transformations, which TRS joints cannot represent");
  }
  context.character.skeletons.push_back(std::move(skeleton));
  return {};
}

}  // namespace rigforge::assimp_detail
