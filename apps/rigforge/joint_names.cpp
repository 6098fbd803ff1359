#include "joint_names.hpp"

#include <algorithm>
#include <cctype>
#include <cstddef>

namespace rigforge::cli {

namespace {

std::string lowered(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Levenshtein distance between two strings (one row of the table at a time).
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The part of a name after its last ':' (the whole name when it has none).
std::string withoutPrefix(const std::string& name) { return name.substr(name.rfind(':') + 1); }

std::string quotedName(std::string_view text) { return "\"" + std::string(text) + "\""; }

Error unknownJoint(const std::vector<std::string>& names, const std::string& name,
                   const std::string& argument, const std::string& file) {
  return makeError(ErrorCode::kUsage,
                   "expected the name of one of its joints, found " + quotedName(name) +
                       "; close matches: " + closeJointNames(names, name),
                   file, argument);
}

}  // namespace

std::string closeJointNames(const std::vector<std::string>& names, std::string_view wanted) {
  const std::string key = lowered(wanted);
  // Distance between two names, each also taken without its namespace prefix ("mixamorig:LeftHand" is as
  // close to "LeftHand" as "LeftHand" itself).
  const auto distance = [&key](const std::string& name) {
    size_t best = std::string::npos;
    for (const std::string& a : {key, withoutPrefix(key)}) {
      for (const std::string& b : {name, withoutPrefix(name)}) best = std::min(best, editDistance(a, b));
    }
    return best;
  };
  std::vector<std::pair<size_t, size_t>> ranked;  // (distance, index in `names`)
  for (size_t n = 0; n < names.size(); ++n) ranked.emplace_back(distance(lowered(names[n])), n);
  const size_t shown = std::min<size_t>(3, ranked.size());
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(shown), ranked.end());
  std::string list;
  for (size_t k = 0; k < shown; ++k) list += (k == 0 ? "" : ", ") + quotedName(names[ranked[k].second]);
  return list.empty() ? "none" : list;
}

Result<int> findArgumentJoint(const Skeleton& skeleton, const std::string& name, const std::string& argument,
                              const std::string& file) {
  const int joint = skeleton.findJoint(name);
  if (joint >= 0) return joint;
  return unknownJoint(skeleton.jointNames, name, argument, file);
}

Status requireCharacterJoint(const Character& character, const std::string& name, const std::string& argument,
                             const std::string& file) {
  std::vector<std::string> names;
  for (const Skeleton& skeleton : character.skeletons) {
    if (skeleton.findJoint(name) >= 0) return {};
    names.insert(names.end(), skeleton.jointNames.begin(), skeleton.jointNames.end());
  }
  return unknownJoint(names, name, argument, file);
}

Result<JointPair> splitJointPair(const Skeleton& skeleton, const std::string& text,
                                 const std::string& argument, const std::string& file) {
  std::vector<JointPair> matches;
  std::string tried;
  // The side that was not a joint in a split whose other side was, for the close matches.
  std::string missing = text;
  for (size_t colon = text.find(':'); colon != std::string::npos; colon = text.find(':', colon + 1)) {
    JointPair pair{text.substr(0, colon), text.substr(colon + 1)};
    const bool root = skeleton.findJoint(pair.root) >= 0;
    const bool effector = skeleton.findJoint(pair.effector) >= 0;
    tried += (tried.empty() ? "" : ", ") + quotedName(pair.root) + " + " + quotedName(pair.effector);
    if (root && effector) {
      matches.push_back(std::move(pair));
    } else if (root != effector) {
      missing = root ? pair.effector : pair.root;
    }
  }
  if (matches.size() == 1) return matches.front();
  if (matches.empty() && skeleton.findJoint(text) >= 0) {
    return makeError(ErrorCode::kUsage,
                     "expected ROOT:EFFECTOR, found one joint name, " + quotedName(text) +
                         "; give its effector as " + quotedName(text + ":EFFECTOR") +
                         " or with --to EFFECTOR",
                     file, argument);
  }
  if (tried.empty()) {
    return makeError(
        ErrorCode::kUsage,
        "expected ROOT:EFFECTOR (two joint names joined by ':'), or ROOT with --to EFFECTOR, found " +
            quotedName(text) + "; close matches: " + closeJointNames(skeleton.jointNames, text),
        file, argument);
  }
  if (matches.empty()) {
    return makeError(ErrorCode::kUsage,
                     "expected ROOT:EFFECTOR naming two joints, found " + quotedName(text) + " (tried " +
                         tried + "); close matches for " + quotedName(missing) + ": " +
                         closeJointNames(skeleton.jointNames, missing),
                     file, argument);
  }
  std::string ways;
  for (const JointPair& pair : matches) {
    ways += (ways.empty() ? "" : ", ") + quotedName(pair.root) + " + " + quotedName(pair.effector);
  }
  return makeError(ErrorCode::kUsage,
                   "expected ROOT:EFFECTOR naming two joints one way, found " + quotedName(text) +
                       " naming " + std::to_string(matches.size()) + " pairs (" + ways +
                       "); give ROOT with --to EFFECTOR",
                   file, argument);
}

}  // namespace rigforge::cli
