#pragma once

#include <string>
#include <vector>

#include "rigforge/armature/limb_label.hpp"

namespace rigforge {

// The per-term scores of one source/target chain pair, each in [0, 1] (1 = perfect agreement). Positions
// and directions are compared in normalized body space (unit height, facing and up aligned).
struct MatchTerms {
  float effector = 0.0f;      // Eq. 3.2 α term: 1 / (1 + ‖t_eef − s_eef‖ / distanceScale)
  float root = 0.0f;          // Eq. 3.2 β term: 1 / (1 + ‖t_root − s_root‖ / distanceScale)
  float direction = 0.0f;     // Eq. 3.2 γ term: ½⟨t_dir, s_dir⟩ + ½ (½ when a chain has no direction)
  float length = 0.0f;        // shorter / longer chain length (in heights)
  float connectivity = 0.0f;  // the parent chains agree (both roots, or parents alike in label and place)
  float symmetry = 0.0f;      // same side of the body (1), one centred (½), opposite sides (0)
  float label = 0.0f;         // same label (1), same kind (½ same side, ¼ other side), unknown (¼), else 0
  float name = -1.0f;         // overlap of the canonical joints named in both chains; -1 when either skeleton
                              // has no matched name profile (the term is then left out of the score)
};

// One matched chain pair: which source chain drives which target chain. Chains are identified by their root
// and effector joint names so that a person can edit the map; the joint lists are filled by matching or by
// resolveChainMap.
struct ChainPair {
  LimbLabel label =
      LimbLabel::kOther;          // label of the pair (the target's, or the source's if the target has none)
  std::string sourceRoot;         // source joint name of the chain root
  std::string sourceEffector;     // source joint name of the end effector
  std::string targetRoot;         // target joint name of the chain root
  std::string targetEffector;     // target joint name of the end effector
  std::vector<int> sourceJoints;  // source skeleton indices, root → effector (resolved)
  std::vector<int> targetJoints;  // target skeleton indices, root → effector (resolved)
  int sourceLimb = -1;            // index into the source analysis' limbs, -1 if the chain is not a limb
  int targetLimb = -1;            // index into the target analysis' limbs, -1 if the chain is not a limb
  float score = 0.0f;             // weighted total in [0, 1]
  MatchTerms terms;               // what the score is made of
};

// A chain named by its two ends (for the unmatched lists).
struct ChainEnds {
  std::string root;      // joint name of the chain root
  std::string effector;  // joint name of the end effector
};

// Which chains of a source skeleton drive which chains of a target skeleton: the output of skeleton matching,
// the content of a chain-map file, the input of retargeting. One to one: no chain appears in two pairs.
struct ChainMap {
  std::string source;                      // source skeleton name (informative)
  std::string target;                      // target skeleton name (informative)
  std::vector<ChainPair> pairs;            // matched pairs, in target limb order
  std::vector<ChainEnds> unmatchedSource;  // source limbs left without a partner
  std::vector<ChainEnds> unmatchedTarget;  // target limbs left without a partner (they keep their rest pose)

  // The pair whose label is `label`, or nullptr.
  const ChainPair* find(LimbLabel label) const;
};

}  // namespace rigforge
