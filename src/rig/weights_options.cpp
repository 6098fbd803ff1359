#include "rigforge/rig/weights_options.hpp"

namespace rigforge {

const char* toString(WeightsMethod method) {
  switch (method) {
    case WeightsMethod::kHeat:
      return "heat";
    case WeightsMethod::kVoxel:
      return "voxel";
    case WeightsMethod::kNearest:
      return "nearest";
  }
  return "heat";
}

std::optional<WeightsMethod> parseWeightsMethod(std::string_view name) {
  for (WeightsMethod each : {WeightsMethod::kHeat, WeightsMethod::kVoxel, WeightsMethod::kNearest}) {
    if (name == toString(each)) return each;
  }
  return std::nullopt;
}

int WeightsReport::fallbackCount() const {
  int count = 0;
  for (const ComponentWeightsReport& component : components) count += component.fellBack ? 1 : 0;
  return count;
}

std::vector<std::string> WeightsReport::sentences() const {
  std::vector<std::string> lines;
  for (const ComponentWeightsReport& component : components) {
    if (!component.fellBack && component.note.empty()) continue;
    std::string line = "component " + std::to_string(component.component) + " (" +
                       std::to_string(component.vertexCount) + " vertices): ";
    line += component.fellBack
                ? std::string(toString(requested)) + " fell back to " + toString(component.method)
                : std::string(toString(component.method));
    if (!component.note.empty()) line += ": " + component.note;
    lines.push_back(line);
  }
  lines.insert(lines.end(), warnings.begin(), warnings.end());
  return lines;
}

}  // namespace rigforge
