#include "foot_contact_markers.hpp"

#include "rigforge/retarget/clip_foot_contacts.hpp"

namespace rigforge::cli {

namespace {

const Vec4 kLeftFootColor(1.0f, 0.25f, 0.75f, 1.0f);  // display RGBA: magenta
const Vec4 kRightFootColor(0.2f, 0.9f, 0.45f, 1.0f);  // display RGBA: green

}  // namespace

Result<std::vector<JointMarkerSpan>> footContactMarkers(const Character& character, const std::string& clip) {
  std::vector<JointMarkerSpan> markers;
  if (character.clips.empty() || character.skeletons.empty()) return markers;
  const int clipIndex = clip.empty() ? 0 : character.findClip(clip);
  if (clipIndex < 0) {
    return makeError(ErrorCode::kUsage, "expected a clip named \"" + clip + "\", found none",
                     character.source.file, "--clip");
  }
  if (character.clips[clipIndex].skeleton != 0) return markers;
  Result<ClipFootContacts> contacts = clipFootContacts(character, clipIndex);
  if (!contacts) return contacts.error();
  const float radius = 0.025f * contacts->height;
  for (const FootContactSpan& span : contacts->spans) {
    markers.push_back({span.joint, span.start, span.end, radius,
                       span.leg == LimbLabel::kLegL ? kLeftFootColor : kRightFootColor});
  }
  return markers;
}

}  // namespace rigforge::cli
