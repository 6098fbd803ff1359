#include "rigforge/render/contact_sheet.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

#include "bitmap_font.hpp"
#include "rigforge/render/character_scene.hpp"
#include "rigforge/render/offscreen_target.hpp"
#include "rigforge/render/renderer.hpp"

namespace rigforge {

namespace {

constexpr int kDefaultFrameCount = 12;
constexpr int kMaxCellSide = 4096;    // pixels
constexpr int kMaxSheetSide = 32768;  // pixels
constexpr float kDefaultFps = 30.0f;  // for clips whose key spacing gives no rate
constexpr std::uint32_t kLabelColor = 0xF2F2F2FF;
constexpr std::uint32_t kLabelBackground = 0x202226FF;
constexpr std::uint32_t kCellBorder = 0x0B0C0EFF;

// Bone colours of the first, second, … subject so that side-by-side cells are told apart at a glance.
const Vec4 kSubjectBoneColors[] = {Vec4(0.95f, 0.85f, 0.35f, 1.0f), Vec4(0.35f, 0.85f, 0.95f, 1.0f),
                                   Vec4(0.95f, 0.45f, 0.85f, 1.0f)};

Error badFrames(std::string_view text, int frameCount) {
  return makeError(ErrorCode::kUsage,
                   "expected frames as a, a:b or a:b:step with 0 ≤ a ≤ b ≤ " +
                       std::to_string(frameCount - 1) + " and step ≥ 1, found \"" + std::string(text) + "\"",
                   {}, "--frames");
}

// The clip's frame rate and frame count for frame numbering (one frame for the rest pose).
struct ClipTiming {
  int clip = -1;
  float start = 0.0f;  // seconds
  float fps = kDefaultFps;
  int frameCount = 1;
};

Result<ClipTiming> timingOf(const Character& character, const std::string& clipName) {
  ClipTiming timing;
  if (!clipName.empty()) {
    timing.clip = character.findClip(clipName);
    if (timing.clip < 0) {
      std::string names;
      for (const AnimationClip& clip : character.clips) names += (names.empty() ? "" : ", ") + clip.name;
      return makeError(ErrorCode::kUsage,
                       "expected a clip named \"" + clipName + "\", found " +
                           (names.empty() ? std::string("no clips") : "only " + names),
                       character.source.file, "--clip");
    }
  } else if (!character.clips.empty()) {
    timing.clip = 0;
  }
  if (timing.clip < 0) return timing;
  const AnimationClip& clip = character.clips[timing.clip];
  timing.start = clip.startTime();
  const float fps = clip.estimatedFps();
  timing.fps = fps > 0.0f && std::isfinite(fps) ? fps : kDefaultFps;
  timing.frameCount = static_cast<int>(std::floor(clip.duration() * timing.fps + 0.5f)) + 1;
  return timing;
}

// A grid that covers the figures' floor area with some room, in round metres, at height `floor`.
GroundGrid gridAround(const Eigen::AlignedBox3f& bounds, float floor) {
  GroundGrid grid;
  const Vec3 sizes = bounds.sizes();
  const float reach = 0.5f * std::max({sizes.x(), sizes.z(), 0.5f * sizes.y(), 0.1f});
  grid.halfExtent = 1.4f * reach + 0.25f;
  grid.spacing = grid.halfExtent > 8.0f ? 2.0f : grid.halfExtent > 3.0f ? 1.0f : 0.5f;
  grid.centre = Vec3(std::round(bounds.center().x() / grid.spacing) * grid.spacing, floor,
                     std::round(bounds.center().z() / grid.spacing) * grid.spacing);
  grid.axisLength = std::max(0.25f, 0.5f * sizes.y());
  return grid;
}

// How far (a share of the figure's height over the frames drawn) a rest pose's floor may lie from the
// figure's lowest point and still be the floor its clip stands on.
constexpr float kRestFloorReach = 0.25f;

// The floor a character stands on: with meshes, the lowest vertex of its rest pose (the floor the retargeter
// puts planted feet on, so that a foot above it or through it shows), unless that lies farther than
// kRestFloorReach from the figure (`bounds`, over the frames drawn): a rest pose that hangs where a BVH's
// offsets put it (its hips at the origin) is not where its motion stands. Otherwise, and for a bare
// skeleton, y = 0, or lower where the figure reaches below.
float floorOf(const Character& character, const Eigen::AlignedBox3f& bounds) {
  const float drawn = std::min(0.0f, bounds.min().y());
  if (character.meshes.empty()) return drawn;
  Result<std::unique_ptr<CharacterPoser>> rest = CharacterPoser::create(character, {});
  if (!rest) return drawn;
  float lowest = std::numeric_limits<float>::max();
  for (const SceneMesh& mesh : (*rest)->pose(0.0f).meshes) {
    for (const Vec3& p : mesh.positions) {
      if (p.allFinite()) lowest = std::min(lowest, p.y());
    }
  }
  if (lowest == std::numeric_limits<float>::max()) return drawn;
  return std::abs(bounds.min().y() - lowest) <= kRestFloorReach * bounds.sizes().y() ? lowest : drawn;
}

void extend(Eigen::AlignedBox3f& box, const Scene& scene) {
  for (const SceneMesh& mesh : scene.meshes) {
    for (const Vec3& p : mesh.positions) {
      if (p.allFinite()) box.extend(p);
    }
  }
  for (const SceneSkeleton& skeleton : scene.skeletons) {
    for (size_t joint = 0; joint < skeleton.jointPositions.size(); ++joint) {
      const bool hidden = joint < skeleton.hidden.size() && skeleton.hidden[joint] != 0;
      if (!hidden && skeleton.jointPositions[joint].allFinite()) box.extend(skeleton.jointPositions[joint]);
    }
  }
}

// Moves everything of `scene` up by `height` metres.
void raise(Scene& scene, float height) {
  if (height == 0.0f) return;
  const Vec3 lift(0.0f, height, 0.0f);
  for (SceneMesh& mesh : scene.meshes) {
    for (Vec3& p : mesh.positions) p += lift;
  }
  for (SceneSkeleton& skeleton : scene.skeletons) {
    for (Vec3& p : skeleton.jointPositions) p += lift;
  }
  for (SceneMarker& marker : scene.markers) marker.position += lift;
  for (SceneLines& lines : scene.lines) {
    for (Vec3& p : lines.segments) p += lift;
  }
}

// Adds a ball for every marker span of `subject` that covers `timeSeconds`, on its joint of skeleton 0.
void addMarkers(const SheetSubject& subject, float timeSeconds, Scene& scene) {
  if (scene.skeletons.empty()) return;
  const std::vector<Vec3>& joints = scene.skeletons.front().jointPositions;
  for (const JointMarkerSpan& span : subject.markers) {
    if (timeSeconds < span.start || timeSeconds > span.end) continue;
    if (span.joint < 0 || static_cast<size_t>(span.joint) >= joints.size()) continue;
    SceneMarker& marker = scene.markers.emplace_back();
    marker.position = joints[span.joint];
    marker.radius = span.radius;
    marker.color = span.color;
  }
}

void drawBorder(RgbaImage& cell) {
  const std::uint8_t color[4] = {kCellBorder >> 24, (kCellBorder >> 16) & 0xFF, (kCellBorder >> 8) & 0xFF,
                                 kCellBorder & 0xFF};
  for (int x = 0; x < cell.width; ++x) {
    std::copy_n(color, 4, cell.at(x, 0));
    std::copy_n(color, 4, cell.at(x, cell.height - 1));
  }
  for (int y = 0; y < cell.height; ++y) {
    std::copy_n(color, 4, cell.at(0, y));
    std::copy_n(color, 4, cell.at(cell.width - 1, y));
  }
}

}  // namespace

Result<FrameSelection> parseFrameSelection(std::string_view text, int frameCount) {
  const int last = std::max(frameCount, 1) - 1;
  if (text.empty()) {
    const int step = std::max(1, last / (kDefaultFrameCount - 1));
    return FrameSelection{0, std::min(last, step * (kDefaultFrameCount - 1)), step};
  }
  std::vector<int> fields;
  size_t begin = 0;
  while (true) {
    const size_t end = std::min(text.find(':', begin), text.size());
    const std::string_view field = text.substr(begin, end - begin);
    int value = 0;
    const auto [rest, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || error != std::errc() || rest != field.data() + field.size() || fields.size() == 3) {
      return badFrames(text, last + 1);
    }
    fields.push_back(value);
    if (end == text.size()) break;
    begin = end + 1;
  }
  FrameSelection selection;
  selection.first = fields[0];
  selection.last = fields.size() >= 2 ? fields[1] : fields[0];
  selection.step = fields.size() == 3
                       ? fields[2]
                       : std::max(1, (selection.last - selection.first) / (kDefaultFrameCount - 1));
  if (selection.first < 0 || selection.first > selection.last || selection.last > last ||
      selection.step < 1) {
    return badFrames(text, last + 1);
  }
  return selection;
}

Result<RgbaImage> renderContactSheet(std::span<const SheetSubject> subjects,
                                     const ContactSheetOptions& options) {
  if (subjects.empty()) return makeError(ErrorCode::kUsage, "expected a character to render, found none");
  if (options.cellWidth < 16 || options.cellHeight < 16 || options.cellWidth > kMaxCellSide ||
      options.cellHeight > kMaxCellSide) {
    return makeError(ErrorCode::kUsage,
                     "expected a cell size between 16×16 and 4096×4096 pixels, found " +
                         std::to_string(options.cellWidth) + "×" + std::to_string(options.cellHeight),
                     {}, "--size");
  }
  std::vector<ClipTiming> timings;
  std::vector<std::unique_ptr<CharacterPoser>> posers;
  for (size_t s = 0; s < subjects.size(); ++s) {
    const Character& character = *subjects[s].character;
    Result<ClipTiming> timing = timingOf(character, subjects[s].clip);
    if (!timing) return timing.error();
    CharacterSceneOptions sceneOptions;
    sceneOptions.clip = timing->clip;
    sceneOptions.weightsJoint = options.weightsJoint;
    sceneOptions.boneColor = kSubjectBoneColors[s % std::size(kSubjectBoneColors)];
    Result<std::unique_ptr<CharacterPoser>> poser = CharacterPoser::create(character, sceneOptions);
    if (!poser) return poser.error();
    if (character.meshes.empty() && character.skeletons.empty()) {
      return makeError(ErrorCode::kInvalidData, "expected a mesh or a skeleton to draw, found neither",
                       character.source.file);
    }
    timings.push_back(*timing);
    posers.push_back(std::move(*poser));
  }
  Result<FrameSelection> selection = parseFrameSelection(options.frames, timings[0].frameCount);
  if (!selection) return selection.error();
  std::vector<int> frames;
  for (int frame = selection->first; frame <= selection->last; frame += selection->step)
    frames.push_back(frame);

  const int subjectCount = static_cast<int>(subjects.size());
  const int columns = std::clamp(options.columns, 1, static_cast<int>(frames.size()));
  const int rows = (static_cast<int>(frames.size()) + columns - 1) / columns;
  const long sheetWidth = static_cast<long>(columns) * subjectCount * options.cellWidth;
  const long sheetHeight = static_cast<long>(rows) * options.cellHeight;
  if (sheetWidth > kMaxSheetSide || sheetHeight > kMaxSheetSide) {
    return makeError(ErrorCode::kUsage,
                     "expected a sheet of at most 32768×32768 pixels, found " + std::to_string(sheetWidth) +
                         "×" + std::to_string(sheetHeight) + " (" + std::to_string(frames.size()) +
                         " frames): pick fewer frames or smaller cells",
                     {}, "--frames");
  }

  const auto timeOf = [&](int subject, int frame) {
    return timings[subject].start + static_cast<float>(frame) / timings[0].fps;
  };
  // Each subject is drawn with its own floor at y = 0 (`lifts`), so that characters standing on different
  // floors (an origin at the hips, a BVH on y = 0) stand side by side on one grid.
  std::vector<Eigen::AlignedBox3f> subjectBounds(subjects.size());
  for (int frame : frames) {
    for (int s = 0; s < subjectCount; ++s) extend(subjectBounds[s], posers[s]->pose(timeOf(s, frame)));
  }
  std::vector<float> lifts(subjects.size(), 0.0f);
  Eigen::AlignedBox3f bounds;
  for (int s = 0; s < subjectCount; ++s) {
    if (subjectBounds[s].isEmpty()) continue;
    lifts[s] = -floorOf(*subjects[s].character, subjectBounds[s]);
    const Vec3 lift(0.0f, lifts[s], 0.0f);
    bounds.extend(Eigen::AlignedBox3f(subjectBounds[s].min() + lift, subjectBounds[s].max() + lift));
  }
  if (bounds.isEmpty()) bounds = Eigen::AlignedBox3f(Vec3(-0.5f, 0.0f, -0.5f), Vec3(0.5f, 1.0f, 0.5f));
  const GroundGrid grid = gridAround(bounds, 0.0f);
  Eigen::AlignedBox3f framed = bounds;
  framed.extend(Vec3(bounds.center().x(), 0.0f, bounds.center().z()));
  const Camera camera = frameBounds(
      options.view, framed, static_cast<float>(options.cellWidth) / options.cellHeight, grid.halfExtent);

  Result<std::unique_ptr<OffscreenTarget>> target =
      OffscreenTarget::create(options.cellWidth, options.cellHeight, options.samples);
  if (!target) return target.error();
  Result<std::unique_ptr<Renderer>> renderer = Renderer::create();
  if (!renderer) return renderer.error();

  RgbaImage sheet =
      RgbaImage::filled(static_cast<int>(sheetWidth), static_cast<int>(sheetHeight), kCellBorder);
  const int labelScale = options.cellHeight >= 192 ? 2 : 1;
  for (size_t i = 0; i < frames.size(); ++i) {
    const int row = static_cast<int>(i) / columns;
    const int column = static_cast<int>(i) % columns;
    for (int s = 0; s < subjectCount; ++s) {
      Scene scene = posers[s]->pose(timeOf(s, frames[i]));
      addMarkers(subjects[s], timeOf(s, frames[i]), scene);
      raise(scene, lifts[s]);
      scene.grid = grid;
      (*target)->bind();
      (*renderer)->draw(scene, camera, options.cellWidth, options.cellHeight);
      RgbaImage cell = (*target)->read();
      drawBorder(cell);
      drawText(cell, 3 * labelScale, 3 * labelScale, std::to_string(frames[i]), labelScale, kLabelColor,
               kLabelBackground);
      if (!subjects[s].label.empty()) {
        drawText(cell, 3 * labelScale, options.cellHeight - (kGlyphHeight + 3) * labelScale,
                 subjects[s].label, labelScale, kLabelColor, kLabelBackground);
      }
      sheet.paste(cell, (column * subjectCount + s) * options.cellWidth, row * options.cellHeight);
    }
  }
  return sheet;
}

}  // namespace rigforge
