#include <gtest/gtest.h>

#include "armature_print.hpp"
#include "rigforge/armature/chain_map_file.hpp"
#include "rigforge/armature/skeleton_matching.hpp"
#include "rigforge/io/character_file.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

ArmatureAnalysis analyzeFile(const std::string& relative) {
  Result<Character> character = loadCharacter(testing::modelPath(relative));
  EXPECT_TRUE(character.ok()) << (character.ok() ? "" : character.error().toString());
  Result<ArmatureAnalysis> analysis = analyzeArmature(*character, mainSkeletonIndex(*character));
  EXPECT_TRUE(analysis.ok());
  return *analysis;
}

TEST(RealFiles, Print) {
  for (const char* file : {"BVH/01_01.bvh", "X/BCN_Epileptic.X", "X/Testwuson.X", "BVH/Boxing_Toes.bvh"}) {
    std::cout << file << "\n" << testing::describe(analyzeFile(file));
  }
}

TEST(RealFiles, PrintMatch) {
  const ArmatureAnalysis cmu = analyzeFile("BVH/01_01.bvh");
  for (const char* file : {"BVH/01_01.bvh", "X/BCN_Epileptic.X", "X/Testwuson.X", "BVH/Boxing_Toes.bvh"}) {
    std::cout << file << "\n" << chainMapToJson(matchSkeletons(cmu, analyzeFile(file)));
  }
}

}  // namespace
}  // namespace rigforge
