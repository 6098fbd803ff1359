#include "rignet_format.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "rigforge/core/skeleton.hpp"

namespace rigforge {
namespace {

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t at = 0;
  while (at < line.size()) {
    while (at < line.size() && (line[at] == ' ' || line[at] == '\t' || line[at] == '\r')) ++at;
    size_t end = at;
    while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != '\r') ++end;
    if (end > at) fields.push_back(line.substr(at, end - at));
    at = end;
  }
  return fields;
}

bool parseFloat(std::string_view text, float& out) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(out);
}

bool parseIndex(std::string_view text, int& out) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

// Parser state for one rig file: joints by name, and the facts collected so far.
class RigNetParser {
 public:
  RigNetParser(std::string fileName, int vertexCount)
      : file_(std::move(fileName)), vertexCount_(vertexCount) {
    rig_.skin.resize(static_cast<size_t>(vertexCount));
  }

  Status line(int number, std::string_view text) {
    const std::vector<std::string_view> fields = splitFields(text);
    if (fields.empty() || fields[0].front() == '#') return {};
    line_ = number;
    if (fields[0] == "joints") return joint(fields);
    if (fields[0] == "root") return root(fields);
    if (fields[0] == "hier") return hierarchy(fields);
    if (fields[0] == "skin") return skin(fields);
    return fail("expected a record joints, root, hier or skin, found \"" + std::string(fields[0]) + "\"");
  }

  Result<ExternalRig> finish() {
    line_ = 0;
    if (rig_.jointNames.empty()) return fail("expected at least one joints record, found none");
    if (root_ < 0) return fail("expected a root record, found none");
    for (size_t j = 0; j < rig_.parents.size(); ++j) {
      if (static_cast<int>(j) != root_ && rig_.parents[j] == kNoParent) {
        return fail("expected every joint but the root to have a parent (hier record), found none for \"" +
                    rig_.jointNames[j] + "\"");
      }
    }
    for (size_t j = 0; j < rig_.parents.size(); ++j) {
      int steps = 0;
      for (int at = static_cast<int>(j); at != root_; at = rig_.parents[at]) {
        if (at == kNoParent || ++steps > static_cast<int>(rig_.parents.size())) {
          return fail("expected the hier records to form one tree under the root, found a cycle through \"" +
                      rig_.jointNames[j] + "\"");
        }
      }
    }
    return std::move(rig_);
  }

 private:
  Error fail(const std::string& message) const {
    return makeError(ErrorCode::kParse, message, file_, line_ > 0 ? std::to_string(line_) : std::string());
  }

  Result<int> jointNamed(std::string_view name) const {
    const auto found = byName_.find(std::string(name));
    if (found == byName_.end()) {
      return fail("expected a joint declared by a joints record, found \"" + std::string(name) + "\"");
    }
    return found->second;
  }

  Status joint(const std::vector<std::string_view>& fields) {
    if (fields.size() != 5)
      return fail("expected joints NAME x y z, found " + std::to_string(fields.size()) + " fields");
    Vec3 position;
    for (int axis = 0; axis < 3; ++axis) {
      if (!parseFloat(fields[2 + axis], position[axis])) {
        return fail("expected a finite coordinate, found \"" + std::string(fields[2 + axis]) + "\"");
      }
    }
    const std::string name(fields[1]);
    if (!byName_.emplace(name, static_cast<int>(rig_.jointNames.size())).second) {
      return fail("expected unique joint names, found \"" + name + "\" twice");
    }
    rig_.jointNames.push_back(name);
    rig_.positions.push_back(position);
    rig_.parents.push_back(kNoParent);
    return {};
  }

  Status root(const std::vector<std::string_view>& fields) {
    if (fields.size() != 2)
      return fail("expected root NAME, found " + std::to_string(fields.size()) + " fields");
    if (root_ >= 0) return fail("expected one root record, found a second");
    Result<int> joint = jointNamed(fields[1]);
    if (!joint) return joint.error();
    if (rig_.parents[*joint] != kNoParent) return fail("expected the root to have no parent");
    root_ = *joint;
    return {};
  }

