#include "rigforge/editor/playback.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace rigforge::editor {
namespace {

TEST(Playback, AdvancesOnlyWhilePlayingAtItsSpeed) {
  Playback playback;
  playback.advance(0.5f, 0.0f, 10.0f);
  EXPECT_FLOAT_EQ(playback.time, 0.0f);
  playback.playing = true;
  playback.speed = 2.0f;
  playback.advance(0.5f, 0.0f, 10.0f);
  EXPECT_FLOAT_EQ(playback.time, 1.0f);
}

TEST(Playback, WrapsWhenLoopingAndStopsAtTheEndOtherwise) {
  Playback looping;
  looping.playing = true;
  looping.time = 9.5f;
  looping.advance(1.0f, 0.0f, 10.0f);
  EXPECT_NEAR(looping.time, 0.5f, 1e-5f);
  EXPECT_TRUE(looping.playing);

  Playback once;
  once.playing = true;
  once.loop = false;
  once.time = 9.5f;
  once.advance(1.0f, 0.0f, 10.0f);
  EXPECT_FLOAT_EQ(once.time, 10.0f);
  EXPECT_FALSE(once.playing);
}

TEST(Playback, StepsOnTheFrameGridAndPauses) {
  Playback playback;
  playback.playing = true;
  playback.time = 0.51f;  // between frames 15 and 16 at 30 fps, nearer 15
  playback.step(2, 30.0f, 0.0f, 10.0f);
  EXPECT_NEAR(playback.time, 17.0f / 30.0f, 1e-5f);
  EXPECT_FALSE(playback.playing);
  playback.step(-1000, 30.0f, 0.0f, 10.0f);
  EXPECT_FLOAT_EQ(playback.time, 0.0f);
}

TEST(Playback, SeekClampsAndRefusesNonFiniteTimes) {
  Playback playback;
  playback.seek(12.0f, 1.0f, 5.0f);
  EXPECT_FLOAT_EQ(playback.time, 5.0f);
  playback.seek(std::numeric_limits<float>::quiet_NaN(), 1.0f, 5.0f);
  EXPECT_FLOAT_EQ(playback.time, 1.0f);
  playback.playing = true;
  playback.advance(std::numeric_limits<float>::infinity(), 1.0f, 5.0f);
  EXPECT_FLOAT_EQ(playback.time, 1.0f);
}

TEST(Playback, AnEmptyRangeHoldsTheStart) {
  Playback playback;
  playback.playing = true;
  playback.time = 3.0f;
  playback.advance(0.1f, 2.0f, 2.0f);
  EXPECT_FLOAT_EQ(playback.time, 2.0f);
}

}  // namespace
}  // namespace rigforge::editor
