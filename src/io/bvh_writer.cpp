#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <unordered_set>
#include <vector>

#include "bvh_euler.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/io/bvh.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"

namespace rigforge {

namespace {

constexpr float kAnimatedTranslation =
    1e-6f;  // metres: a translation further than this from rest is animated
constexpr long long kMaxFrames = 10'000'000;

// How each joint of the skeleton appears in the file.
struct JointLayout {
  std::string name;        // as written: whitespace, braces and comment characters replaced, unique
  bool endSite = false;    // written as `End Site` (a leaf "*_End" joint without animation)
  bool positions = false;  // has Xposition Yposition Zposition channels
  std::vector<int> children;
};

// The sampled motion: local transforms of every joint in every frame.
struct SampledMotion {
  int frameCount = 1;
  double frameTime = 1.0 / 30.0;  // seconds
  std::vector<Transform> local;   // frameCount × jointCount, translations with ancestor scale baked in
  std::vector<Vec3> restOffsets;  // per joint: rest translation with ancestor scale baked in, metres
};

// BVH has no scale: bakes each joint's ancestors' scale into its translation (exact for uniform scale, the
// mean factor for non-uniform scale), so joint positions survive. `local` is one pose in skeleton order.
void bakeAncestorScale(const Skeleton& skeleton, Transform* local) {
  const int joints = skeleton.jointCount();
  std::vector<float> factor(static_cast<std::size_t>(joints), 1.0f);
  for (int j = 0; j < joints; ++j) {
    const int parent = skeleton.parents[j];
    if (parent == kNoParent) continue;
    factor[j] = factor[parent] * local[parent].scale.mean();
    local[j].translation *= factor[j];
  }
}

bool hasKeys(const AnimationClip* clip, int joint) {
  if (clip == nullptr) return false;
  const JointTracks* tracks = clip->findTracks(joint);
  return tracks != nullptr &&
         (!tracks->translation.empty() || !tracks->rotation.empty() || !tracks->scale.empty());
}

std::string sanitizedName(const std::string& name, int joint) {
  std::string out;
  for (const char c : name) {
    const bool bad =
        c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '{' || c == '}' || c == '#' || c == '/';
    out += bad ? '_' : c;
  }
  return out.empty() ? "joint" + std::to_string(joint) : out;
}

std::vector<JointLayout> layoutJoints(const Skeleton& skeleton, const AnimationClip* clip) {
  const int count = skeleton.jointCount();
  std::vector<JointLayout> layout(static_cast<std::size_t>(count));
  std::unordered_set<std::string> taken;
  for (int j = 0; j < count; ++j) {
    std::string name = sanitizedName(skeleton.jointNames[j], j);
    const std::string base = name;
    for (int n = 2; taken.count(name) != 0; ++n) name = base + "_" + std::to_string(n);
    taken.insert(name);
    layout[j].name = name;
    if (skeleton.parents[j] != kNoParent) layout[skeleton.parents[j]].children.push_back(j);
  }
  for (int j = 0; j < count; ++j) {
    const std::string& name = skeleton.jointNames[j];
    layout[j].endSite = skeleton.parents[j] != kNoParent && layout[j].children.empty() && name.size() > 4 &&
                        name.ends_with("_End") && !hasKeys(clip, j);
  }
  return layout;
}

// Mean key spacing of the clip's densest track, in seconds (0 without two keys). For the uniformly keyed
// clips of mocap files this is exactly the frame time, where a median of float differences is not.
double keySpacing(const AnimationClip* clip) {
  if (clip == nullptr) return 0.0;
  const std::vector<float>* densest = nullptr;
  for (const JointTracks& tracks : clip->tracks) {
    for (const std::vector<float>* times :
         {&tracks.translation.times, &tracks.rotation.times, &tracks.scale.times}) {
      if (densest == nullptr || times->size() > densest->size()) densest = times;
    }
  }
  if (densest == nullptr || densest->size() < 2) return 0.0;
  return (static_cast<double>(densest->back()) - densest->front()) / static_cast<double>(densest->size() - 1);
}

Result<SampledMotion> sampleMotion(const Skeleton& skeleton, const AnimationClip* clip,
                                   const BvhWriteOptions& options) {
  SampledMotion motion;
  const int joints = skeleton.jointCount();
  double fps = options.fps > 0.0f ? options.fps : 1.0 / keySpacing(clip);
  if (!(fps > 0.0) || !std::isfinite(fps)) fps = 30.0;
  motion.frameTime = 1.0 / fps;
  const double start = clip != nullptr ? clip->startTime() : 0.0;
  const double duration = clip != nullptr ? clip->duration() : 0.0;
  const double frames = std::floor(duration * fps + 0.01) + 1.0;
  if (!(frames <= static_cast<double>(kMaxFrames))) {
    return makeError(ErrorCode::kUsage, "expected at most " + std::to_string(kMaxFrames) +
                                            " BVH frames, found " + std::to_string(frames) +
                                            " (clip duration × fps)");
  }
  motion.frameCount = static_cast<int>(frames);
  motion.local.resize(static_cast<std::size_t>(motion.frameCount) * static_cast<std::size_t>(joints));
  Pose pose = Pose::rest(skeleton);
  bakeAncestorScale(skeleton, pose.local.data());
  for (const Transform& rest : pose.local) motion.restOffsets.push_back(rest.translation);
  if (clip == nullptr) {
    std::copy(pose.local.begin(), pose.local.end(), motion.local.begin());
    return motion;
  }
  ClipSampler sampler(skeleton, *clip);
  for (int f = 0; f < motion.frameCount; ++f) {
    Transform* frame = motion.local.data() + static_cast<std::ptrdiff_t>(f) * joints;
    sampler.sample(static_cast<float>(start + f * motion.frameTime), pose);
    std::copy(pose.local.begin(), pose.local.end(), frame);
    bakeAncestorScale(skeleton, frame);
  }
  return motion;
}

void markTranslatedJoints(const Skeleton& skeleton, const SampledMotion& motion,
                          std::vector<JointLayout>& layout) {
  const int joints = skeleton.jointCount();
  for (int j = 0; j < joints; ++j) {
    if (skeleton.parents[j] == kNoParent) {
      layout[j].positions = true;
      continue;
    }
    for (int f = 0; f < motion.frameCount && !layout[j].positions; ++f) {
      const Vec3& t = motion.local[static_cast<std::size_t>(f) * joints + j].translation;
      layout[j].positions = (t - motion.restOffsets[j]).cwiseAbs().maxCoeff() > kAnimatedTranslation;
    }
    // An End Site has a fixed OFFSET: one that moves (under an ancestor's animated scale) stays a joint.
    if (layout[j].positions) layout[j].endSite = false;
  }
}

// Appends a float in its shortest exact form (finite input; non-finite values are written as 0).
void appendNumber(std::string& out, float value) {
  if (!std::isfinite(value)) value = 0.0f;
  if (value == 0.0f) value = 0.0f;  // no "-0"
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void appendVector(std::string& out, const Vec3& v, float scale) {
  for (int axis = 0; axis < 3; ++axis) {
    out += ' ';
    appendNumber(out, v[axis] * scale);
  }
}

// Writes the hierarchy depth first; `order` receives the joints that have channels, in file order.
void writeHierarchy(const Skeleton& skeleton, const std::vector<JointLayout>& layout,
                    const std::vector<Vec3>& restOffsets, const bvh::AxisOrder& axes, float unitsPerMetre,
                    std::string& out, std::vector<int>& order) {
  static constexpr const char* kAxis[3] = {"X", "Y", "Z"};
  std::string rotationChannels;
  for (const int axis : axes) rotationChannels += std::string(" ") + kAxis[axis] + "rotation";
  // Explicit stack of (joint, stage): stage 0 opens the block, 1 closes it.
  std::vector<std::pair<int, int>> stack;
  for (int j = skeleton.jointCount() - 1; j >= 0; --j) {
    if (skeleton.parents[j] == kNoParent) stack.emplace_back(j, 0);
  }
  int depth = 0;
  out += "HIERARCHY\n";
  while (!stack.empty()) {
    const auto [joint, stage] = stack.back();
    stack.pop_back();
    const JointLayout& entry = layout[joint];
    if (stage == 1) {
      --depth;
      out.append(depth, '\t');
      out += "}\n";
      continue;
    }
    out.append(depth, '\t');
    if (entry.endSite) {
      out += "End Site\n";
    } else {
      out += skeleton.parents[joint] == kNoParent ? "ROOT " : "JOINT ";
      out += entry.name + "\n";
    }
    out.append(depth, '\t');
    out += "{\n";
    ++depth;
    out.append(depth, '\t');
    out += "OFFSET";
    appendVector(out, restOffsets[joint], unitsPerMetre);
    out += '\n';
    if (!entry.endSite) {
      out.append(depth, '\t');
      out += entry.positions ? "CHANNELS 6 Xposition Yposition Zposition" : "CHANNELS 3";
      out += rotationChannels + "\n";
      order.push_back(joint);
    }
    stack.emplace_back(joint, 1);
    for (auto child = entry.children.rbegin(); child != entry.children.rend(); ++child)
      stack.emplace_back(*child, 0);
  }
}

void writeMotion(const Skeleton& skeleton, const std::vector<JointLayout>& layout,
                 const std::vector<int>& order, const bvh::AxisOrder& axes, const SampledMotion& motion,
                 float unitsPerMetre, std::string& out) {
  const int joints = skeleton.jointCount();
  char frameTime[40];
  std::snprintf(frameTime, sizeof frameTime, "%.9g", motion.frameTime);
  out += "MOTION\nFrames: " + std::to_string(motion.frameCount) + "\nFrame Time: " + frameTime + "\n";
  std::vector<std::array<float, 3>> previous(static_cast<std::size_t>(joints), {0.0f, 0.0f, 0.0f});
  for (int f = 0; f < motion.frameCount; ++f) {
    bool first = true;
    for (const int joint : order) {
      const Transform& local = motion.local[static_cast<std::size_t>(f) * joints + joint];
      if (layout[joint].positions) {
        for (int axis = 0; axis < 3; ++axis) {
          if (!first) out += ' ';
          first = false;
          appendNumber(out, local.translation[axis] * unitsPerMetre);
        }
      }
      const std::array<float, 3> angles =
          bvh::quatToEuler(axes, local.rotation, f > 0 ? &previous[joint] : nullptr);
      previous[joint] = angles;
      for (const float angle : angles) {
        if (!first) out += ' ';
        first = false;
        appendNumber(out, angle);
      }
    }
    out += '\n';
  }
}

}  // namespace

Result<std::string> bvhToText(const Character& character, const BvhWriteOptions& options) {
  if (options.skeleton < 0 || options.skeleton >= static_cast<int>(character.skeletons.size())) {
    return makeError(ErrorCode::kUsage, "expected a skeleton index below " +
                                            std::to_string(character.skeletons.size()) + ", found " +
                                            std::to_string(options.skeleton));
  }
  const Skeleton& skeleton = character.skeletons[options.skeleton];
  if (skeleton.empty()) return makeError(ErrorCode::kUsage, "expected a skeleton with joints, found none");
  if (Status s = skeleton.validate(); !s) return s.error();
  const AnimationClip* clip = nullptr;
  if (options.clip != -1) {
    if (options.clip < 0 || options.clip >= static_cast<int>(character.clips.size())) {
      return makeError(ErrorCode::kUsage, "expected a clip index below " +
                                              std::to_string(character.clips.size()) + " or -1, found " +
                                              std::to_string(options.clip));
    }
    clip = &character.clips[options.clip];
    if (clip->skeleton != options.skeleton) {
      return makeError(ErrorCode::kUsage, "expected a clip of skeleton " + std::to_string(options.skeleton) +
                                              ", found clip '" + clip->name + "' of skeleton " +
                                              std::to_string(clip->skeleton));
    }
    if (Status s = clip->validate(skeleton.jointCount()); !s) return s.error();
  }
  bvh::AxisOrder axes{};
  if (!bvh::parseAxisOrder(options.rotationOrder, &axes)) {
    return makeError(ErrorCode::kUsage, "expected a rotation order made of X, Y and Z (e.g. ZXY), found '" +
                                            options.rotationOrder + "'");
  }
  if (!(options.unitsPerMetre > 0.0f) || !std::isfinite(options.unitsPerMetre)) {
    return makeError(ErrorCode::kUsage,
                     "expected a positive unitsPerMetre, found " + std::to_string(options.unitsPerMetre));
  }
  if (!(options.fps >= 0.0f) || !std::isfinite(options.fps)) {
    return makeError(ErrorCode::kUsage, "expected fps >= 0, found " + std::to_string(options.fps));
  }
  std::vector<JointLayout> layout = layoutJoints(skeleton, clip);
  Result<SampledMotion> motion = sampleMotion(skeleton, clip, options);
  if (!motion) return motion.error();
  markTranslatedJoints(skeleton, *motion, layout);

  std::string out;
  out.reserve(4096 + static_cast<std::size_t>(motion->frameCount) * skeleton.jointCount() * 40);
  std::vector<int> order;
  writeHierarchy(skeleton, layout, motion->restOffsets, axes, options.unitsPerMetre, out, order);
  writeMotion(skeleton, layout, order, axes, *motion, options.unitsPerMetre, out);
  return out;
}

Status saveBvh(const Character& character, const std::string& path, const BvhWriteOptions& options) {
  Result<std::string> text = bvhToText(character, options);
  if (!text) {
    Error error = text.error();
    error.file = path;
    return error;
  }
  return writeFileAtomically(path, *text);
}

}  // namespace rigforge