  Status hierarchy(const std::vector<std::string_view>& fields) {
    if (fields.size() != 3)
      return fail("expected hier PARENT CHILD, found " + std::to_string(fields.size()) + " fields");
    Result<int> parent = jointNamed(fields[1]);
    if (!parent) return parent.error();
    Result<int> child = jointNamed(fields[2]);
    if (!child) return child.error();
    if (*child == root_)
      return fail("expected the root to have no parent, found hier " + std::string(fields[1]) + " " +
                  std::string(fields[2]));
    if (rig_.parents[*child] != kNoParent || *parent == *child) {
      return fail("expected one parent per joint, found another for \"" + std::string(fields[2]) + "\"");
    }
    rig_.parents[*child] = *parent;
    return {};
  }

  Status skin(const std::vector<std::string_view>& fields) {
    if (fields.size() < 4 || fields.size() % 2 != 0) {
      return fail("expected skin VERTEX JOINT WEIGHT [JOINT WEIGHT …], found " +
                  std::to_string(fields.size()) + " fields");
    }
    int vertex = -1;
    if (!parseIndex(fields[1], vertex) || vertex < 0 || vertex >= vertexCount_) {
      return fail("expected a vertex index in [0, " + std::to_string(vertexCount_) + "), found \"" +
                  std::string(fields[1]) + "\"");
    }
    auto& weights = rig_.skin[vertex];
    if (!weights.empty())
      return fail("expected one skin record per vertex, found a second for vertex " + std::to_string(vertex));
    for (size_t at = 2; at < fields.size(); at += 2) {
      Result<int> joint = jointNamed(fields[at]);
      if (!joint) return joint.error();
      float weight = 0.0f;
      if (!parseFloat(fields[at + 1], weight) || weight < 0.0f) {
        return fail("expected a finite weight ≥ 0, found \"" + std::string(fields[at + 1]) + "\"");
      }
      weights.emplace_back(*joint, weight);
    }
    return {};
  }

  std::string file_;
  int vertexCount_ = 0;
  int line_ = 0;
  int root_ = -1;
  ExternalRig rig_;
  std::unordered_map<std::string, int> byName_;
};

}  // namespace

Result<ExternalRig> parseRigNetRig(std::string_view text, const std::string& fileName, int vertexCount) {
  RigNetParser parser(fileName, vertexCount);
  int number = 0;
  size_t at = 0;
  while (at <= text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    ++number;
    if (Status status = parser.line(number, text.substr(at, end - at)); !status) {
      return status.error();
    }
    at = end + 1;
  }
  return parser.finish();
}

Result<std::string> rigNetRigToText(const ExternalRig& rig) {
  std::ostringstream out;
  out.precision(9);
  for (size_t j = 0; j < rig.jointNames.size(); ++j) {
    out << "joints " << rig.jointNames[j] << ' ' << rig.positions[j].x() << ' ' << rig.positions[j].y() << ' '
        << rig.positions[j].z() << '\n';
  }
  for (size_t j = 0; j < rig.parents.size(); ++j) {
    if (rig.parents[j] == kNoParent) out << "root " << rig.jointNames[j] << '\n';
  }
  for (size_t j = 0; j < rig.parents.size(); ++j) {
    if (rig.parents[j] != kNoParent)
      out << "hier " << rig.jointNames[rig.parents[j]] << ' ' << rig.jointNames[j] << '\n';
  }
  for (size_t v = 0; v < rig.skin.size(); ++v) {
    if (rig.skin[v].empty()) continue;
    out << "skin " << v;
    for (const auto& [joint, weight] : rig.skin[v]) out << ' ' << rig.jointNames[joint] << ' ' << weight;
    out << '\n';
  }
  return out.str();
}

}  // namespace rigforge
