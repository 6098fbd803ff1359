#include "rigforge/armature/chain_map_file.hpp"

#include <algorithm>
#include <cmath>

#include "rigforge/document/json_document.hpp"

namespace rigforge {

namespace {

using nlohmann::json;

constexpr int kChainMapVersion = 1;

json endsJson(const std::string& root, const std::string& effector) {
  return json{{"root", root}, {"effector", effector}};
}

json termsJson(const MatchTerms& t) {
  json terms = {{"effector", t.effector},
                {"root", t.root},
                {"direction", t.direction},
                {"length", t.length},
                {"connectivity", t.connectivity},
                {"symmetry", t.symmetry},
                {"label", t.label}};
  terms["name"] = t.name >= 0.0f ? json(t.name) : json(nullptr);
  return terms;
}

// Reads and checks parsed values, remembering the first error and every unknown key.
class MapReader {
 public:
  MapReader(std::string file, std::vector<std::string>& warnings)
      : file_(std::move(file)), warnings_(warnings) {}

  Status fail(const std::string& path, const std::string& message) {
    return makeError(ErrorCode::kInvalidData, message, file_, path);
  }

  void warnUnknown(const JsonFieldReader& reader) {
    for (const std::string& key : reader.unknownKeys()) warnings_.push_back(file_ + ": unknown key " + key);
  }

  Status readEnds(const json& object, const std::string& path, std::string& root, std::string& effector) {
    JsonFieldReader reader(object, path, file_);
    root = reader.require<std::string>("root");
    effector = reader.require<std::string>("effector");
    if (!reader.status()) return reader.status();
    if (root.empty()) return fail(path + "/root", "expected a joint name, found \"\"");
    if (effector.empty()) return fail(path + "/effector", "expected a joint name, found \"\"");
    warnUnknown(reader);
    return {};
  }

  Status readScore(const json& object, const std::string& key, const std::string& path, float& value,
                   bool allowNull) {
    if (!object.contains(key)) return {};
    const json& item = object.at(key);
    if (allowNull && item.is_null()) {
      value = -1.0f;
      return {};
    }
    if (!item.is_number()) return fail(path + "/" + key, "expected a number in [0, 1], found " + item.dump());
    const double number = item.get<double>();
    if (!std::isfinite(number) || number < 0.0 || number > 1.0) {
      return fail(path + "/" + key, "expected a number in [0, 1], found " + item.dump());
    }
    value = static_cast<float>(number);
    return {};
  }

  Status readTerms(const json& object, const std::string& path, MatchTerms& terms) {
    if (!object.is_object()) return fail(path, "expected an object of term scores, found " + object.dump());
    const std::pair<const char*, float*> fields[] = {{"effector", &terms.effector},
                                                     {"root", &terms.root},
                                                     {"direction", &terms.direction},
                                                     {"length", &terms.length},
                                                     {"connectivity", &terms.connectivity},
                                                     {"symmetry", &terms.symmetry},
                                                     {"label", &terms.label}};
    JsonFieldReader reader(object, path, file_);
    for (const auto& [key, value] : fields) {
      reader.get<json>(key, json());
      if (Status status = readScore(object, key, path, *value, false); !status) return status;
    }
    reader.get<json>("name", json());
    if (Status status = readScore(object, "name", path, terms.name, true); !status) return status;
    warnUnknown(reader);
    return {};
  }

  Status readPair(const json& object, const std::string& path, ChainPair& pair) {
    JsonFieldReader reader(object, path, file_);
    const std::string label = reader.require<std::string>("label");
    const json source = reader.require<json>("source");
    const json target = reader.require<json>("target");
    reader.get<json>("score", json());
    const json terms = reader.get<json>("terms", json());
    if (!reader.status()) return reader.status();
    const std::optional<LimbLabel> parsed = parseLimbLabel(label);
    if (!parsed) {
      return fail(path + "/label",
                  "expected a limb label (spine, neck, arm.L, leg.R, thumb.L, …, tail, other), "
                  "found '" +
                      label + "'");
    }
    pair.label = *parsed;
    if (Status status = readEnds(source, path + "/source", pair.sourceRoot, pair.sourceEffector); !status) {
      return status;
    }
    if (Status status = readEnds(target, path + "/target", pair.targetRoot, pair.targetEffector); !status) {
      return status;
    }
    if (Status status = readScore(object, "score", path, pair.score, false); !status) return status;
    if (!terms.is_null()) {
      if (Status status = readTerms(terms, path + "/terms", pair.terms); !status) return status;
    }
    warnUnknown(reader);
    return {};
  }

