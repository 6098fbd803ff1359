"""Rig evaluation and metrics through the module, checked against `rigforge eval-rig`; the IK comparison."""

import json
import math
import subprocess
import warnings

import numpy as np
import pytest

import rigforge


def _quick_options(count=2):
    options = rigforge.RigEvaluationOptions()
    options.count = count
    options.skin_frames = 4
    return options


def _without_seconds(value):
    if isinstance(value, dict):
        return {key: _without_seconds(item) for key, item in value.items() if key != "seconds"}
    if isinstance(value, list):
        return [_without_seconds(item) for item in value]
    return value


def _finite_numbers(value):
    if isinstance(value, dict):
        return all(_finite_numbers(item) for item in value.values())
    if isinstance(value, list):
        return all(_finite_numbers(item) for item in value)
    if isinstance(value, float):
        return math.isfinite(value)
    return True


@pytest.fixture(scope="module")
def humanoid():
    return rigforge.generate_humanoid(seed=5)


@pytest.fixture(scope="module")
def fitted(humanoid):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rigforge.Warning)
        return rigforge.rig(humanoid.character, normalize=False)


def test_synthetic_case_has_finite_metrics():
    case = rigforge.evaluate_synthetic_humanoid(1, options=_quick_options())
    assert case.valid, case.error
    assert case.name == "seed 1" and case.kind == "synthetic"
    assert case.topology.ok and case.topology.found == case.topology.expected == 23
    assert case.labels.ok and not case.labels.problems
    assert case.has_reference_joints and case.joints.paired == 23
    for value in (case.joints.mean, case.joints.max, case.joints.mean_percent, case.joints.max_percent,
                  case.chamfer, case.chamfer_percent, case.symmetry.mean_percent, case.skin.mean_percent,
                  case.skin.p95_percent, case.height):
        assert math.isfinite(value) and value >= 0
    assert 0 < case.joints.mean <= case.joints.max
    assert case.joints.max_percent < 5.0, "the fitter's target"
    assert case.has_skin and case.skin.frames == 4 and case.skin.vertices == case.vertices
    assert case.inside.inside + case.inside.outside == 23
    assert case.inside.votes.shape == (23,)
    entry = case.to_dict()
    assert _finite_numbers(entry)
    assert entry["heightM"] == pytest.approx(case.height)
    assert len(entry["joints"]["perJoint"]) == 23
    assert entry["joints"]["worstJoint"] == case.joints.worst_joint


def test_run_rig_evaluation_equals_the_cli(cli, out):
    seen = []
    evaluation = rigforge.run_rig_evaluation(_quick_options(),
                                             progress=lambda fraction, stage: seen.append((fraction, stage)))
    assert seen == [(0.0, "seed 1"), (0.5, "seed 2"), (1.0, "finished")]
    assert evaluation.summary.cases == evaluation.summary.valid == 2
    assert evaluation.summary.valid_target_met
    assert [c.name for c in evaluation.synthetic] == ["seed 1", "seed 2"] and not evaluation.real
    assert any(line.startswith("valid rigs 2/2") for line in evaluation.summary.target_lines())
    assert evaluation.to_markdown().startswith("# Rig evaluation\n\n2 synthetic humanoids (seeds 1–2")
    path = out / "eval.json"
    subprocess.run([str(cli), "eval-rig", "--count", "2", "--frames", "4", "--json", str(path), "-o",
                    str(out / "eval.md")], check=True, capture_output=True)
    assert _without_seconds(evaluation.to_dict()) == _without_seconds(json.loads(path.read_text()))
    summary = rigforge.summarize_rig_cases(evaluation.synthetic)
    assert summary.mean_error_percent == pytest.approx(evaluation.summary.mean_error_percent)


def test_rig_evaluation_cancels_and_checks_options():
    with pytest.raises(rigforge.CancelledError):
        rigforge.run_rig_evaluation(_quick_options(), progress=lambda fraction, stage: False)

    class Stop(Exception):
        pass

    def fail(fraction, stage):
        if stage == "seed 2":
            raise Stop(stage)

    with pytest.raises(Stop):
        rigforge.run_rig_evaluation(_quick_options(), progress=fail)
    options = rigforge.RigEvaluationOptions()
    with pytest.raises(rigforge.UsageError, match="RigEvaluationOptions.voxel_size: expected a value in"):
        options.voxel_size = 1.0
    with pytest.raises(rigforge.UsageError, match="weights: expected heat, voxel or nearest"):
        options.weights = "magic"
    options.motion = "/nonexistent/motion.bvh"
    options.count = 1
    with pytest.raises(rigforge.Error):
        rigforge.run_rig_evaluation(options)


