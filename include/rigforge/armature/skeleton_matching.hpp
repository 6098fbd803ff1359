#pragma once

#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/armature/chain_map.hpp"

namespace rigforge {

// Weights of the match terms (see MatchTerms). The thesis's Equation 3.2 alone is effector = α, root = β,
// direction = γ and every other weight 0, with distanceScale 1.
struct MatchWeights {
  float effector = 1.0f;   // α
  float root = 1.0f;       // β
  float direction = 2.0f;  // γ: heights vary, directions less (the thesis recommends γ > α, β)
  float length = 0.5f;
  float connectivity = 1.0f;
  float symmetry = 2.0f;
  float label = 3.0f;
  float name = 1.0f;
};

// Options of skeleton matching.
struct MatchOptions {
  MatchWeights weights;
  float distanceScale = 0.25f;  // body heights: distance at which the root and effector terms fall to ½
  float threshold = 0.55f;      // pairs scoring below this stay unmatched
};

// Scores source limb `sourceLimb` against target limb `targetLimb` (indices into the analyses' limbs).
MatchTerms scoreChains(const ArmatureAnalysis& source, int sourceLimb, const ArmatureAnalysis& target,
                       int targetLimb, const MatchOptions& options = {});
// Weighted mean of the terms (the name term left out when it is -1), in [0, 1].
float totalScore(const MatchTerms& terms, const MatchWeights& weights);

// Matches every limb of `source` with at most one limb of `target`, maximising the summed score above the
// threshold with the Hungarian method, and fills the joint lists of each pair.
ChainMap matchSkeletons(const ArmatureAnalysis& source, const ArmatureAnalysis& target,
                        const MatchOptions& options = {});

}  // namespace rigforge
