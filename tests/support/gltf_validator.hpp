#pragma once

#include <gtest/gtest.h>

#include <string>

namespace rigforge::testing {

// Runs the Khronos glTF-Validator (npm gltf-validator, through scripts/validate-gltf.mjs) on a file and
// succeeds when it reports zero errors. The failure message carries the validator's report.
::testing::AssertionResult passesGltfValidator(const std::string& path);

}  // namespace rigforge::testing
