#pragma once

// The figures a study's tables show, and how each kind of measurement fills them.

#include <vector>

#include "rigforge/eval/retarget_metrics.hpp"
#include "rigforge/eval/retarget_output_metrics.hpp"
#include "rigforge/eval/rig_evaluation.hpp"
#include "rigforge/study/study_definition.hpp"
#include "rigforge/study/study_results.hpp"

namespace rigforge::study {

// The columns of a study of `kind`, in table order.
std::vector<StudyMetricColumn> studyColumns(StudyKind kind);
// The kind's default error to plot and cost axis.
const char* defaultPrimaryMetric(StudyKind kind);
const char* defaultTimeMetric(StudyKind kind);

// A per-frame curve for the report, thinned to every n-th frame when it has more than about 400.
StudyCurve curveOf(std::string key, std::string label, std::string unit, const std::vector<float>& times,
                   const std::vector<float>& values);

// What every retarget cell gets, whatever made its output: the figures measured from the files, and the
// per-frame curves.
void addOutputMetrics(const RetargetOutputMetrics& metrics, StudyCellResult& cell);
// What only RigForge's own retargeter reports: its time per frame and, when it ran IK on `chains` > 0
// chains, how near the effectors came to their goals.
void addRecordMetrics(const RetargetMetrics& metrics, int chains, StudyCellResult& cell);
// The figures of a rig cell.
void addRigMetrics(const RigCaseResult& rig, StudyCellResult& cell);

}  // namespace rigforge::study
