#include <algorithm>
#include <limits>

#include "retargeter_run_context.hpp"
#include "rigforge/retarget/foot_contacts.hpp"
#include "rigforge/retarget/retargeter.hpp"

namespace rigforge {

namespace {

// The source's floor height: the median of its feet's lowest joints over the frames they are planted in
// (`feet`, `footLowest` frames × feet), else the floor under the lowest foot joints of every frame
// (`lowest`, estimateFloorHeight); 0 without feet.
float sourceFloorHeight(const std::vector<FootContactTrack>& feet, std::span<const float> footLowest,
                        std::span<const float> lowest) {
  if (feet.empty()) return 0.0f;
  std::vector<float> planted;
  for (size_t k = 0; k < feet.size(); ++k) {
    for (size_t f = 0; f < feet[k].contact.size(); ++f) {
      if (feet[k].contact[f]) planted.push_back(footLowest[f * feet.size() + k]);
    }
  }
  if (planted.empty()) return estimateFloorHeight(lowest);
  std::nth_element(planted.begin(), planted.begin() + static_cast<std::ptrdiff_t>(planted.size() / 2),
                   planted.end());
  return planted[planted.size() / 2];
}

// Moves `goal` along `up` towards height `height` by `weight` (0 keeps it, 1 puts it there).
void holdAtHeight(Vec3& goal, const Vec3& up, float height, float weight) {
  if (weight > 0.0f) goal += weight * (height - goal.dot(up)) * up;
}

}  // namespace

// The floor: for a target with a skin, the source's (its feet's lowest joints over the clip) maps onto the
// target's lowest foot joint at rest, and the body is raised where it would go through the target's floor
// (its soles at rest). A bare skeleton has no soles and its rest pose may hang anywhere: it keeps the
// source's heights, scaled, and its floor is the source's. Either way the body is raised off the floor.
// Contacts on the source's feet (detected even when they are not pinned, so that sliding is reported
// either way); the source's floor is where its feet stand in them.
void Retargeter::mapFloor(RunContext& context, RetargetRecord& record) const {
  const size_t frames = context.frames, nc = context.nc, nf = context.nf;
  std::vector<Vec3> ankles(frames);
  for (size_t k = 0; k < nf; ++k) {
    for (size_t f = 0; f < frames; ++f) ankles[f] = context.sourceAnkles[f * nf + k];
    record.feet.push_back(
        detectFootContacts(ankles, context.times, context.sourceUp, sourceHeight_, options_.contacts));
  }
  context.sourceFloor = sourceFloorHeight(record.feet, context.sourceFootLowest, context.sourceLowest);
  const bool mapFloor = nf > 0 && options_.contacts.mapFloor && hull_.fromSkin;
  const float offset = mapFloor ? targetJointFloor_ - rootScale_ * context.sourceFloor : 0.0f;
  record.floorHeight = mapFloor ? hull_.floor : context.sourceFloor * rootScale_;
  for (size_t f = 0; f < frames; ++f) {
    if (options_.contacts.mapFloor && nf > 0)
      record.lifts[f] = std::max(0.0f, record.floorHeight - (context.bodyLowest[f] + offset));
    const Vec3 shift = (offset + record.lifts[f]) * context.targetUp;
    raisePelvis(context.imitated.translations[f], shift);
    for (size_t c = 0; c < nc; ++c) {
      record.freeTargets[f * nc + c] += shift;
      context.chainRoots[f * nc + c] += shift;
    }
    for (size_t k = 0; k < nf; ++k) record.sourceAnkles[f * nf + k] += offset * context.targetUp;
  }
}

// The goals of every chain start as its free targets; a foot's are pinned where the source's foot is
// planted, held on the floor, kept above it, and given way along the leg where the pin is out of reach.
void Retargeter::pinFeet(RunContext& context, RetargetRecord& record) const {
  const size_t frames = context.frames, nc = context.nc, nf = context.nf;
  const Vec3& up = context.targetUp;
  std::copy(record.freeTargets.begin(), record.freeTargets.end(), record.goals.begin());
  std::vector<Vec3> footGoals(frames);
  for (size_t k = 0; k < nf; ++k) {
    const RetargetFoot& foot = feet_[k];
    const FootContactTrack& track = record.feet[k];
    const size_t c = static_cast<size_t>(foot.chain);
    for (size_t f = 0; f < frames; ++f) footGoals[f] = record.goals[f * nc + c];
    if (options_.contacts.enabled) {
      pinFootTargets(track, footGoals);
      // A planted foot stands on the floor (its lowest point on it); around a contact it leaves the floor as
      // the source's foot does.
      for (size_t f = 0; f < frames; ++f) {
        const float lift =
            track.contact[f]
                ? 0.0f
                : std::max(0.0f, context.sourceFootLowest[f * nf + k] - context.sourceFloor) * rootScale_;
        holdAtHeight(footGoals[f], up, record.floorHeight + lift + context.clearance[f * nf + k],
                     track.weight[f]);
      }
    }
    for (size_t f = 0; f < frames; ++f) {
      if (options_.contacts.enabled && options_.contacts.clampToFloor)
        clampAboveFloor(footGoals[f], up, record.floorHeight, context.clearance[f * nf + k]);
      // A pin the leg cannot reach (the body moved on while the source foot stayed down) gives way along
      // the line to the hip instead of leaving the foot short of its goal.
      const Vec3& hip = context.chainRoots[f * nc + c];
      const float reach =
          std::max(0.999f * chains_[c].targetLength, (record.freeTargets[f * nc + c] - hip).norm());
      if (options_.contacts.enabled && track.weight[f] > 0.0f && (footGoals[f] - hip).norm() > reach)
        footGoals[f] = hip + (footGoals[f] - hip).normalized() * reach;
      record.goals[f * nc + c] = footGoals[f];
    }
  }
}

// Hands resting on the floor (the source's hand within contact height of the source's floor) are held
// there; the pins are made of the free targets and applied in solveFrame, where arm goals follow the spine.
void Retargeter::pinHands(RunContext& context, RetargetRecord& record) const {
  const size_t frames = context.frames, nc = context.nc, nh = context.nh;
  std::vector<Vec3> handPoints(frames);
  std::vector<Vec3> pins(frames);
  for (size_t k = 0; k < nh; ++k) {
    for (size_t f = 0; f < frames; ++f) handPoints[f] = context.sourceHandLowest[f * nh + k];
    FootContactTrack track = detectFootContacts(handPoints, context.times, context.sourceUp, sourceHeight_,
                                                options_.contacts, context.sourceFloor);
    const size_t c = static_cast<size_t>(hands_[k].chain);
    for (size_t f = 0; f < frames; ++f) pins[f] = record.freeTargets[f * nc + c];
    pinFootTargets(track, pins);
    for (size_t f = 0; f < frames; ++f) {
      const float lift =
          std::max(0.0f, handPoints[f].dot(context.sourceUp) - context.sourceFloor) * rootScale_;
      holdAtHeight(pins[f], context.targetUp, record.floorHeight + lift + context.handClearance[f * nh + k],
                   track.weight[f]);
      context.handPins[f * nh + k] = pins[f];
    }
    record.hands.push_back(std::move(track));
  }
}

}  // namespace rigforge
