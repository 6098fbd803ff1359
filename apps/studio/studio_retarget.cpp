#include "studio_retarget.hpp"

#include <algorithm>
#include <memory>

#include "rigforge/armature/chain_map_file.hpp"
#include "rigforge/editor/document_commands.hpp"
#include "rigforge/editor/retarget_actions.hpp"
#include "rigforge/editor/retarget_commands.hpp"
#include "studio_jobs.hpp"

namespace rigforge::studio {
namespace {

bool retargetSameEnds(const ChainEnds& a, const std::string& root, const std::string& effector) {
  return a.root == root && a.effector == effector;
}

Status retargetLogged(StudioSession& session, Status status) {
  if (!status) session.log.error(status.error().toString());
  return status;
}

Status retargetApplyMap(StudioSession& session, ChainMap map, const std::string& what) {
  editor::RetargetSetup setup = session.document.retarget;
  setup.map = std::move(map);
  setup.mapOrigin = "edited";
  return retargetLogged(
      session,
      session.history.execute(session.document, std::make_unique<editor::SetRetargetSetup>(setup, what)));
}

}  // namespace

Status ensurePairing(StudioSession& session) {
  if (session.pairing && session.pairing->matches(session.document)) return {};
  session.pairing.reset();
  Result<editor::RetargetPairing> pairing = editor::prepareRetargetPairing(session.document);
  if (!pairing) {
    session.pairingError = pairing.error().toString();
    return pairing.error();
  }
  session.pairingError.clear();
  session.pairing = std::move(*pairing);
  return {};
}

Status setChainSource(StudioSession& session, const ChainEnds& target, const ChainEnds& source) {
  if (Status status = ensurePairing(session); !status) return retargetLogged(session, status);
  const editor::RetargetPairing& pairing = *session.pairing;
  const auto isTarget = [&](const editor::PairingLimb& limb) {
    return retargetSameEnds(limb.ends, target.root, target.effector);
  };
  const auto targetLimb = std::find_if(pairing.targetLimbs.begin(), pairing.targetLimbs.end(), isTarget);
  const bool sourceKnown = std::any_of(
      pairing.sourceLimbs.begin(), pairing.sourceLimbs.end(),
      [&](const auto& limb) { return retargetSameEnds(limb.ends, source.root, source.effector); });
  if (targetLimb == pairing.targetLimbs.end() || !sourceKnown) {
    return retargetLogged(
        session, makeError(ErrorCode::kUsage, "expected a target chain " + target.root + " → " +
                                                  target.effector + " and a source chain " + source.root +
                                                  " → " + source.effector + " among the limbs, found none"));
  }
  ChainMap map = editor::effectiveChainMap(session.document, pairing);
  // One to one: the source chain leaves any pair it drove before.
  std::erase_if(map.pairs, [&](const ChainPair& pair) {
    return retargetSameEnds(ChainEnds{pair.sourceRoot, pair.sourceEffector}, source.root, source.effector) &&
           !retargetSameEnds(ChainEnds{pair.targetRoot, pair.targetEffector}, target.root, target.effector);
  });
  auto pair = std::find_if(map.pairs.begin(), map.pairs.end(), [&](const ChainPair& each) {
    return retargetSameEnds(ChainEnds{each.targetRoot, each.targetEffector}, target.root, target.effector);
  });
  if (pair == map.pairs.end()) {
    pair = map.pairs.insert(map.pairs.end(), ChainPair{});
    pair->label = targetLimb->label;
    pair->targetRoot = target.root;
    pair->targetEffector = target.effector;
  }
  pair->sourceRoot = source.root;
  pair->sourceEffector = source.effector;
  pair->sourceJoints.clear();
  pair->targetJoints.clear();
  pair->score = editor::pairScore(pairing, source, target);
  pair->terms = MatchTerms{};
  std::erase_if(map.unmatchedTarget,
                [&](const ChainEnds& ends) { return retargetSameEnds(ends, target.root, target.effector); });
  std::erase_if(map.unmatchedSource,
                [&](const ChainEnds& ends) { return retargetSameEnds(ends, source.root, source.effector); });
  return retargetApplyMap(session, std::move(map), std::string("Map ") + toString(targetLimb->label));
}

Status dropChainPair(StudioSession& session, const ChainEnds& target) {
  if (Status status = ensurePairing(session); !status) return retargetLogged(session, status);
  ChainMap map = editor::effectiveChainMap(session.document, *session.pairing);
  const auto pair = std::find_if(map.pairs.begin(), map.pairs.end(), [&](const ChainPair& each) {
    return retargetSameEnds(ChainEnds{each.targetRoot, each.targetEffector}, target.root, target.effector);
  });
  if (pair == map.pairs.end()) {
    return retargetLogged(session,
                          makeError(ErrorCode::kUsage, "expected a pair driving " + target.root + " → " +
                                                           target.effector + ", found none"));
  }
  const std::string what = std::string("Drop ") + toString(pair->label);
  map.unmatchedTarget.push_back(ChainEnds{pair->targetRoot, pair->targetEffector});
  map.unmatchedSource.push_back(ChainEnds{pair->sourceRoot, pair->sourceEffector});
  map.pairs.erase(pair);
  return retargetApplyMap(session, std::move(map), what);
}

Status useAutomaticChainMap(StudioSession& session) {
  editor::RetargetSetup setup = session.document.retarget;
  setup.map.reset();
  setup.mapOrigin.clear();
  return retargetLogged(session,
                        session.history.execute(session.document, std::make_unique<editor::SetRetargetSetup>(
                                                                      setup, "Automatic chain map")));
}

Status loadChainMapFile(StudioSession& session, const std::string& path) {
  Result<ChainMapFile> loaded = loadChainMap(path);
  if (!loaded) return retargetLogged(session, loaded.error());
  for (const std::string& warning : loaded->warnings) session.log.warning(warning);
  editor::RetargetSetup setup = session.document.retarget;
  setup.map = std::move(loaded->map);
  setup.mapOrigin = path;
  session.log.info("loaded chain map " + path);
  return retargetLogged(
      session, session.history.execute(session.document,
                                       std::make_unique<editor::SetRetargetSetup>(setup, "Load chain map")));
}

Status saveChainMapFile(StudioSession& session, const std::string& path) {
  if (Status status = ensurePairing(session); !status) return retargetLogged(session, status);
  if (Status status = saveChainMap(editor::effectiveChainMap(session.document, *session.pairing), path);
      !status) {
    return retargetLogged(session, status);
  }
  session.log.info("saved chain map " + path);
  return {};
}

Status retargetNow(StudioSession& session) {
  if (Status status = ensurePairing(session); !status) return retargetLogged(session, status);
  Result<editor::RetargetRunInput> input = editor::retargetRunInput(session.document, *session.pairing);
  if (!input) return retargetLogged(session, input.error());
  const std::string label =
      "Retargeting " + input->source.character.name + " onto " + input->target.character.name;
  return startJob(
      session, label,
      [input =
           std::move(*input)](const ProgressCallback& progress) -> Result<std::unique_ptr<editor::Command>> {
        Result<editor::DocumentCharacter> result = editor::runRetarget(input, progress);
        if (!result) return result.error();
        return std::unique_ptr<editor::Command>(std::make_unique<editor::AddCharacter>(std::move(*result)));
      });
}

}  // namespace rigforge::studio
