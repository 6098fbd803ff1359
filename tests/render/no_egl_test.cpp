#include <gtest/gtest.h>

#include <cstdlib>

#include "rigforge/render/headless_context.hpp"

namespace rigforge {
namespace {

// A machine without a usable EGL driver, simulated by pointing GLVND at no vendor library. This test has its
// own executable so that no other test has loaded the driver before.
TEST(HeadlessContext, WithoutAnEglDriverFailsCleanlyWithAnUnsupportedError) {
  ASSERT_EQ(setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/rigforge-no-vendor.json", 1), 0);
  Result<std::unique_ptr<HeadlessContext>> context = HeadlessContext::create();
  ASSERT_FALSE(context.ok());
  EXPECT_EQ(context.error().code, ErrorCode::kUnsupported);
  EXPECT_NE(context.error().message.find("expected"), std::string::npos);
  EXPECT_NE(context.error().message.find("EGL"), std::string::npos) << context.error().message;
}

}  // namespace
}  // namespace rigforge
