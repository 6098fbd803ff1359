#pragma once

#include <vector>

#include "rigforge/armature/limb_label.hpp"
#include "rigforge/core/character.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

// A run of frames in which one foot is planted.
struct FootContactSpan {
  LimbLabel leg = LimbLabel::kLegL;  // kLegL or kLegR
  int joint = -1;                    // the leg's last joint, index into the clip's skeleton
  float start = 0.0f;                // clip time of the first planted frame, seconds
  float end = 0.0f;                  // clip time of the last planted frame, seconds
};

// The planted-foot spans of one clip and the body they belong to.
struct ClipFootContacts {
  float height = 0.0f;                 // body height of the clip's skeleton at rest (its analysis), metres
  std::vector<FootContactSpan> spans;  // left leg's spans in time order, then the right leg's
};

// Where the feet of clip `clipIndex` of `character` are planted: the legs come from the armature analysis
// of the clip's skeleton, and each leg's last joint is tested with the retargeter's contact detector
// (detectFootContacts) and its default thresholds along the body's up snapped to an axis (as the retargeter
// does), on the clip sampled at its own frame rate (30 fps when it has none). No spans when no leg is found. Fails on a clip index out of range or a skeleton the analysis
// refuses. `rigforge render --contacts` draws these.
Result<ClipFootContacts> clipFootContacts(const Character& character, int clipIndex);

}  // namespace rigforge
