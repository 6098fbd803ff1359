#include "rigforge/armature/chain_extraction.hpp"

#include <string_view>

#include "name_tokens.hpp"
#include "rigforge/armature/name_profile.hpp"

namespace rigforge {

namespace {

using armature_detail::hasToken;
using armature_detail::nameTokens;

const std::vector<std::string_view> kHelperWords = {
    "ik", "pole", "ctrl", "control", "controller", "twist", "roll", "helper", "target", "locator", "aux"};
const std::vector<std::string_view> kEndWords = {"end", "nub", "tip", "site"};
const std::vector<std::string_view> kFaceWords = {
    "eye",   "eyes",  "brow",   "eyebrow", "lid",   "eyelid", "lash", "lip",  "lips", "jaw",
    "mouth", "cheek", "tongue", "teeth",   "tooth", "nose",   "ear",  "ears", "chin", "nostril"};
const std::vector<std::string_view> kKeyWords = {"knee", "elbow", "ankle", "wrist"};

bool isKeyName(std::string_view name) {
  if (hasToken(name, kHelperWords)) return false;
  if (hasToken(name, kKeyWords)) return true;
  const std::optional<CanonicalJoint> canonical = guessCanonicalJoint(name);
  return canonical && isKeyJoint(*canonical);
}

bool isEndSiteName(std::string_view name) {
  const std::vector<std::string> tokens = nameTokens(name);
  if (tokens.empty()) return false;
  const std::string& last = tokens.back();
  for (std::string_view word : kEndWords) {
    if (last == word) return true;
  }
  return false;
}

}  // namespace

const char* toString(JointRole role) {
  switch (role) {
    case JointRole::kChain:
      return "chain";
    case JointRole::kHelper:
      return "helper";
    case JointRole::kEndSite:
      return "end site";
    case JointRole::kStub:
      return "stub";
    case JointRole::kRootHelper:
      return "root helper";
  }
  return "?";
}

int LimbSet::find(LimbLabel label) const {
  for (size_t i = 0; i < limbs.size(); ++i) {
    if (limbs[i].label == label) return static_cast<int>(i);
  }
  return -1;
}

LimbSet extractLimbs(const Skeleton& skeleton, const JointUsage& usage,
                     const ChainExtractionOptions& options) {
  const int count = skeleton.jointCount();
  const auto at = [](int i) { return static_cast<size_t>(i); };
  std::vector<std::vector<int>> children(at(count));
  for (int j = 0; j < count; ++j) {
    if (skeleton.parents[at(j)] != kNoParent) children[at(skeleton.parents[at(j)])].push_back(j);
  }
  std::vector<bool> helper(at(count)), endSite(at(count)), face(at(count));
  for (int j = 0; j < count; ++j) {
    const std::string& name = skeleton.jointNames[at(j)];
    const bool key = isKeyName(name);
    helper[at(j)] = !key && (hasToken(name, kHelperWords) || usage.unused(j));
    endSite[at(j)] = children[at(j)].empty() && isEndSiteName(name);
    face[at(j)] = !key && hasToken(name, kFaceWords);
  }

  LimbSet set;
  set.roles.assign(at(count), JointRole::kChain);
  set.limbOfJoint.assign(at(count), -1);
  // Bottom-up (children have larger indices): a subtree is set aside when every joint in it is.
  for (int j = count - 1; j >= 0; --j) {
    bool allHelpers = helper[at(j)] || endSite[at(j)];
    bool allStubs = face[at(j)] || endSite[at(j)];
    for (int c : children[at(j)]) {
      const JointRole role = set.roles[at(c)];
      allHelpers = allHelpers && (role == JointRole::kHelper || role == JointRole::kEndSite);
      allStubs = allStubs && role != JointRole::kChain;
    }
    if (endSite[at(j)]) {
      set.roles[at(j)] = JointRole::kEndSite;
    } else if (allHelpers && !options.keepHelpers) {
      set.roles[at(j)] = JointRole::kHelper;
    } else if (allStubs && !options.keepStubs) {
      set.roles[at(j)] = JointRole::kStub;
    }
  }
  // Bottom-up marking sets aside whole subtrees, so counting chain children is enough to find branches.
  // Stubs make no limb but still end the chain they hang from (the neck ends where the face starts, so a
  // ponytail beside the face is a limb of its own).
  std::vector<int> significantCount(at(count), 0);
  std::vector<int> stubCount(at(count), 0);
  for (int j = 0; j < count; ++j) {
    const int parent = skeleton.parents[at(j)];
    if (parent == kNoParent) continue;
    if (set.roles[at(j)] == JointRole::kChain) ++significantCount[at(parent)];
    if (set.roles[at(j)] == JointRole::kStub) ++stubCount[at(parent)];
  }
  // Helpers above the real root: skipped while they lead to exactly one significant child.
  if (options.trimRootHelpers) {
    for (int j = 0; j < count; ++j) {
      const int parent = skeleton.parents[at(j)];
      const bool topOfChain = parent == kNoParent || set.roles[at(parent)] == JointRole::kRootHelper;
      const bool helperLike = hasToken(skeleton.jointNames[at(j)], kHelperWords) || usage.unused(j);
      if (topOfChain && set.roles[at(j)] == JointRole::kChain && helperLike && significantCount[at(j)] == 1 &&
          stubCount[at(j)] == 0) {
        set.roles[at(j)] = JointRole::kRootHelper;
      }
    }
  }

  for (int j = 0; j < count; ++j) {
    if (set.roles[at(j)] != JointRole::kChain) continue;
    const int parent = skeleton.parents[at(j)];
    const bool continues = parent != kNoParent && set.roles[at(parent)] == JointRole::kChain &&
                           significantCount[at(parent)] == 1 && stubCount[at(parent)] == 0;
    if (continues) {
      const int limb = set.limbOfJoint[at(parent)];
      set.limbs[at(limb)].joints.push_back(j);
      set.limbOfJoint[at(j)] = limb;
      continue;
    }
    Limb limb;
    limb.name = skeleton.jointNames[at(j)];
    limb.joints.push_back(j);
    limb.parentLimb = parent != kNoParent ? set.limbOfJoint[at(parent)] : -1;
    set.limbOfJoint[at(j)] = static_cast<int>(set.limbs.size());
    set.limbs.push_back(std::move(limb));
  }
  // End sites: the tip of the limb whose effector they hang from, or its effector when asked.
  for (int j = 0; j < count; ++j) {
    const int parent = skeleton.parents[at(j)];
    if (set.roles[at(j)] != JointRole::kEndSite || parent == kNoParent) continue;
    const int limbIndex = set.limbOfJoint[at(parent)];
    if (limbIndex < 0) continue;
    Limb& limb = set.limbs[at(limbIndex)];
    if (limb.effector() != parent || limb.tip >= 0 || significantCount[at(parent)] != 0) continue;
    if (options.endSitesInChains) {
      limb.joints.push_back(j);
      set.roles[at(j)] = JointRole::kChain;
      set.limbOfJoint[at(j)] = limbIndex;
    } else {
      limb.tip = j;
    }
  }
  return set;
}

}  // namespace rigforge
