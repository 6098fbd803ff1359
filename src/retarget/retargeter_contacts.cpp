#include <algorithm>
#include <cmath>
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

// How far a leg reaches: this share of its length, a little short of straight.
constexpr float kReach = 0.999f;

// The least distance to move a hip down along `up` so that a goal at `offset` from it (model space, metres)
// comes within `reach`; when no vertical move does, the move that brings it closest (the hip level with
// the goal along up). 0 when it is within reach already.
float dropToReach(const Vec3& offset, const Vec3& up, float reach) {
  const float squared = offset.squaredNorm();
  if (squared <= reach * reach) return 0.0f;
  const float below = -offset.dot(up);  // how far the goal is below the hip
  const float discriminant = below * below - (squared - reach * reach);
  return std::max(0.0f, discriminant >= 0.0f ? below - std::sqrt(discriminant) : below);
}

// Each frame's drop becomes the largest within `window` frames of it, then a moving average over the same
// window, so that the body eases down before a pin needs it and back up after.
void spreadDrops(std::vector<float>& drops, size_t window) {
  if (window == 0 || drops.empty()) return;
  const size_t n = drops.size();
  std::vector<float> widest(n);
  for (size_t f = 0; f < n; ++f) {
    const size_t begin = f >= window ? f - window : 0, end = std::min(n, f + window + 1);
    widest[f] = *std::max_element(drops.begin() + static_cast<std::ptrdiff_t>(begin),
                                  drops.begin() + static_cast<std::ptrdiff_t>(end));
  }
  for (size_t f = 0; f < n; ++f) {
    const size_t begin = f >= window ? f - window : 0, end = std::min(n, f + window + 1);
    float sum = 0.0f;
    for (size_t g = begin; g < end; ++g) sum += widest[g];
    drops[f] = sum / static_cast<float>(end - begin);
  }
}

// Moves `goal` along `up` towards height `height` by `weight` (0 keeps it, 1 puts it there).
void holdAtHeight(Vec3& goal, const Vec3& up, float height, float weight) {
  if (weight > 0.0f) goal += weight * (height - goal.dot(up)) * up;
}

}  // namespace

// The floor: for a target with a skin, the source's (its feet's lowest joints over the clip) maps onto the
// target's lowest foot joint at rest, and the body is raised where it would go through the target's floor
// (its soles at rest). A bare skeleton has no soles and its rest pose may hang anywhere: it keeps the
// source's heights, scaled, and its floor is the source's. Either way the body is raised off the floor, and
// lowered onto it while it rests there.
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
  const float offset = context.floorOffset =
      mapFloor ? targetJointFloor_ - rootScale_ * context.sourceFloor : 0.0f;
  record.floorHeight = mapFloor ? hull_.floor : context.sourceFloor * rootScale_;
  const bool lift = options_.contacts.mapFloor && nf > 0;
  // The body rests on the floor where the imitated body, put on the target's floor, sits, lies or kneels
  // within contact height of it and slowly: there it is lowered onto the floor as well as raised.
  record.body = detectFootContacts(context.restingPoints, context.times, context.targetUp, targetHeight_,
                                   options_.contacts, record.floorHeight - offset);
  for (size_t f = 0; f < frames; ++f) {
    if (lift) {
      const float depth = record.floorHeight - (context.bodyLowest[f] + offset);
      const float rest = options_.contacts.enabled ? record.body.weight[f] : 0.0f;
      record.lifts[f] = std::max(0.0f, depth) + rest * std::min(0.0f, depth);
    }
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
// planted, held on the floor and kept above it; the body is lowered where a pin is out of the leg's reach,
// and what is still out of reach gives way along the leg.
void Retargeter::pinFeet(RunContext& context, RetargetRecord& record) const {
  const size_t frames = context.frames, nc = context.nc, nf = context.nf;
  const Vec3& up = context.targetUp;
  std::copy(record.freeTargets.begin(), record.freeTargets.end(), record.goals.begin());
  std::vector<Vec3> footGoals(frames);
  for (size_t k = 0; k < nf; ++k) {
    const FootContactTrack& track = record.feet[k];
    const size_t c = static_cast<size_t>(feet_[k].chain);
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
      record.goals[f * nc + c] = footGoals[f];
    }
  }
  const ContactOptions& contacts = options_.contacts;
  if (contacts.enabled && contacts.lowerToReach && contacts.mapFloor) lowerToReach(context, record);
  if (!options_.contacts.enabled) return;
  // A pin the leg cannot reach even so (the body moved on while the source foot stayed down) gives way along
  // the line to the hip instead of leaving the foot short of its goal.
  for (size_t k = 0; k < nf; ++k) {
    const size_t c = static_cast<size_t>(feet_[k].chain);
    for (size_t f = 0; f < frames; ++f) {
      const Vec3& hip = context.chainRoots[f * nc + c];
      Vec3& goal = record.goals[f * nc + c];
      const float reach =
          std::max(kReach * chains_[c].targetLength, (record.freeTargets[f * nc + c] - hip).norm());
      if (record.feet[k].weight[f] > 0.0f && (goal - hip).norm() > reach)
        goal = hip + (goal - hip).normalized() * reach;
    }
  }
}

// The pelvis lowered, frame by frame, by the least that brings every pinned foot goal within its leg's
// reach (kReach of its length from the hip), weighted by the pin, spread over the pins' blend time so that
// the body does not drop in one frame, and never so far that the body goes through the floor. Chain roots,
// free targets and goals move with it (a pinned foot's goal by the part of it that is free, and no lower
// than the floor).
void Retargeter::lowerToReach(RunContext& context, RetargetRecord& record) const {
  const size_t frames = context.frames, nc = context.nc, nf = context.nf;
  const Vec3& up = context.targetUp;
  std::vector<float> drops(frames, 0.0f);
  for (size_t f = 0; f < frames; ++f) {
    for (size_t k = 0; k < nf; ++k) {
      const float weight = record.feet[k].weight[f];
      if (weight <= 0.0f) continue;
      const size_t c = static_cast<size_t>(feet_[k].chain);
      drops[f] =
          std::max(drops[f], weight * dropToReach(record.goals[f * nc + c] - context.chainRoots[f * nc + c],
                                                  up, kReach * chains_[c].targetLength));
    }
  }
  const float frameTime =
      frames > 1 ? (context.times.back() - context.times.front()) / static_cast<float>(frames - 1) : 0.0f;
  const size_t window =
      frameTime > 0.0f ? static_cast<size_t>(std::lround(options_.contacts.blendTime / frameTime)) : 0;
  spreadDrops(drops, window);
  for (size_t f = 0; f < frames; ++f) {
    const float room = context.bodyLowest[f] + context.floorOffset + record.lifts[f] - record.floorHeight;
    const float drop = std::clamp(drops[f], 0.0f, std::max(0.0f, room));
    if (drop <= 0.0f) continue;
    const Vec3 shift = -drop * up;
    record.lifts[f] -= drop;
    raisePelvis(context.imitated.translations[f], shift);
    for (size_t c = 0; c < nc; ++c) {
      context.chainRoots[f * nc + c] += shift;
      record.freeTargets[f * nc + c] += shift;
      const int foot = chains_[c].foot;
      if (foot < 0) {
        record.goals[f * nc + c] += shift;
        continue;
      }
      const size_t k = static_cast<size_t>(foot);
      record.goals[f * nc + c] += (1.0f - record.feet[k].weight[f]) * shift;
      if (options_.contacts.clampToFloor)
        clampAboveFloor(record.goals[f * nc + c], up, record.floorHeight, context.clearance[f * nf + k]);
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
