#pragma once

#include <string>
#include <vector>

#include "rigforge/armature/chain_map.hpp"
#include "rigforge/core/progress.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/editor/document.hpp"
#include "rigforge/retarget/retarget_side.hpp"

namespace rigforge::editor {

// One limb of a side, for the chain-map table's choices: its label and its two ends by name.
struct PairingLimb {
  LimbLabel label = LimbLabel::kOther;
  ChainEnds ends;
};

// The two sides of the document's current retarget, prepared once for the panel: the primary character
// (the source, at its shown clip) and the secondary (the target), their reference poses and analyses
// (prepareRetargetSide, as the CLI does), the automatic chain map with its scores, and each side's limbs.
// It is made again when the roles or the source's clip change (`matches`).
struct RetargetPairing {
  CharacterId source = kNoCharacter;
  CharacterId target = kNoCharacter;
  int sourceClip = -1;
  RetargetSide sourceSide;
  RetargetSide targetSide;
  ChainMap automatic;  // matchSkeletons on the two reference analyses
  std::vector<PairingLimb> sourceLimbs;
  std::vector<PairingLimb> targetLimbs;

  // Still describes `document`'s primary, secondary and the primary's clip.
  bool matches(const Document& document) const;
};

// Prepares the pairing of the document's primary and secondary. Fails, saying what is missing, without both
// roles, without a clip on the source, or when a side is no humanoid skeleton (prepareRetargetSide's errors).
Result<RetargetPairing> prepareRetargetPairing(const Document& document);

// The score of driving target chain `targetEnds` by source chain `sourceEnds` (scoreChains on the pairing's
// analyses), -1 when either chain is not one of the side's limbs.
float pairScore(const RetargetPairing& pairing, const ChainEnds& sourceEnds, const ChainEnds& targetEnds);

// The map the next run uses: the document's edited map, else the automatic one.
const ChainMap& effectiveChainMap(const Document& document, const RetargetPairing& pairing);

// Everything a retarget run reads, copied out of the document when it starts, so that the run can go on in
// a background job while the user keeps editing.
struct RetargetRunInput {
  DocumentCharacter source;  // the primary as it was, showing the clip to retarget
  DocumentCharacter target;  // the secondary as it was
  RetargetPairing pairing;
  RetargetSetup setup;
  int run = 0;                    // the number the result will carry when opened
  Vec3 placement = Vec3::Zero();  // world metres: where the result will stand, beside what is open
};

// The input of a run of the document's current source, target and setup; fails when `pairing` no longer
// describes them.
Result<RetargetRunInput> retargetRunInput(const Document& document, const RetargetPairing& pairing);

// Retargets the source's shown clip onto the target with the setup (retargetCharacter, reporting to
// `progress`, which may cancel), and returns the result as a character to open (AddCharacter): the target
// with the new clip, named "<target> <- <source> #n", at the input's placement, with its provenance and
// metrics. Fails with the library's error (an unresolvable edited map names the chain; a cancel is
// kCancelled).
Result<DocumentCharacter> runRetarget(const RetargetRunInput& input, const ProgressCallback& progress = {});

}  // namespace rigforge::editor
