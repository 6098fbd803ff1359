#pragma once

#include <string>

#include "rigforge/armature/chain_map.hpp"
#include "rigforge/core/result.hpp"
#include "studio_session.hpp"

namespace rigforge::studio {

// The retarget panel's verbs, shared by its buttons and scripted actions; each logs what it did or why not.

// Prepares (or keeps) the pairing of the current source and target; its error is kept for the panel.
Status ensurePairing(StudioSession& session);
// Drives the target chain `target` (by its ends) from source chain `source`; a target chain not in the map
// yet is added. The map becomes "edited".
Status setChainSource(StudioSession& session, const ChainEnds& target, const ChainEnds& source);
// Drops the pair driving target chain `target`: that chain keeps its rest pose.
Status dropChainPair(StudioSession& session, const ChainEnds& target);
// Goes back to the automatic match.
Status useAutomaticChainMap(StudioSession& session);
Status loadChainMapFile(StudioSession& session, const std::string& path);
Status saveChainMapFile(StudioSession& session, const std::string& path);
// Retargets with the current setup and opens the result beside the others (selected, its clip shown).
Status retargetNow(StudioSession& session);

}  // namespace rigforge::studio
