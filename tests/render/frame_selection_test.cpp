#include <gtest/gtest.h>

#include "rigforge/render/contact_sheet.hpp"

namespace rigforge {
namespace {

TEST(FrameSelection, DefaultSpreadsTwelveFramesOverTheClip) {
  Result<FrameSelection> selection = parseFrameSelection("", 2752);
  ASSERT_TRUE(selection.ok());
  EXPECT_EQ(selection->first, 0);
  EXPECT_EQ(selection->step, 250);
  EXPECT_EQ(selection->last, 2750);
  Result<FrameSelection> shortClip = parseFrameSelection("", 5);
  EXPECT_EQ(shortClip->last, 4);
  EXPECT_EQ(shortClip->step, 1);
  Result<FrameSelection> restPose = parseFrameSelection("", 1);
  EXPECT_EQ(restPose->first, 0);
  EXPECT_EQ(restPose->last, 0);
}

TEST(FrameSelection, ParsesTheThreeForms) {
  Result<FrameSelection> full = parseFrameSelection("10:100:30", 200);
  ASSERT_TRUE(full.ok());
  EXPECT_EQ(full->first, 10);
  EXPECT_EQ(full->last, 100);
  EXPECT_EQ(full->step, 30);
  Result<FrameSelection> range = parseFrameSelection("0:110", 200);
  EXPECT_EQ(range->step, 10);
  Result<FrameSelection> single = parseFrameSelection("7", 200);
  EXPECT_EQ(single->first, 7);
  EXPECT_EQ(single->last, 7);
}

TEST(FrameSelection, RejectsBadTextWithTheRangeInTheMessage) {
  for (const char* text : {"a:b", "1:2:3:4", "5:1", "0:10:0", "-1:5", "0:200", "1.5", ":", "3:", "0:10:-2"}) {
    Result<FrameSelection> selection = parseFrameSelection(text, 200);
    ASSERT_FALSE(selection.ok()) << text;
    EXPECT_EQ(selection.error().code, ErrorCode::kUsage);
    EXPECT_NE(selection.error().message.find(text), std::string::npos) << selection.error().message;
    EXPECT_NE(selection.error().message.find("199"), std::string::npos);
  }
}

}  // namespace
}  // namespace rigforge
