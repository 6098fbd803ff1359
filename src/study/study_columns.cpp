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
      {"skinMeanPercent", "skin deformation error, mean", "% of height", true},
      {"skinP95Percent", "skin deformation error, 95th percentile", "% of height", true},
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

void addRecordMetrics(const RetargetMetrics& m, StudyCellResult& cell) {
  cell.metrics["effectorErrorMeanCm"] = 100.0 * m.effectorErrorMean;
  cell.metrics["effectorErrorMaxCm"] = 100.0 * m.effectorErrorMax;
  cell.metrics["msPerFrame"] = 1000.0 * m.secondsPerFrame;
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
    cell.metrics["skinMeanPercent"] = rig.skin.meanPercent;
    cell.metrics["skinP95Percent"] = rig.skin.p95Percent;
    cell.metrics["tornBeyondReference"] = rig.skin.tornBeyondReference;
    cell.metrics["stuckVertices"] = rig.skin.stuckVertices;
  }
}

}  // namespace rigforge::study
