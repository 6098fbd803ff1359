#include "rigforge/eval/rig_evaluation_report.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace rigforge {

namespace {

std::string rigReportNumber(double value, int decimals = 2) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

std::string joinRigNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out.empty() ? "none" : out;
}

std::string rigTargetVerdict(bool met) { return met ? "**met**" : "**not met**"; }

void writeRealCase(std::ostringstream& out, const RigCaseResult& c) {
  out << "### " << c.name << "\n\n" << c.setup << ".\n\n";
  if (!c.error.empty()) out << "- error: " << c.error << "\n";
  out << "- rig: " << (c.valid ? "valid" : "not valid") << ", " << c.vertices << " vertices, " << c.triangles
      << " triangles, height " << rigReportNumber(c.height) << " m, " << rigReportNumber(c.seconds, 1)
      << " s\n";
  out << "- topology: " << c.topology.found << "/" << c.topology.expected << " joints"
      << (c.topology.ok ? ", parents as expected" : "") << "; missing " << joinRigNames(c.topology.missing)
      << "; wrong parents " << joinRigNames(c.topology.wrongParents) << "\n";
  out << "- labels: " << (c.labels.ok ? "humanoid" : "problems: " + joinRigNames(c.labels.problems)) << " ("
      << joinRigNames(c.labels.limbs) << ")\n";
  out << "- joints inside: " << c.inside.inside << "/" << (c.inside.inside + c.inside.outside) << ", outside "
      << joinRigNames(c.inside.outsideNames) << "\n";
  out << "- symmetry: mean " << rigReportNumber(c.symmetry.meanPercent) << " %, max "
      << rigReportNumber(c.symmetry.maxPercent) << " % of the height over " << c.symmetry.pairs << " pairs\n";
  if (c.hasReferenceJoints) {
    out << "- joint error vs reference (" << c.joints.paired << " paired by canonical name): mean "
        << rigReportNumber(100.0 * c.joints.mean) << " cm (" << rigReportNumber(c.joints.meanPercent)
        << " %), max " << rigReportNumber(100.0 * c.joints.max) << " cm ("
        << rigReportNumber(c.joints.maxPercent) << " %, " << c.joints.worstJoint << "); CD-J2J "
        << rigReportNumber(100.0 * c.chamfer) << " cm (" << rigReportNumber(c.chamferPercent) << " %)\n";
    out << "\n| joint | reference joint | error (cm) | % height |\n|---|---|---|---|\n";
    for (const JointErrorEntry& joint : c.joints.joints)
      out << "| " << joint.name << " | " << joint.referenceName << " | "
          << rigReportNumber(100.0 * joint.error) << " | " << rigReportNumber(100.0 * joint.error / c.height)
          << " |\n";
    out << "\n";
  }
  if (c.hasSkin) {
    out << "- skin vs " << c.skinReference << ", " << c.skin.frames << " frames: vertex distance mean "
        << rigReportNumber(100.0 * c.skin.mean) << " cm (" << rigReportNumber(c.skin.meanPercent)
        << " %), p95 " << rigReportNumber(100.0 * c.skin.p95) << " cm, max "
        << rigReportNumber(100.0 * c.skin.max) << " cm (" << rigReportNumber(c.skin.maxPercent)
        << " %); torn vertices " << c.skin.tornVertices << " (reference " << c.skin.referenceTornVertices
        << ", beyond the reference " << c.skin.tornBeyondReference << ")"
        << "), stuck vertices " << c.skin.stuckVertices << "\n";
  }
  for (const std::string& note : c.notes) out << "- note: " << note << "\n";
  if (!c.kept.empty()) out << "- rig written to " << c.kept << "\n";
  out << "\n";
}