  Status readEndsList(const json& list, const std::string& path, std::vector<ChainEnds>& out) {
    if (!list.is_array()) return fail(path, "expected an array of chains, found " + list.dump());
    for (size_t i = 0; i < list.size(); ++i) {
      ChainEnds ends;
      if (Status status = readEnds(list[i], path + "/" + std::to_string(i), ends.root, ends.effector);
          !status) {
        return status;
      }
      out.push_back(std::move(ends));
    }
    return {};
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string>& warnings_;
};

// The joints from `root` down to `effector` (root first), or empty when `effector` does not descend from it.
std::vector<int> chainBetween(const std::vector<int>& parents, int root, int effector) {
  std::vector<int> chain;
  for (int joint = effector; joint != kNoParent; joint = parents[static_cast<size_t>(joint)]) {
    chain.push_back(joint);
    if (joint == root) {
      std::reverse(chain.begin(), chain.end());
      return chain;
    }
  }
  return {};
}

int findIndex(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

int limbWithJoints(const LimbSet& set, const std::vector<int>& joints) {
  for (size_t i = 0; i < set.limbs.size(); ++i) {
    if (set.limbs[i].joints == joints) return static_cast<int>(i);
  }
  return -1;
}

Status resolveSide(const ArmatureAnalysis& analysis, const std::string& root, const std::string& effector,
                   const std::string& file, const std::string& path, const char* side,
                   std::vector<int>& joints, int& limb) {
  const int rootIndex = findIndex(analysis.jointNames, root);
  if (rootIndex < 0) {
    return makeError(ErrorCode::kInvalidData,
                     std::string("expected a joint of the ") + side + " skeleton '" + analysis.skeletonName +
                         "', found '" + root + "'",
                     file, path + "/root");
  }
  const int effectorIndex = findIndex(analysis.jointNames, effector);
  if (effectorIndex < 0) {
    return makeError(ErrorCode::kInvalidData,
                     std::string("expected a joint of the ") + side + " skeleton '" + analysis.skeletonName +
                         "', found '" + effector + "'",
                     file, path + "/effector");
  }
  joints = chainBetween(analysis.parents, rootIndex, effectorIndex);
  if (joints.empty()) {
    return makeError(
        ErrorCode::kInvalidData,
        "expected '" + effector + "' to descend from '" + root + "' (a chain), found it elsewhere", file,
        path + "/effector");
  }
  limb = limbWithJoints(analysis.limbs, joints);
  return {};
}

JsonDocument chainMapDocument(const ChainMap& map) {
  JsonDocument document{"chain-map", kChainMapVersion, json::object()};
  json& body = document.body;
  body["source"] = map.source;
  body["target"] = map.target;
  json chains = json::array();
  for (const ChainPair& pair : map.pairs) {
    chains.push_back({{"label", toString(pair.label)},
                      {"source", endsJson(pair.sourceRoot, pair.sourceEffector)},
                      {"target", endsJson(pair.targetRoot, pair.targetEffector)},
                      {"score", pair.score},
                      {"terms", termsJson(pair.terms)}});
  }
  body["chains"] = std::move(chains);
  json unmatchedSource = json::array();
  json unmatchedTarget = json::array();
  for (const ChainEnds& ends : map.unmatchedSource)
    unmatchedSource.push_back(endsJson(ends.root, ends.effector));
  for (const ChainEnds& ends : map.unmatchedTarget)
    unmatchedTarget.push_back(endsJson(ends.root, ends.effector));
  body["unmatched"] = {{"source", std::move(unmatchedSource)}, {"target", std::move(unmatchedTarget)}};
  return document;
}

}  // namespace

Result<std::string> chainMapToText(const ChainMap& map) { return chainMapDocument(map).dump(); }

Status saveChainMap(const ChainMap& map, const std::string& path) {
  return saveJsonDocument(chainMapDocument(map), path);
}

Result<ChainMapFile> parseChainMap(std::string_view text, const std::string& nameForErrors) {
  Result<JsonDocument> document = parseJsonDocument(text, nameForErrors, "chain-map", kChainMapVersion);
  if (!document) return document.error();
  ChainMapFile file;
  MapReader mapReader(nameForErrors, file.warnings);
  JsonFieldReader reader(document->body, "", nameForErrors);
  reader.get<std::string>("rigforge", "");
  reader.get<int>("version", 0);
  ChainMap map;
  map.source = reader.get<std::string>("source", "");
  map.target = reader.get<std::string>("target", "");
  const json chains = reader.require<json>("chains");
  const json unmatched = reader.get<json>("unmatched", json::object());
  if (!reader.status()) return reader.status().error();
  if (!chains.is_array())
    return mapReader.fail("/chains", "expected an array of chain pairs, found " + chains.dump()).error();
  for (size_t i = 0; i < chains.size(); ++i) {
    ChainPair pair;
    if (Status status = mapReader.readPair(chains[i], "/chains/" + std::to_string(i), pair); !status) {
      return status.error();
    }
    map.pairs.push_back(std::move(pair));
  }
  JsonFieldReader unmatchedReader(unmatched, "/unmatched", nameForErrors);
  const json unmatchedSource = unmatchedReader.get<json>("source", json::array());
  const json unmatchedTarget = unmatchedReader.get<json>("target", json::array());
  if (!unmatchedReader.status()) return unmatchedReader.status().error();
  if (Status status = mapReader.readEndsList(unmatchedSource, "/unmatched/source", map.unmatchedSource);
      !status) {
    return status.error();
  }
  if (Status status = mapReader.readEndsList(unmatchedTarget, "/unmatched/target", map.unmatchedTarget);
      !status) {
    return status.error();
  }
  mapReader.warnUnknown(unmatchedReader);
  mapReader.warnUnknown(reader);
  file.map = std::move(map);
  return file;
}

Result<ChainMapFile> loadChainMap(const std::string& path) {
  Result<JsonDocument> document = loadJsonDocument(path, "chain-map", kChainMapVersion);
  if (!document) return document.error();
  return parseChainMap(document->dump(), path);
}

Status resolveChainMap(ChainMap& map, const ArmatureAnalysis& source, const ArmatureAnalysis& target,
                       const std::string& nameForErrors) {
  std::vector<bool> sourceUsed(source.jointNames.size(), false);
  std::vector<bool> targetUsed(target.jointNames.size(), false);
  for (size_t i = 0; i < map.pairs.size(); ++i) {
    ChainPair& pair = map.pairs[i];
    const std::string path = "/chains/" + std::to_string(i);
    if (Status status = resolveSide(source, pair.sourceRoot, pair.sourceEffector, nameForErrors,
                                    path + "/source", "source", pair.sourceJoints, pair.sourceLimb);
        !status) {
      return status;
    }
    if (Status status = resolveSide(target, pair.targetRoot, pair.targetEffector, nameForErrors,
                                    path + "/target", "target", pair.targetJoints, pair.targetLimb);
        !status) {
      return status;
    }
    for (const auto& [joints, used, side] : {std::tuple{&pair.sourceJoints, &sourceUsed, "source"},
                                             std::tuple{&pair.targetJoints, &targetUsed, "target"}}) {
      for (int joint : *joints) {
        if ((*used)[static_cast<size_t>(joint)]) {
          return makeError(ErrorCode::kInvalidData,
                           std::string("expected each ") + side + " joint in one chain only, found '" +
                               (side[0] == 's' ? source : target).jointNames[static_cast<size_t>(joint)] +
                               "' in two",
                           nameForErrors, path + "/" + side);
        }
        (*used)[static_cast<size_t>(joint)] = true;
      }
    }
  }
  return {};
}

}  // namespace rigforge
