#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "rigforge/io/character_file.hpp"
#include "rigforge/retarget/character_retarget.hpp"
#include "support/humanoid_skeleton.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

// A target character of the tests' humanoid skeleton and its prepared side.
struct HumanoidTarget {
  Character character;
  RetargetSide side;
};

const HumanoidTarget& humanoidTarget() {
  static const HumanoidTarget target = [] {
    HumanoidTarget made;
    made.character.skeletons.push_back(testing::makeHumanoid());
    made.side = prepareRetargetSide(made.character, 0, nullptr, {}, "target").value();
    return made;
  }();
  return target;
}

// Retargeting a source given away (an rvalue) empties its clip once imitated and gives what retargeting a
// kept source gives, to the bit.
TEST(ReleasedSourceClip, ARetargetedSourceGivenAwayLosesItsClipAndChangesNothing) {
  const Character loaded = loadCharacter(testing::modelPath("BVH/01_01.bvh")).value();
  CharacterRetargetOptions options;
  options.retarget.bake.recordPoses = true;
  const HumanoidTarget& target = humanoidTarget();
  Result<CharacterRetarget> kept = retargetCharacter(loaded, 0, target.character, target.side, options);
  ASSERT_TRUE(kept.ok()) << kept.error().toString();

  Character given = loaded;
  Result<CharacterRetarget> released =
      retargetCharacter(std::move(given), 0, target.character, target.side, options);
  ASSERT_TRUE(released.ok()) << released.error().toString();
  ASSERT_EQ(given.clips.size(), 1u);
  EXPECT_TRUE(given.clips[0].tracks.empty()) << "the source clip's keys are released";
  EXPECT_FALSE(loaded.clips[0].tracks.empty());

  EXPECT_EQ(released->record.frames, 2752);
  EXPECT_TRUE(released->record.finalPositions == kept->record.finalPositions);
  ASSERT_EQ(released->character.clips.size(), kept->character.clips.size());
  const AnimationClip& a = released->character.clips.back();
  const AnimationClip& b = kept->character.clips.back();
  EXPECT_EQ(a.name, b.name) << "the baked clip keeps the source clip's name";
  ASSERT_EQ(a.tracks.size(), b.tracks.size());
  for (size_t t = 0; t < a.tracks.size(); ++t) {
    EXPECT_EQ(a.tracks[t].joint, b.tracks[t].joint);
    const std::vector<Quat>& ra = a.tracks[t].rotation.values;
    const std::vector<Quat>& rb = b.tracks[t].rotation.values;
    ASSERT_EQ(ra.size(), rb.size());
    for (size_t k = 0; k < ra.size(); ++k) EXPECT_TRUE(ra[k].coeffs() == rb[k].coeffs()) << t << " " << k;
  }
}

// A clip index out of range is refused as for a kept source, and the source keeps its clips.
TEST(ReleasedSourceClip, AClipIndexOutOfRangeIsRefusedAndReleasesNothing) {
  Character given = loadCharacter(testing::modelPath("BVH/01_01.bvh")).value();
  const HumanoidTarget& target = humanoidTarget();
  Result<CharacterRetarget> result = retargetCharacter(std::move(given), 3, target.character, target.side);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kUsage);
  EXPECT_FALSE(given.clips[0].tracks.empty());
}

}  // namespace
}  // namespace rigforge
