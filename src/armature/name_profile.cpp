#include "rigforge/armature/name_profile.hpp"

#include <algorithm>
#include <map>
#include <mutex>

#include "name_tokens.hpp"
#include "rigforge/document/json_document.hpp"

namespace rigforge::embedded {
extern const std::size_t profilesCount;
extern const char* const profilesNames[];
extern const char* const profilesTexts[];
}  // namespace rigforge::embedded

namespace rigforge {

namespace {

using armature_detail::nameKey;

constexpr int kProfileVersion = 1;

// Whether `text` starts with the non-empty `prefix` and goes on after it, ASCII letters compared without
// case.
bool startsWithAnyCase(std::string_view text, std::string_view prefix) {
  if (prefix.empty() || text.size() <= prefix.size()) return false;
  const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
  for (size_t i = 0; i < prefix.size(); ++i) {
    if (lower(text[i]) != lower(prefix[i])) return false;
  }
  return true;
}

// The comparison key of `jointName` under `profile`'s prefixes.
std::string profileKey(const NameProfile& profile, std::string_view jointName) {
  for (const std::string& prefix : profile.prefixes) {
    if (startsWithAnyCase(jointName, prefix)) return nameKey(jointName.substr(prefix.size()));
  }
  return nameKey(jointName);
}

Status readNames(const nlohmann::json& value, const std::string& path, const std::string& file,
                 std::vector<std::string>& names) {
  if (value.is_string()) {
    names.push_back(value.get<std::string>());
  } else if (value.is_array() && !value.empty()) {
    for (size_t i = 0; i < value.size(); ++i) {
      if (!value[i].is_string() || value[i].get<std::string>().empty()) {
        return makeError(ErrorCode::kInvalidData, "expected a non-empty joint name string", file,
                         path + "/" + std::to_string(i));
      }
      names.push_back(value[i].get<std::string>());
    }
  } else {
    return makeError(ErrorCode::kInvalidData, "expected a joint name or a non-empty array of names", file,
                     path);
  }
  for (const std::string& name : names) {
    if (nameKey(name).empty()) {
      return makeError(ErrorCode::kInvalidData,
                       "expected a name with a letter or digit, found '" + name + "'", file, path);
    }
  }
  return {};
}

}  // namespace

std::optional<CanonicalJoint> NameProfile::find(std::string_view jointName) const {
  const std::string key = profileKey(*this, jointName);
  const auto it = std::lower_bound(keys.begin(), keys.end(), key,
                                   [](const auto& entry, const std::string& k) { return entry.first < k; });
  if (it == keys.end() || it->first != key) return std::nullopt;
  return it->second;
}

std::string NameProfile::jointName(CanonicalJoint joint, bool withPrefix) const {
  const size_t index = static_cast<size_t>(joint);
  if (index >= jointNames.size() || jointNames[index].empty()) return {};
  const std::string& preferred = jointNames[index].front();
  return withPrefix && !prefixes.empty() ? prefixes.front() + preferred : preferred;
}

Result<NameProfileFile> parseNameProfile(std::string_view text, const std::string& nameForErrors) {
  Result<JsonDocument> document = parseJsonDocument(text, nameForErrors, "name-profile", kProfileVersion);
  if (!document) return document.error();
  const nlohmann::json& body = document->body;
  JsonFieldReader reader(body, "", nameForErrors);
  reader.get<std::string>("rigforge", "");
  reader.get<int>("version", 0);
  NameProfile profile;
  profile.name = reader.require<std::string>("name");
  profile.description = reader.get<std::string>("description", "");
  profile.prefixes = reader.get<std::vector<std::string>>("prefixes", {});
  const nlohmann::json joints = reader.require<nlohmann::json>("joints");
  if (!reader.status()) return reader.status().error();
  if (profile.name.empty()) {
    return makeError(ErrorCode::kInvalidData, "expected a non-empty profile name, found \"\"", nameForErrors,
                     "/name");
  }
  if (!joints.is_object() || joints.empty()) {
    return makeError(ErrorCode::kInvalidData, "expected an object mapping canonical joints to names",
                     nameForErrors, "/joints");
  }
  profile.jointNames.resize(kCanonicalJointCount);
  for (const auto& item : joints.items()) {
    const std::string path = "/joints/" + item.key();
    const std::optional<CanonicalJoint> joint = parseCanonicalJoint(item.key());
    if (!joint) {
      return makeError(
          ErrorCode::kInvalidData,
          "expected a canonical joint name (hips, spine0, upperArm.L, …), found '" + item.key() + "'",
          nameForErrors, path);
    }
    std::vector<std::string>& names = profile.jointNames[static_cast<size_t>(*joint)];
    if (Status status = readNames(item.value(), path, nameForErrors, names); !status) return status.error();
    for (const std::string& name : names) profile.keys.emplace_back(profileKey(profile, name), *joint);
  }
  std::sort(profile.keys.begin(), profile.keys.end());
  for (size_t i = 1; i < profile.keys.size(); ++i) {
    if (profile.keys[i].first == profile.keys[i - 1].first &&
        profile.keys[i].second != profile.keys[i - 1].second) {
      return makeError(ErrorCode::kInvalidData,
                       "expected each name to mean one joint, found '" + profile.keys[i].first +
                           "' for both " + toString(profile.keys[i - 1].second) + " and " +
                           toString(profile.keys[i].second),
                       nameForErrors, "/joints");
    }
  }
  NameProfileFile file;
  file.profile = std::move(profile);
  for (const std::string& key : reader.unknownKeys())
    file.warnings.push_back(nameForErrors + ": unknown key " + key);
  return file;
}

std::span<const NameProfile> builtinNameProfiles() {
  static const std::vector<NameProfile> profiles = [] {
    const std::vector<std::string_view> order = {"mixamo", "cmu",   "biovision", "vrm",
                                                 "unity",  "godot", "smpl",      "unreal"};
    std::vector<NameProfile> parsed;
    for (size_t i = 0; i < embedded::profilesCount; ++i) {
      Result<NameProfileFile> file = parseNameProfile(embedded::profilesTexts[i], embedded::profilesNames[i]);
      // The embedded files are tested (name_profile_test); a broken one is skipped rather than aborting.
      if (file) parsed.push_back(std::move(file->profile));
    }
    const auto rank = [&](const NameProfile& p) {
      return static_cast<size_t>(std::find(order.begin(), order.end(), p.name) - order.begin());
    };
    std::stable_sort(parsed.begin(), parsed.end(),
                     [&](const NameProfile& a, const NameProfile& b) { return rank(a) < rank(b); });
    return parsed;
  }();
  return profiles;
}

const NameProfile* findNameProfile(std::string_view name) {
  for (const NameProfile& profile : builtinNameProfiles()) {
    if (profile.name == name) return &profile;
  }
  return nullptr;
}

Result<std::string> profileJointName(std::string_view profile, CanonicalJoint joint, bool withPrefix) {
  const NameProfile* found = findNameProfile(profile);
  if (!found) {
    return makeError(ErrorCode::kUsage,
                     "expected a built-in name profile (mixamo, cmu, biovision, vrm, unity, "
                     "godot, smpl, unreal), found '" +
                         std::string(profile) + "'");
  }
  std::string name = found->jointName(joint, withPrefix);
  if (name.empty()) {
    return makeError(ErrorCode::kUnsupported, "expected profile '" + found->name + "' to name joint " +
                                                  toString(joint) + ", found no such joint in it");
  }
  return name;
}

std::map<std::string, std::string> profileRenaming(const NameProfile& from, const NameProfile& to) {
  std::map<std::string, std::string> names;
  for (size_t c = 0; c < from.jointNames.size(); ++c) {
    const std::string renamed = to.jointName(static_cast<CanonicalJoint>(c));
    if (renamed.empty()) continue;
    for (const std::string& name : from.jointNames[c]) {
      names.emplace(name, renamed);
      for (const std::string& prefix : from.prefixes) names.emplace(prefix + name, renamed);
    }
  }
  return names;
}

ProfileMatch detectNameProfile(const Skeleton& skeleton, const std::vector<bool>& consider, float threshold,
                               std::span<const NameProfile> profiles) {
  ProfileMatch best;
  best.canonical.assign(static_cast<size_t>(skeleton.jointCount()), std::nullopt);
  int bestExact = -1;
  for (const NameProfile& profile : profiles) {
    int matched = 0;
    int considered = 0;
    int exact = 0;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
      if (!consider.empty() &&
          (j >= static_cast<int>(consider.size()) || !consider[static_cast<size_t>(j)])) {
        continue;
      }
      ++considered;
      const std::string& jointName = skeleton.jointNames[static_cast<size_t>(j)];
      const std::optional<CanonicalJoint> joint = profile.find(jointName);
      if (!joint) continue;
      ++matched;
      const auto& names = profile.jointNames[static_cast<size_t>(*joint)];
      const bool exactCase = std::any_of(names.begin(), names.end(), [&](const std::string& n) {
        return jointName.size() >= n.size() &&
               jointName.compare(jointName.size() - n.size(), n.size(), n) == 0;
      });
      if (exactCase) ++exact;
    }
    const float fraction =
        considered > 0 ? static_cast<float>(matched) / static_cast<float>(considered) : 0.0f;
    if (matched == 0) continue;
    if (fraction > best.fraction || (fraction == best.fraction && exact > bestExact)) {
      best.fraction = fraction;
      best.matched = matched;
      best.considered = considered;
      best.bestName = profile.name;
      best.profile = &profile;
      bestExact = exact;
    }
  }
  if (best.profile) {
    for (int j = 0; j < skeleton.jointCount(); ++j) {
      best.canonical[static_cast<size_t>(j)] =
          best.profile->find(skeleton.jointNames[static_cast<size_t>(j)]);
    }
    if (best.fraction < threshold) best.profile = nullptr;
  }
  return best;
}

std::optional<CanonicalJoint> guessCanonicalJoint(std::string_view jointName) {
  for (const NameProfile& profile : builtinNameProfiles()) {
    if (std::optional<CanonicalJoint> joint = profile.find(jointName)) return joint;
  }
  return std::nullopt;
}

}  // namespace rigforge
