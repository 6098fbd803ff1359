#pragma once

#include <string>

namespace rigforge::testing {

// Path of a file under Debian's assimp-testmodels folder, e.g. modelPath("BVH/01_01.bvh").
std::string modelPath(const std::string& relative);

// Path under the source tree, e.g. sourcePath("tests/data/x.bvh").
std::string sourcePath(const std::string& relative);

// A fresh, empty folder under the build tree for one test's output files; exported glTF files written here
// are also validated by the gltf_validator check.
std::string outputDir(const std::string& testName);

}  // namespace rigforge::testing
