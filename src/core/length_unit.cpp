#include "rigforge/core/length_unit.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace rigforge {

namespace {

constexpr std::array<LengthUnit, 7> kUnits = {{
    {"m", 1.0f, false},
    {"cm", 0.01f, false},
    {"mm", 0.001f, false},
    {"inch", 0.0254f, false},
    {"cmu", 0.0254f / 0.45f, true},  // CMU mocap: the ASF's inches scaled by 0.45, about 0.0564 m
    {"dm", 0.1f, false},
    {"ft", 0.3048f, false},
}};

}  // namespace

std::span<const LengthUnit> lengthUnits() { return kUnits; }

const LengthUnit* findLengthUnit(std::string_view name) {
  if (name == "in") name = "inch";
  for (const LengthUnit& unit : kUnits) {
    if (unit.name == name) return &unit;
  }
  return nullptr;
}

std::optional<float> parseMetresPerUnit(std::string_view text) {
  if (const LengthUnit* named = findLengthUnit(text)) return named->metres;
  float value = 0.0f;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value) || value <= 0.0f)
    return std::nullopt;
  return value;
}

const LengthUnit* lengthUnitOfSize(float metresPerUnit) {
  for (const LengthUnit& unit : kUnits) {
    if (std::abs(unit.metres - metresPerUnit) <= 1e-4f * unit.metres) return &unit;
  }
  return nullptr;
}

const LengthUnit* humanHeightUnit(float heightInUnits, bool withMotionCaptureUnits) {
  const LengthUnit* best = nullptr;
  float bestDistance = 0.0f;
  for (const LengthUnit& unit : kUnits) {
    if (unit.motionCapture && !withMotionCaptureUnits) continue;
    const float metres = heightInUnits * unit.metres;
    if (metres < kMinHumanHeight || metres > kMaxHumanHeight) continue;
    const float distance = std::abs(metres - kTypicalHumanHeight);
    if (best == nullptr || distance < bestDistance) {
      best = &unit;
      bestDistance = distance;
    }
  }
  return best;
}

}  // namespace rigforge
