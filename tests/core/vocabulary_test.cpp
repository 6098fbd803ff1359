#include <gtest/gtest.h>

#include "rigforge/core/body_axes.hpp"
#include "rigforge/core/length_unit.hpp"
#include "rigforge/core/up_axis.hpp"

namespace rigforge {
namespace {

TEST(UpAxis, ParsesWhatTheFlagsAcceptAndRoundTripsItsText) {
  for (const UpAxis axis : {UpAxis::kY, UpAxis::kZ, UpAxis::kNegZ, UpAxis::kX}) {
    EXPECT_EQ(parseUpAxis(toString(axis)), axis) << toString(axis);
  }
  EXPECT_EQ(parseUpAxis("z"), UpAxis::kZ);
  EXPECT_EQ(parseUpAxis("Y"), UpAxis::kY);
  EXPECT_EQ(parseUpAxis("-Z"), UpAxis::kNegZ);
  EXPECT_EQ(parseUpAxis("-y"), std::nullopt);
  EXPECT_EQ(parseUpAxis(""), std::nullopt);
  EXPECT_EQ(upVector(UpAxis::kNegZ), -Vec3::UnitZ());
  EXPECT_EQ(upVector(UpAxis::kX), Vec3::UnitX());
}

TEST(LengthUnit, FindsUnitsByNameAndSize) {
  ASSERT_NE(findLengthUnit("in"), nullptr);
  EXPECT_EQ(findLengthUnit("in"), findLengthUnit("inch"));
  EXPECT_FLOAT_EQ(findLengthUnit("cm")->metres, 0.01f);
  EXPECT_EQ(findLengthUnit("furlong"), nullptr);
  EXPECT_EQ(lengthUnitOfSize(0.0254f / 0.45f)->name, "cmu");
  EXPECT_EQ(lengthUnitOfSize(0.5f), nullptr);
}

TEST(LengthUnit, PicksTheUnitThatMakesAHumanHeight) {
  EXPECT_EQ(humanHeightUnit(175.0f, false)->name, "cm");
  EXPECT_EQ(humanHeightUnit(1750.0f, false)->name, "mm");
  EXPECT_EQ(humanHeightUnit(68.0f, false)->name, "inch");
  // 30.5 CMU units are 1.72 m; among mesh units only feet come close but miss (9.3 m).
  EXPECT_EQ(humanHeightUnit(30.5f, true)->name, "cmu");
  EXPECT_EQ(humanHeightUnit(30.5f, false), nullptr);
  EXPECT_EQ(humanHeightUnit(1000.0f, false), nullptr);
}

TEST(BodyAxes, TurnsTheBodysAxesOntoTheCanonicalOnes) {
  BodyAxes axes;
  axes.up = Vec3::UnitZ();
  axes.facing = -Vec3::UnitY();
  axes.left = axes.up.cross(axes.facing);
  const Quat turn = axes.toCanonical();
  EXPECT_LT((turn * axes.up - Vec3::UnitY()).norm(), 1e-6f);
  EXPECT_LT((turn * axes.facing - Vec3::UnitZ()).norm(), 1e-6f);
  EXPECT_LT((turn * axes.left - Vec3::UnitX()).norm(), 1e-6f);
  EXPECT_LT((axes.directionToCanonical(Vec3(0.0f, -2.0f, 1.0f)) - Vec3(0.0f, 1.0f, 2.0f)).norm(), 1e-6f);
}

}  // namespace
}  // namespace rigforge
