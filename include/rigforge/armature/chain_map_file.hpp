#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/armature/chain_map.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

// The chain-map JSON document (kind "chain-map", version 1), written by `rigforge match -o` and read back by
// retargeting after a person may have edited it:
//   { "rigforge": "chain-map", "version": 1, "source": "01_01", "target": "Armature",
//     "chains": [ { "label": "arm.L", "source": { "root": "LeftShoulder", "effector": "LeftHand" },
//                   "target": { "root": "B_Clavicle_Left", "effector": "B_Hand_Left" },
//                   "score": 0.93, "terms": { "effector": 0.9, … } }, … ],
//     "unmatched": { "source": [ { "root": …, "effector": … } ], "target": [ … ] } }
// Only "chains" with each entry's "label", "source" and "target" is required; scores and terms are kept for
// people and default to 0.
Result<std::string> chainMapToText(const ChainMap& map);
Status saveChainMap(const ChainMap& map, const std::string& path);

// A chain map read from a document, with what the reader did not understand.
struct ChainMapFile {
  ChainMap map;
  std::vector<std::string> warnings;  // one per unknown key, as "file: unknown key /chains/0/colour"
};

// Parses a chain-map document. Bad values are errors naming the JSON path ("/chains/2/target/root"); keys
// the reader does not know are warnings. Joint lists stay empty until resolveChainMap.
Result<ChainMapFile> parseChainMap(std::string_view text, const std::string& nameForErrors);
Result<ChainMapFile> loadChainMap(const std::string& path);

// Checks a (loaded or edited) map against the two skeletons and fills every pair's joint lists and limb
// indices: each named joint must exist, each effector must descend from its root (the joints between them
// form the chain), and no source or target chain may appear twice. Errors name `nameForErrors` and the
// pair's JSON path.
Status resolveChainMap(ChainMap& map, const ArmatureAnalysis& source, const ArmatureAnalysis& target,
                       const std::string& nameForErrors = {});

}  // namespace rigforge
