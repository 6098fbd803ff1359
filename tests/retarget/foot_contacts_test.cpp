#include "rigforge/retarget/foot_contacts.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rigforge {
namespace {

// A walking ankle at 100 fps: planted for 0.4 s (sliding slightly), then a 0.3 s swing 10 cm high and 50 cm
// forward, three times.
struct Walk {
  std::vector<Vec3> ankle;
  std::vector<float> times;

  Walk() {
    float z = 0.0f;
    int f = 0;
    for (int step = 0; step < 3; ++step) {
      for (int i = 0; i < 40; ++i, ++f) {
        times.push_back(0.01f * static_cast<float>(f));
        ankle.emplace_back(0.0f, 0.08f, z + 0.0005f * static_cast<float>(i));
      }
      z += 0.02f;
      for (int i = 0; i < 30; ++i, ++f) {
        const float s = static_cast<float>(i + 1) / 31.0f;
        times.push_back(0.01f * static_cast<float>(f));
        ankle.emplace_back(0.0f, 0.08f + 0.1f * std::sin(3.14159265f * s), z + 0.5f * s);
      }
      z += 0.5f;
    }
  }
};

TEST(FootContacts, FindsEachStanceOfAWalk) {
  const Walk walk;
  const FootContactTrack track = detectFootContacts(walk.ankle, walk.times, Vec3::UnitY(), 1.7f, {});
  // Every stance frame but the blends at their ends is planted; no swing-middle frame is.
  for (int step = 0; step < 3; ++step) {
    EXPECT_EQ(track.contact[static_cast<size_t>(70 * step + 20)], 1) << step;
    EXPECT_EQ(track.contact[static_cast<size_t>(70 * step + 55)], 0) << step;
  }
  EXPECT_GT(track.contactFrames(), 90);
  EXPECT_LT(track.contactFrames(), 125);
  EXPECT_FLOAT_EQ(track.weight[20], 1.0f);
  EXPECT_EQ(track.anchorFrame[20], 0);
}

TEST(FootContacts, PinningHoldsTheTouchDownPositionAndBlends) {
  const Walk walk;
  const FootContactTrack track = detectFootContacts(walk.ankle, walk.times, Vec3::UnitY(), 1.7f, {});
  std::vector<Vec3> targets = walk.ankle;
  pinFootTargets(track, targets);
  const int anchor = track.anchorFrame[90];
  ASSERT_GE(anchor, 0);
  EXPECT_LT((targets[90] - walk.ankle[static_cast<size_t>(anchor)]).norm(), 1e-6f);
  // A blend frame lies between its free and pinned positions.
  for (size_t f = 0; f < targets.size(); ++f) {
    if (track.weight[f] > 0.0f && track.weight[f] < 1.0f) {
      const Vec3 pinned = walk.ankle[static_cast<size_t>(track.anchorFrame[f])];
      EXPECT_LE((targets[f] - pinned).norm(), (walk.ankle[f] - pinned).norm() + 1e-6f);
    }
  }
}

TEST(FootContacts, ShortTouchesAreDroppedAndDisabledDetectionFindsNothingMoving) {
  std::vector<Vec3> ankle;
  std::vector<float> times;
  for (int f = 0; f < 100; ++f) {
    times.push_back(0.01f * static_cast<float>(f));
    ankle.emplace_back(0.0f, f == 50 || f == 51 ? 0.0f : 0.3f, 0.01f * static_cast<float>(f));
  }
  const FootContactTrack track = detectFootContacts(ankle, times, Vec3::UnitY(), 1.7f, {});
  EXPECT_EQ(track.contactFrames(), 0);
}

TEST(FootContacts, FloorClampAndEstimate) {
  Vec3 target(0.0f, 0.05f, 0.0f);
  clampAboveFloor(target, Vec3::UnitY(), 0.0f, 0.08f);
  EXPECT_FLOAT_EQ(target.y(), 0.08f);
  clampAboveFloor(target, Vec3::UnitY(), 0.0f, 0.02f);
  EXPECT_FLOAT_EQ(target.y(), 0.08f);
  std::vector<float> lowest(100, 0.01f);
  lowest[3] = -0.5f;  // one glitch frame does not move the floor
  EXPECT_FLOAT_EQ(estimateFloorHeight(lowest), 0.01f);
}

}  // namespace
}  // namespace rigforge
