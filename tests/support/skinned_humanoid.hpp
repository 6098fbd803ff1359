#pragma once

#include <gtest/gtest.h>

#include "rigforge/rig/synthetic_humanoid.hpp"
#include "rigforge/rig/weights_character.hpp"

namespace rigforge::testing {

// A generated humanoid of `params` (feet on y = 0) skinned with nearest-bone weights: a retarget target with
// a mesh whose soles are known, for the tests of layers that link the rig layer.
inline Character skinnedSyntheticHumanoid(const SyntheticHumanoidParams& params) {
  Result<SyntheticHumanoid> humanoid = generateHumanoid(params);
  EXPECT_TRUE(humanoid.ok()) << humanoid.error().toString();
  if (!humanoid.ok()) return {};
  Character character = toCharacter(*humanoid);
  CharacterWeightsOptions options;
  options.weights.method = WeightsMethod::kNearest;
  EXPECT_TRUE(recomputeCharacterWeights(character, options).ok());
  return character;
}

}  // namespace rigforge::testing