def test_metrics_of_a_fit_against_its_ground_truth(humanoid, fitted):
    truth = humanoid.character.skeletons[0]
    skeleton = fitted.character.skeletons[0]
    positions = rigforge.joint_positions(skeleton, skeleton.rest_pose)
    error = rigforge.joint_position_error(skeleton, positions, truth, humanoid.joint_positions, humanoid.height)
    assert error.paired == 23 and not error.unpaired_evaluated
    assert 0 < error.mean_percent < 5.0 and error.max >= error.mean
    assert error.worst_joint in skeleton.joint_names
    assert {entry.canonical for entry in error.joints} >= {"hips", "upperArm.L", "lowerLeg.R"}
    same = rigforge.joint_position_error(truth, humanoid.joint_positions, truth, humanoid.joint_positions, 1.75)
    assert same.mean == 0.0 and same.max == 0.0

    assert rigforge.chamfer_joint_distance(positions, positions) == 0.0
    shifted = humanoid.joint_positions + np.array([0.0, 0.1, 0.0], dtype=np.float32)
    assert rigforge.chamfer_joint_distance(humanoid.joint_positions, shifted) == pytest.approx(0.1, abs=0.05)

    symmetry = rigforge.symmetry_error(truth, humanoid.joint_positions, humanoid.height)
    assert symmetry.pairs >= 8 and symmetry.mean_percent < 1.0
    normal, offset = rigforge.fit_mirror_plane_x(truth, humanoid.joint_positions)
    np.testing.assert_allclose(normal, [1, 0, 0]) and abs(offset) < 0.01

    assert rigforge.check_humanoid_topology(truth).ok
    assert rigforge.check_humanoid_topology(skeleton).ok
    assert rigforge.check_limb_labels(fitted.character).ok
    canonical = rigforge.canonical_joints_of(truth)
    assert canonical[0] == "hips" and len(canonical) == 23

    primitive = humanoid.character.meshes[0].primitives[0]
    inside = rigforge.joints_inside_mesh(truth.joint_names, humanoid.joint_positions, primitive.positions,
                                         primitive.indices)
    assert inside.inside >= 21 and inside.inside + inside.outside == 23
    assert rigforge.inside_vote_fraction([0.0, 10.0, 0.0], primitive.positions, primitive.indices) == 0.0
    hips = humanoid.joint_positions[0]
    assert rigforge.inside_vote_fraction(hips, primitive.positions, primitive.indices) > 0.5


def test_compare_skinned_motion(humanoid):
    primitive = humanoid.character.meshes[0].primitives[0]
    rest = primitive.positions
    frames = np.stack([rest, rest + np.array([0.0, 0.03, 0.0], dtype=np.float32)])
    same = rigforge.compare_skinned_motion(rest, primitive.indices, frames, frames, humanoid.height)
    assert same.frames == 2 and same.vertices == primitive.vertex_count
    assert same.mean == 0.0 and same.max == 0.0 and same.torn_vertices == 0
    still = np.stack([rest, rest])
    stuck = rigforge.compare_skinned_motion(rest, primitive.indices, still, frames, humanoid.height)
    assert stuck.max == pytest.approx(0.03, abs=1e-5)
    assert stuck.stuck_vertices == 0, "the reference moves no vertex more than stuck_min_motion (0.05 m)"
    options = rigforge.SkinComparisonOptions()
    options.stuck_min_motion = 0.01
    assert rigforge.compare_skinned_motion(rest, primitive.indices, still, frames, humanoid.height,
                                           options=options).stuck_vertices == primitive.vertex_count
    with pytest.raises(rigforge.UsageError, match=r"evaluated: expected an array of shape \(F, "):
        rigforge.compare_skinned_motion(rest, primitive.indices, rest, frames, humanoid.height)