nlohmann::json skinJson(const SkinComparison& skin) {
  return {{"frames", skin.frames},
          {"vertices", skin.vertices},
          {"meanM", skin.mean},
          {"p95M", skin.p95},
          {"maxM", skin.max},
          {"meanPercent", skin.meanPercent},
          {"p95Percent", skin.p95Percent},
          {"maxPercent", skin.maxPercent},
          {"tornVertices", skin.tornVertices},
          {"referenceTornVertices", skin.referenceTornVertices},
          {"tornBeyondReference", skin.tornBeyondReference},
          {"stuckVertices", skin.stuckVertices}};
}

}  // namespace

std::vector<std::string> rigTargetLines(const RigEvaluationSummary& s) {
  return {
      "valid rigs " + std::to_string(s.valid) + "/" + std::to_string(s.cases) +
          " (target 100 %): " + (s.validTargetMet ? "met" : "not met"),
      "mean joint error " + rigReportNumber(s.meanErrorPercent) +
          " % of height (target <= 2 %): " + (s.meanTargetMet ? "met" : "not met"),
      "max joint error " + rigReportNumber(s.maxErrorPercent) + " % of height, " + s.worstCase +
          " (target <= 5 %): " + (s.maxTargetMet ? "met" : "not met") + ", " +
          std::to_string(s.casesOverMax) + " cases over 5 %",
  };
}

std::string rigEvaluationToMarkdown(const RigEvaluation& evaluation) {
  const RigEvaluationSummary& s = evaluation.summary;
  std::ostringstream out;
  out << "# Rig evaluation\n\n"
      << s.cases << " synthetic humanoids (seeds " << evaluation.options.seed << "–"
      << evaluation.options.seed + static_cast<std::uint32_t>(std::max(0, evaluation.options.count - 1))
      << ", " << rigReportNumber(100.0 * evaluation.options.voxelSize, 1) << " cm meshes), weights "
      << toString(evaluation.options.weights) << ", " << evaluation.options.skinFrames
      << " frames per skin check; " << rigReportNumber(evaluation.seconds, 1) << " s in all.\n\n";
  out << "## Against the targets\n\n| target | measured | |\n|---|---|---|\n"
      << "| 100 % valid rigs | " << s.valid << "/" << s.cases << " | " << rigTargetVerdict(s.validTargetMet)
      << " |\n"
      << "| mean joint error ≤ 2 % of height | " << rigReportNumber(s.meanErrorPercent) << " % | "
      << rigTargetVerdict(s.meanTargetMet) << " |\n"
      << "| max joint error ≤ 5 % of height | " << rigReportNumber(s.maxErrorPercent) << " % (" << s.worstCase
      << "; " << s.casesOverMax << " cases over 5 %) | " << rigTargetVerdict(s.maxTargetMet) << " |\n\n";
  out << "Other aggregates over the valid synthetic rigs: mean of per-case max error "
      << rigReportNumber(s.meanOfCaseMaxPercent) << " %; CD-J2J " << rigReportNumber(s.chamferPercent)
      << " %; joints outside the mesh " << s.jointsOutside << "; symmetry error mean "
      << rigReportNumber(s.symmetryMeanPercent) << " %; skin vertex distance to the ground-truth rig mean "
      << rigReportNumber(s.skinMeanPercent) << " %, p95 " << rigReportNumber(s.skinP95Percent) << " %, max "
      << rigReportNumber(s.skinMaxPercent) << " % of height; torn vertices " << s.tornVertices
      << " (reference " << s.referenceTornVertices << ", beyond the reference " << s.tornBeyondReference
      << ")"
      << ", stuck vertices " << s.stuckVertices << ".\n\n";
  if (s.fingerCases > 0) {
    out << "Fingers (" << toString(evaluation.options.fingers) << "): " << s.fingerCasesFitted << " of "
        << s.fingerCases
        << " rigs have both hands' fingers; finger joint error (three joints per finger) mean "
        << rigReportNumber(s.fingerMeanPercent) << " %, max " << rigReportNumber(s.fingerMaxPercent)
        << " % of height.\n\n";
  }

  std::vector<const RigCaseResult*> byMax;
  for (const RigCaseResult& c : evaluation.synthetic) byMax.push_back(&c);
  std::stable_sort(byMax.begin(), byMax.end(), [](const RigCaseResult* a, const RigCaseResult* b) {
    return a->valid != b->valid ? !a->valid : a->joints.maxPercent > b->joints.maxPercent;
  });
  if (!byMax.empty()) {
    out << "## Worst synthetic cases\n\n";
    for (size_t i = 0; i < std::min<size_t>(5, byMax.size()); ++i) {
      const RigCaseResult& c = *byMax[i];
      out << "- " << c.name << " (" << c.setup << "): ";
      if (!c.valid) {
        out << "no valid rig: " << c.error << "\n";
        continue;
      }
      std::vector<JointErrorEntry> joints = c.joints.joints;
      std::sort(joints.begin(), joints.end(),
                [](const JointErrorEntry& a, const JointErrorEntry& b) { return a.error > b.error; });
      out << "mean " << rigReportNumber(c.joints.meanPercent) << " %, max "
          << rigReportNumber(c.joints.maxPercent) << " %; worst joints";
      for (size_t j = 0; j < std::min<size_t>(3, joints.size()); ++j)
        out << " " << joints[j].name << " " << rigReportNumber(100.0 * joints[j].error) << " cm";
      out << "\n";
    }
    out << "\n";
  }

  if (!evaluation.real.empty()) {
    out << "## Real meshes\n\n";
    for (const RigCaseResult& c : evaluation.real) writeRealCase(out, c);
  }

  out << "## Synthetic humanoids\n\n"
      << "| case | setup | valid | mean % | max % | worst joint | CD-J2J % | outside | sym. % | skin mean % "
         "| "
         "skin p95 % | skin max % | torn / ref. / beyond | stuck |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const RigCaseResult& c : evaluation.synthetic) {
    if (!c.valid) {
      out << "| " << c.name << " | " << c.setup << " | no: " << c.error << " |||||||||||\n";
      continue;
    }
    out << "| " << c.name << " | " << c.setup << " | yes | " << rigReportNumber(c.joints.meanPercent) << " | "
        << rigReportNumber(c.joints.maxPercent) << " | " << c.joints.worstJoint << " | "
        << rigReportNumber(c.chamferPercent) << " | " << c.inside.outside << " | "
        << rigReportNumber(c.symmetry.meanPercent) << " | ";
    if (c.hasSkin) {
      out << rigReportNumber(c.skin.meanPercent) << " | " << rigReportNumber(c.skin.p95Percent) << " | "
          << rigReportNumber(c.skin.maxPercent) << " | " << c.skin.tornVertices << " / "
          << c.skin.referenceTornVertices << " / " << c.skin.tornBeyondReference << " | "
          << c.skin.stuckVertices << " |\n";
    } else {
      out << "– | – | – | – | – |\n";
    }
  }
  return out.str();
}

