#include "rigforge/editor/retarget_setup.hpp"

namespace rigforge::editor {

RetargetOptions RetargetSetup::options() const {
  RetargetOptions options;
  options.limbScale = limbScale;
  options.limbScaleByLabel = chainLimbScales;
  options.root.rootScale = rootScale;
  options.root.inPlace = inPlace;
  options.contacts.enabled = contacts;
  options.ik.enabled = ik;
  options.ik.solver = solver;
  options.smoothing.enabled = smoothing;
  return options;
}

std::string RetargetSetup::describe() const {
  std::string text = map ? (mapOrigin.empty() ? "edited" : mapOrigin) + " map" : "auto map";
  if (!ik) {
    text += ", no IK";
  } else {
    text += solver ? std::string(", ") + toString(*solver) : ", two-bone+fabrik";
  }
  if (contacts) text += ", contacts";
  if (inPlace) text += ", in place";
  if (smoothing) text += ", smoothed";
  if (limbScale != 1.0f) text += ", limb scale " + std::to_string(limbScale).substr(0, 4);
  for (const auto& [label, scale] : chainLimbScales) {
    text += std::string(", ") + toString(label) + " scale " + std::to_string(scale).substr(0, 4);
  }
  if (rootScale != 1.0f) text += ", root scale " + std::to_string(rootScale).substr(0, 4);
  return text;
}

}  // namespace rigforge::editor
