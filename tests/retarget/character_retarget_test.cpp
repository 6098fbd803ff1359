#include "rigforge/retarget/character_retarget.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "rigforge/armature/skeleton_matching.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/retarget/clip_foot_contacts.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

// A real motion cut to its first `keys` keys per track, so that a test retargets it quickly.
Character shortMotion(const std::string& file, size_t keys) {
  Result<Character> loaded = loadCharacter(testing::modelPath(file));
  EXPECT_TRUE(loaded.ok()) << loaded.error().toString();
  for (JointTracks& tracks : loaded->clips.front().tracks) {
    tracks.translation.times.resize(std::min(tracks.translation.times.size(), keys));
    tracks.translation.values.resize(tracks.translation.times.size());
    tracks.rotation.times.resize(std::min(tracks.rotation.times.size(), keys));
    tracks.rotation.values.resize(tracks.rotation.times.size());
    tracks.scale.times.resize(std::min(tracks.scale.times.size(), keys));
    tracks.scale.values.resize(tracks.scale.times.size());
  }
  return *loaded;
}

TEST(CharacterRetarget, PutsTheClipOnThePreparedTarget) {
  const Character source = shortMotion("BVH/01_01.bvh", 24);
  const Character target = shortMotion("BVH/Boxing_Toes.bvh", 2);
  Result<RetargetSide> side = prepareRetargetSide(target, 0, &target.clips.front(), {}, "target");
  ASSERT_TRUE(side.ok()) << side.error().toString();

  Result<CharacterRetarget> matched = retargetCharacter(source, 0, target, *side);
  ASSERT_TRUE(matched.ok()) << matched.error().toString();
  ASSERT_EQ(matched->character.clips.size(), 1u);
  EXPECT_EQ(matched->character.skeletons[0].jointNames, target.skeletons[0].jointNames);
  EXPECT_EQ(matched->record.frames, 24);
  EXPECT_FALSE(matched->retargeter.chainMap().pairs.empty());

  CharacterRetargetOptions options;
  options.map = matched->retargeter.chainMap();
  options.mapName = "map.json";
  Result<CharacterRetarget> mapped = retargetCharacter(source, 0, target, *side, options);
  ASSERT_TRUE(mapped.ok()) << mapped.error().toString();
  EXPECT_EQ(mapped->retargeter.chainMap().pairs.size(), matched->retargeter.chainMap().pairs.size());
  EXPECT_EQ(mapped->character.clips[0].tracks.size(), matched->character.clips[0].tracks.size());

  Result<CharacterRetarget> missing = retargetCharacter(source, 3, target, *side);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kUsage);
}

TEST(ClipFootContacts, SpansOnTheLegsEndsWithinTheClip) {
  const Character motion = shortMotion("BVH/01_01.bvh", 240);
  Result<ClipFootContacts> contacts = clipFootContacts(motion, 0);
  ASSERT_TRUE(contacts.ok()) << contacts.error().toString();
  EXPECT_GT(contacts->height, 1.0f);
  const AnimationClip& clip = motion.clips.front();
  for (const FootContactSpan& span : contacts->spans) {
    EXPECT_TRUE(span.leg == LimbLabel::kLegL || span.leg == LimbLabel::kLegR);
    EXPECT_GE(span.joint, 0);
    EXPECT_LE(span.start, span.end);
    EXPECT_GE(span.start, clip.startTime());
    EXPECT_LE(span.end, clip.startTime() + clip.duration() + 1e-4f);
  }
  EXPECT_EQ(clipFootContacts(motion, 1).error().code, ErrorCode::kUsage);
}

}  // namespace
}  // namespace rigforge