nlohmann::json toJson(const RigCaseResult& c) {
  nlohmann::json joints = nlohmann::json::array();
  for (const JointErrorEntry& joint : c.joints.joints)
    joints.push_back({{"name", joint.name},
                      {"reference", joint.referenceName},
                      {"canonical", toString(joint.joint)},
                      {"errorM", joint.error},
                      {"errorPercent", c.height > 0.0f ? 100.0 * joint.error / c.height : 0.0}});
  nlohmann::json out = {
      {"name", c.name},
      {"kind", c.kind},
      {"setup", c.setup},
      {"valid", c.valid},
      {"error", c.error},
      {"heightM", c.height},
      {"vertices", c.vertices},
      {"triangles", c.triangles},
      {"topology",
       {{"ok", c.topology.ok},
        {"found", c.topology.found},
        {"expected", c.topology.expected},
        {"missing", c.topology.missing},
        {"wrongParents", c.topology.wrongParents}}},
      {"labels", {{"ok", c.labels.ok}, {"limbs", c.labels.limbs}, {"problems", c.labels.problems}}},
      {"inside",
       {{"inside", c.inside.inside}, {"outside", c.inside.outside}, {"outsideNames", c.inside.outsideNames}}},
      {"symmetry",
       {{"pairs", c.symmetry.pairs},
        {"meanM", c.symmetry.mean},
        {"maxM", c.symmetry.max},
        {"meanPercent", c.symmetry.meanPercent},
        {"maxPercent", c.symmetry.maxPercent}}},
      {"notes", c.notes},
      {"kept", c.kept},
      {"seconds", c.seconds},
  };
  if (c.hasReferenceJoints) {
    out["joints"] = {{"paired", c.joints.paired},
                     {"meanM", c.joints.mean},
                     {"maxM", c.joints.max},
                     {"meanPercent", c.joints.meanPercent},
                     {"maxPercent", c.joints.maxPercent},
                     {"worstJoint", c.joints.worstJoint},
                     {"perJoint", joints},
                     {"unpairedEvaluated", c.joints.unpairedEvaluated},
                     {"unpairedReference", c.joints.unpairedReference},
                     {"chamferM", c.chamfer},
                     {"chamferPercent", c.chamferPercent}};
  }
  if (c.hasFingerTruth) {
    out["fingers"] = {{"fitted", c.fingerJointsFitted},
                      {"paired", c.fingers.paired},
                      {"meanPercent", c.fingers.meanPercent},
                      {"maxPercent", c.fingers.maxPercent},
                      {"worstJoint", c.fingers.worstJoint}};
  }
  if (c.hasSkin) {
    out["skin"] = skinJson(c.skin);
    out["skin"]["reference"] = c.skinReference;
  }
  return out;
}

