#include "rigforge/ik/solver_settings.hpp"

#include <gtest/gtest.h>

#include "rigforge/ik/solver_kind.hpp"

namespace rigforge {
namespace {

TEST(SolverSettings, EveryParameterRoundTripsThroughText) {
  SolverSettings settings;
  ASSERT_TRUE(setSolverParameter(settings, "damping", "0.25"));
  ASSERT_TRUE(setSolverParameter(settings, "adaptiveDamping", "true"));
  ASSERT_TRUE(setSolverParameter(settings, "poleVector", "0.5,-1,2"));
  ASSERT_TRUE(setSolverParameter(settings, "hybridFirst", "ccd"));
  ASSERT_TRUE(setSolverParameter(settings, "hybridCleanupIterations", "7"));
  EXPECT_DOUBLE_EQ(settings.damping, 0.25);
  EXPECT_TRUE(settings.adaptiveDamping);
  EXPECT_EQ(settings.poleVector, Vec3(0.5f, -1.0f, 2.0f));
  EXPECT_EQ(settings.hybridFirst, SolverKind::kCcdBackward);
  for (const SolverParameterInfo& info : solverParameters()) {
    SolverSettings copy;
    ASSERT_TRUE(setSolverParameter(copy, info.name, getSolverParameter(settings, info.name))) << info.name;
    EXPECT_EQ(getSolverParameter(copy, info.name), getSolverParameter(settings, info.name)) << info.name;
  }
}

TEST(SolverSettings, BadNamesAndValuesAreUsageErrors) {
  SolverSettings settings;
  const Status unknown = setSolverParameter(settings, "dampnig", "1");
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().code, ErrorCode::kUsage);
  EXPECT_NE(unknown.error().message.find("damping"), std::string::npos);
  EXPECT_FALSE(setSolverParameter(settings, "damping", "-1"));
  EXPECT_FALSE(setSolverParameter(settings, "damping", "abc"));
  EXPECT_FALSE(setSolverParameter(settings, "damping", "nan"));
  EXPECT_FALSE(setSolverParameter(settings, "softReach", "0.5"));
  EXPECT_FALSE(setSolverParameter(settings, "poleVector", "1,2"));
  EXPECT_FALSE(setSolverParameter(settings, "hybridSecond", "hybrid"));
  EXPECT_FALSE(setSolverParameter(settings, "adaptiveDamping", "yes"));
  EXPECT_DOUBLE_EQ(settings.damping, SolverSettings{}.damping) << "a rejected value changes nothing";
}

TEST(SolverKind, NamesRoundTrip) {
  for (const SolverKind kind : allSolverKinds()) {
    EXPECT_EQ(parseSolverKind(toString(kind)), kind);
  }
  EXPECT_FALSE(parseSolverKind("fabrk"));
}

}  // namespace
}  // namespace rigforge
