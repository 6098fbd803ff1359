#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace rigforge::testing {

// Runs the Khronos glTF-Validator (npm gltf-validator, through scripts/validate-gltf.mjs) on a file and
// succeeds when it reports zero errors. The failure message carries the validator's report.
::testing::AssertionResult passesGltfValidator(const std::string& path);
// The same for many files in one validator process (each one must pass).
::testing::AssertionResult passesGltfValidator(const std::vector<std::string>& paths);

}  // namespace rigforge::testing