def test_bad_metric_arguments(humanoid):
    truth = humanoid.character.skeletons[0]
    with pytest.raises(rigforge.UsageError, match=r"evaluated_positions: expected an array of shape \(23, 3\)"):
        rigforge.joint_position_error(truth, np.zeros((4, 3)), truth, humanoid.joint_positions, 1.7)
    with pytest.raises(rigforge.UsageError, match="height: expected metres > 0"):
        rigforge.symmetry_error(truth, humanoid.joint_positions, float("nan"))
    with pytest.raises(rigforge.UsageError, match="directions: expected 1 to 32"):
        rigforge.inside_vote_fraction([0, 0, 0], np.zeros((3, 3)), [[0, 1, 2]], directions=0)


def test_ik_measurements():
    stats = rigforge.measure_ik_solver("fabrik", joints=5, cases=40)
    assert stats.solver == "fabrik" and stats.target_set == "reachable" and stats.solves == 40
    assert stats.success_rate > 0.9 and math.isfinite(stats.mean_error)
    kdl = rigforge.measure_ik_solver("kdl-lma", joints=5, cases=40)
    assert kdl.solver == "kdl-lma" and kdl.success_rate > 0.9
    for each in (stats, kdl):
        assert 0.0 <= each.median_error <= each.p95_error <= each.max_error
    tracking = rigforge.measure_ik_solver("dls", joints=10, target_set="tracking", cases=20)
    assert tracking.target_set == "tracking"
    with pytest.raises(rigforge.UsageError, match="solver: expected jacobian-transpose, .*kdl-nr-jl, found 'magic'"):
        rigforge.measure_ik_solver("magic")
    with pytest.raises(rigforge.Error, match="two-bone"):
        rigforge.measure_ik_solver("two-bone", joints=5)
    options = rigforge.IkComparisonOptions.quick()
    options.cases_per_set = 5
    comparison = rigforge.run_ik_comparison(options)
    assert comparison.rows and comparison.skipped
    assert {row.target_set for row in comparison.rows} == {"reachable", "unreachable", "tracking"}
    assert {"fabrik", "kdl-lma"} <= {row.solver for row in comparison.rows}
    document = comparison.to_dict()
    assert len(document["rows"]) == len(comparison.rows)
    assert "kdl-lma" in comparison.to_table()
    with pytest.raises(rigforge.UsageError, match="chain_lengths: expected joints in"):
        options.chain_lengths = [1]


def test_evaluate_against_reference_skin(models):
    bcn = rigforge.load(str(models / "X" / "BCN_Epileptic.X"))
    result = rigforge.evaluate_against_reference_skin(bcn, methods=["heat", "nearest"], frames_per_clip=4)
    assert result["vertices"] == 15378 and result["frames"] == 4 and result["clips"] == ["Epileptisch"]
    heat, nearest = result["methods"]
    assert heat["method"] == "heat" and nearest["method"] == "nearest"
    assert heat["whole"]["tornVertices"] < nearest["whole"]["tornVertices"]
    assert sum(result["regionVertices"].values()) == result["vertices"]
    assert result["regionVertices"]["other"] == 0
    assert heat["regions"]["torso"]["vertices"] == result["regionVertices"]["torso"]
    eight = rigforge.WeightsOptions("heat", 8)
    assert rigforge.evaluate_against_reference_skin(bcn, methods={"heat 8": eight},
                                                    frames_per_clip=2)["methods"][0]["method"] == "heat 8"
    with pytest.raises(rigforge.UsageError, match="methods: expected heat, voxel or nearest"):
        rigforge.evaluate_against_reference_skin(bcn, methods=["magic"])
    still = rigforge.load(str(models / "OBJ" / "box.obj"))
    with pytest.raises(rigforge.Error, match="expected a skinned mesh"):
        rigforge.evaluate_against_reference_skin(still)


def test_synthetic_reference_skin(models):
    humanoid = rigforge.generate_humanoid(seed=3, reference_skin=True)
    character = humanoid.character
    assert len(character.skins) == 1 and character.instances[0].skin == 0
    weights = character.meshes[0].primitives[0].weights
    assert weights.shape[1] == 4 and abs(float(weights.sum(axis=1).min()) - 1.0) < 1e-5
    assert len(rigforge.generate_humanoid(seed=3).character.skins) == 0
    result = rigforge.evaluate_synthetic_reference_skin(3, methods=["heat"], frames_per_clip=3, voxel_size=0.03,
                                                        models_dir=str(models))
    assert result["name"] == "seed 3" and result["frames"] == 3
    assert result["methods"][0]["whole"]["meanPercent"] > 0.0
