#include "rigforge/eval/retarget_output_metrics.hpp"

namespace rigforge {

nlohmann::json toJson(const RetargetOutputMetrics& m) {
  return {{"frames", m.frames},
          {"contactFrames", m.contactFrames},
          {"footSlidingCm", m.footSlidingCm},
          {"sourceFootSlidingCm", m.sourceFootSlidingCm},
          {"floorPenetrationMaxCm", m.floorPenetrationMaxCm},
          {"floorPenetrationMeanCm", m.floorPenetrationMeanCm},
          {"plantedFootGapMedianCm", m.plantedFootGapMedianCm},
          {"plantedFootGapMaxCm", m.plantedFootGapMaxCm},
          {"boneLengthChangeMaxMm", m.boneLengthChangeMaxMm},
          {"divergenceMeanDeg", m.divergenceMeanDeg},
          {"divergenceMaxDeg", m.divergenceMaxDeg},
          {"accelerationMean", m.accelerationMean},
          {"jerkMean", m.jerkMean},
          {"floorHeight", m.floorHeight}};
}

}  // namespace rigforge
