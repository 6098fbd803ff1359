#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "unit_detection.hpp"

namespace rigforge {
namespace {

// A stick figure standing on the floor, `height` units tall along `up`.
std::vector<Vec3> figure(float height, UpAxis up) {
  std::vector<Vec3> points;
  for (int i = 0; i <= 10; ++i) {
    const float h = height * static_cast<float>(i) / 10.0f;
    const float side = 0.25f * height * (i % 2 == 0 ? 1.0f : -1.0f) * (i < 6 ? 0.3f : 1.0f);
    points.push_back(up == UpAxis::kZ ? Vec3(side, 0.05f * height, h) : Vec3(side, h, 0.05f * height));
  }
  return points;
}

TEST(UnitDetection, PicksTheUnitGivingAHumanHeight) {
  struct Case {
    float heightUnits;
    const char* unit;
  };
  for (const Case& c : {Case{1.75f, "m"}, Case{172.0f, "cm"}, Case{1690.0f, "mm"}, Case{68.0f, "inch"},
                        Case{30.0f, "cmu"}, Case{17.5f, "dm"}, Case{5.8f, "ft"}}) {
    const UnitDetection d = detectUnitsAndUp(figure(c.heightUnits, UpAxis::kY), false, {});
    EXPECT_EQ(d.unit, c.unit) << c.heightUnits << ": " << d.reason;
    const float metres = c.heightUnits * d.metresPerUnit;
    EXPECT_GE(metres, 1.4f);
    EXPECT_LE(metres, 2.1f);
    EXPECT_EQ(d.up, UpAxis::kY);
    EXPECT_FALSE(d.unitForced);
    EXPECT_FALSE(d.reason.empty());
  }
}

TEST(UnitDetection, CmuUnitIsAbout564Millimetres) {
  const UnitDetection d = detectUnitsAndUp(figure(29.0f, UpAxis::kY), true, {});
  EXPECT_EQ(d.unit, "cmu");
  EXPECT_NEAR(d.metresPerUnit, 0.0564f, 1e-4f);
}

TEST(UnitDetection, DetectsZUp) {
  const UnitDetection d = detectUnitsAndUp(figure(170.0f, UpAxis::kZ), false, {});
  EXPECT_EQ(d.up, UpAxis::kZ);
  EXPECT_EQ(d.unit, "cm");
}

TEST(UnitDetection, JointsAllowForTheHeadAboveTheTopJoint) {
  // 1.33 m of joints is a 1.44 m figure: plausible only when the points are joints.
  const UnitDetection joints = detectUnitsAndUp(figure(133.0f, UpAxis::kY), true, {});
  EXPECT_EQ(joints.unit, "cm");
  EXPECT_EQ(joints.reason.find("no plausible"), std::string::npos) << joints.reason;
  const UnitDetection vertices = detectUnitsAndUp(figure(133.0f, UpAxis::kY), false, {});
  EXPECT_NE(vertices.reason.find("no plausible"), std::string::npos) << vertices.reason;
}

TEST(UnitDetection, HonoursOverrides) {
  ImportOptions options;
  options.metresPerUnit = 0.0254f;
  options.up = UpAxis::kZ;
  const UnitDetection d = detectUnitsAndUp(figure(170.0f, UpAxis::kY), false, options);
  EXPECT_TRUE(d.unitForced);
  EXPECT_TRUE(d.upForced);
  EXPECT_EQ(d.unit, "inch");
  EXPECT_FLOAT_EQ(d.metresPerUnit, 0.0254f);
  EXPECT_EQ(d.up, UpAxis::kZ);
}

TEST(UnitDetection, DegenerateInputKeepsMetres) {
  const std::vector<Vec3> none;
  const UnitDetection empty = detectUnitsAndUp(none, true, {});
  EXPECT_EQ(empty.unit, "m");
  EXPECT_FLOAT_EQ(empty.metresPerUnit, 1.0f);
  const std::vector<Vec3> point(5, Vec3(1, 2, 3));
  EXPECT_EQ(detectUnitsAndUp(point, true, {}).unit, "m");
  const std::vector<Vec3> bad = {Vec3(0, 0, 0), Vec3(0, std::nanf(""), 0), Vec3(0, 1.7f, 0)};
  const UnitDetection withNan = detectUnitsAndUp(bad, false, {});
  EXPECT_EQ(withNan.unit, "m");
  EXPECT_TRUE(std::isfinite(withNan.metresPerUnit));
}

TEST(UnitDetection, ImplausibleHeightTakesTheClosestUnit) {
  // 0.2 units: no unit gives 1.4-2.1 m; metres (0.2 m) is the closest to 1.7 m by ratio.
  const UnitDetection d = detectUnitsAndUp(figure(0.2f, UpAxis::kY), false, {});
  EXPECT_EQ(d.unit, "m");
  EXPECT_NE(d.reason.find("no plausible"), std::string::npos) << d.reason;
}

}  // namespace
}  // namespace rigforge
