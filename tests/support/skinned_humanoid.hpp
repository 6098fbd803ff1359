#pragma once

#include <gtest/gtest.h>

#include "rigforge/rig/synthetic_humanoid.hpp"
#include "rigforge/rig/weights_character.hpp"

namespace rigforge::testing {

// A generated humanoid of `params` (feet on y = 0) skinned on its true skeleton with `method` (nearest bone
// by default): a retarget target with a mesh whose soles are known, or a reference skin, for the tests of
// layers that link the rig layer.
inline Character skinnedSyntheticHumanoid(const SyntheticHumanoidParams& params,
                                          WeightsMethod method = WeightsMethod::kNearest) {
  Result<SyntheticHumanoid> humanoid = generateHumanoid(params);
  EXPECT_TRUE(humanoid.ok()) << humanoid.error().toString();
  if (!humanoid.ok()) return {};
  Character character = toCharacter(*humanoid);
  CharacterWeightsOptions options;
  options.weights.method = method;
  EXPECT_TRUE(recomputeCharacterWeights(character, options).ok());
  return character;
}

}  // namespace rigforge::testing
