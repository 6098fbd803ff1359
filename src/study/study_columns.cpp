#include "study_columns.hpp"

namespace rigforge::study {
namespace {

constexpr size_t kCurvePoints = 400;  // a curve keeps at most about this many frames (every n-th)

StudyCurve thinnedCurve(StudyCurve curve) {
  const size_t stride = (curve.times.size() + kCurvePoints - 1) / kCurvePoints;
  if (stride <= 1) return curve;
  StudyCurve thinned{curve.key, curve.label, curve.unit, {}, {}};
  for (size_t i = 0; i < curve.times.size(); i += stride) {
    thinned.times.push_back(curve.times[i]);
    thinned.values.push_back(curve.values[i]);
  }
  return thinned;
}

}  // namespace

StudyCurve curveOf(std::string key, std::string label, std::string unit, const std::vector<float>& times,
                   const std::vector<float>& values) {
  return thinnedCurve({std::move(key), std::move(label), std::move(unit), times, values});
}

std::vector<StudyMetricColumn> studyColumns(StudyKind kind) {
  if (kind == StudyKind::kRetarget) {
    return {
        {"footSlidingCm", "foot sliding", "cm per contact frame", true},
        {"sourceFootSlidingCm", "source's foot sliding", "cm per contact frame", true},
        {"plantedFootGapMedianCm", "planted-foot gap, median", "cm", true},
        {"floorPenetrationMaxCm", "floor penetration, max", "cm", true},
        {"divergenceMeanDeg", "joint-angle divergence, mean", "degrees", true},
        {"divergenceMaxDeg", "joint-angle divergence, max", "degrees", true},
        {"boneLengthChangeMaxMm", "bone length change, max", "mm", true},
        {"jerkMean", "jerk, mean", "m/s\u00b3", true},
        {"effectorErrorMeanCm", "IK effector error, mean", "cm", true},
        {"effectorErrorMaxCm", "IK effector error, max", "cm", true},
        {"msPerFrame", "time per frame", "ms", true},
    };
  }
  return {
      {"valid", "valid rig", "1 = yes", false},
      {"jointErrorMeanPercent", "joint error, mean", "% of height", true},
      {"jointErrorMaxPercent", "joint error, max", "% of height", true},
      {"chamferPercent", "CD-J2J", "% of height", true},
      {"jointsOutside", "joints outside the mesh", "", true},
      {"symmetryMeanPercent", "left/right asymmetry", "% of height", true},
      {"skinMeanPercent", "skin error against the artist's, mean", "% of height", true},
      {"skinP95Percent", "skin error against the artist's, 95th percentile", "% of height", true},
      {"skinPlacementPercent", "skin error from joint placement, mean", "% of height", true},
      {"tornBeyondReference", "torn vertices beyond the reference", "", true},
      {"stuckVertices", "stuck vertices", "", true},
      {"rigSeconds", "time to rig and measure", "s", true},
  };
}

const char* defaultPrimaryMetric(StudyKind kind) {
  return kind == StudyKind::kRetarget ? "footSlidingCm" : "jointErrorMeanPercent";
}

const char* defaultTimeMetric(StudyKind kind) {
  return kind == StudyKind::kRetarget ? "msPerFrame" : "rigSeconds";
}

void addOutputMetrics(const RetargetOutputMetrics& m, StudyCellResult& cell) {
  cell.metrics["footSlidingCm"] = m.footSlidingCm;
  cell.metrics["sourceFootSlidingCm"] = m.sourceFootSlidingCm;
  cell.metrics["plantedFootGapMedianCm"] = m.plantedFootGapMedianCm;
  cell.metrics["floorPenetrationMaxCm"] = m.floorPenetrationMaxCm;
  cell.metrics["divergenceMeanDeg"] = m.divergenceMeanDeg;
  cell.metrics["divergenceMaxDeg"] = m.divergenceMaxDeg;
  cell.metrics["boneLengthChangeMaxMm"] = m.boneLengthChangeMaxMm;
  cell.metrics["jerkMean"] = m.jerkMean;
  cell.curves.push_back({"divergenceDeg", "joint-angle divergence", "degrees", m.times, m.divergenceDeg});
  cell.curves.push_back(
      {"lowestFootHeightCm", "lowest foot point above the floor", "cm", m.times, m.lowestFootHeightCm});
}

void addRecordMetrics(const RetargetMetrics& m, int chains, StudyCellResult& cell) {
  cell.metrics["msPerFrame"] = 1000.0 * m.secondsPerFrame;
  if (chains == 0) return;
  cell.metrics["effectorErrorMeanCm"] = 100.0 * m.effectorErrorMean;
  cell.metrics["effectorErrorMaxCm"] = 100.0 * m.effectorErrorMax;
}

void addRigMetrics(const RigCaseResult& rig, StudyCellResult& cell) {
  cell.metrics["valid"] = rig.valid ? 1.0 : 0.0;
  cell.metrics["rigSeconds"] = rig.seconds;
  if (!rig.valid) return;
  if (rig.hasReferenceJoints) {
    cell.metrics["jointErrorMeanPercent"] = rig.joints.meanPercent;
    cell.metrics["jointErrorMaxPercent"] = rig.joints.maxPercent;
    cell.metrics["chamferPercent"] = rig.chamferPercent;
  }
  cell.metrics["jointsOutside"] = rig.inside.outside;
  cell.metrics["symmetryMeanPercent"] = rig.symmetry.meanPercent;
  if (rig.hasSkin) {
    // What the skin was compared with decides the column: only an artist's skin (a rigged file's own) judges
    // the weights; a synthetic humanoid's reference has the same weights on the true skeleton (the error is
    // the joints' placement), and a static mesh's has nearest-bone weights (only torn and stuck count).
    if (rig.kind == "synthetic") {
      cell.metrics["skinPlacementPercent"] = rig.skin.meanPercent;
    } else if (rig.hasReferenceJoints) {
      cell.metrics["skinMeanPercent"] = rig.skin.meanPercent;
      cell.metrics["skinP95Percent"] = rig.skin.p95Percent;
    }
    cell.metrics["tornBeyondReference"] = rig.skin.tornBeyondReference;
    cell.metrics["stuckVertices"] = rig.skin.stuckVertices;
  }
}

}  // namespace rigforge::study