nlohmann::json toJson(const RigEvaluation& evaluation) {
  const RigEvaluationSummary& s = evaluation.summary;
  nlohmann::json synthetic = nlohmann::json::array();
  for (const RigCaseResult& c : evaluation.synthetic) synthetic.push_back(toJson(c));
  nlohmann::json real = nlohmann::json::array();
  for (const RigCaseResult& c : evaluation.real) real.push_back(toJson(c));
  return {
      {"kind", "rig-evaluation"},
      {"version", 1},
      {"options",
       {{"count", evaluation.options.count},
        {"seed", evaluation.options.seed},
        {"voxelSize", evaluation.options.voxelSize},
        {"fingers", toString(evaluation.options.fingers)},
        {"separateParts", evaluation.options.separateParts},
        {"real", evaluation.options.real},
        {"weights", toString(evaluation.options.weights)},
        {"skinFrames", evaluation.options.skinFrames}}},
      {"summary",
       {{"cases", s.cases},
        {"valid", s.valid},
        {"meanErrorPercent", s.meanErrorPercent},
        {"maxErrorPercent", s.maxErrorPercent},
        {"meanOfCaseMaxPercent", s.meanOfCaseMaxPercent},
        {"worstCase", s.worstCase},
        {"casesOverMax", s.casesOverMax},
        {"chamferPercent", s.chamferPercent},
        {"jointsOutside", s.jointsOutside},
        {"symmetryMeanPercent", s.symmetryMeanPercent},
        {"skinMeanPercent", s.skinMeanPercent},
        {"skinP95Percent", s.skinP95Percent},
        {"skinMaxPercent", s.skinMaxPercent},
        {"tornVertices", s.tornVertices},
        {"referenceTornVertices", s.referenceTornVertices},
        {"tornBeyondReference", s.tornBeyondReference},
        {"stuckVertices", s.stuckVertices},
        {"fingerCases", s.fingerCases},
        {"fingerCasesFitted", s.fingerCasesFitted},
        {"fingerMeanPercent", s.fingerMeanPercent},
        {"fingerMaxPercent", s.fingerMaxPercent},
        {"validTargetMet", s.validTargetMet},
        {"meanTargetMet", s.meanTargetMet},
        {"maxTargetMet", s.maxTargetMet}}},
      {"synthetic", synthetic},
      {"real", real},
      {"seconds", evaluation.seconds},
  };
}

}  // namespace rigforge
