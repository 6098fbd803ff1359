"""Rigging, skin weights and synthetic humanoids through the module, checked against `rigforge rig` and
`rigforge weights` on the same inputs."""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import rigforge


def _folder(name):
    folder = pathlib.Path(os.environ["RIGFORGE_TEST_OUTPUT_DIR"]) / name
    folder.mkdir(parents=True, exist_ok=True)
    return folder


def _write_box_obj(path, size=(0.5, 1.7, 0.3)):
    corners = [(x * size[0], y * size[1], z * size[2]) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
    faces = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1),
             (2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    with open(path, "w") as out:
        out.writelines("v %f %f %f\n" % corner for corner in corners)
        out.writelines("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in faces)


@pytest.fixture(scope="module")
def human(human_mesh):
    return rigforge.load(str(human_mesh))


@pytest.fixture(scope="module")
def rigged(human):
    return rigforge.rig(human)


@pytest.fixture(scope="module")
def cli_rig(cli, human_mesh):
    folder = _folder("test_rig_cli_rig")
    glb, report = folder / "human.glb", folder / "human.json"
    subprocess.run([str(cli), "rig", str(human_mesh), "-o", str(glb), "--report", str(report)], check=True,
                   capture_output=True)
    return rigforge.load(str(glb)), json.loads(report.read_text()), glb


@pytest.fixture(scope="module")
def squashed():
    """A synthetic humanoid squashed to 30 % of its height: the fitter still finds a body, the humanoid check
    refuses it (proportions, extra leg-like extremities)."""
    humanoid = rigforge.generate_humanoid(seed=3)
    character = humanoid.character.copy()
    character.meshes[0].primitives[0].positions[:, 1] *= 0.3
    return character


def _without_seconds(report):
    return {key: value for key, value in report.items() if key != "seconds"}


def test_rig_equals_the_cli(rigged, cli_rig, out):
    loaded, report, glb = cli_rig
    ours = rigged.character
    skeleton = ours.skeletons[0]
    count = skeleton.joint_count
    assert count == 23
    # The file adds a node for the mesh after the rig's joints.
    assert loaded.skeletons[0].joint_names[:count] == skeleton.joint_names
    np.testing.assert_allclose(
        rigforge.joint_positions(skeleton, skeleton.rest_pose),
        rigforge.joint_positions(loaded.skeletons[0], loaded.skeletons[0].rest_pose)[:count], atol=1e-6)
    assert len(ours.meshes) == len(loaded.meshes)
    for mesh, other in zip(ours.meshes, loaded.meshes):
        for a, b in zip(mesh.primitives, other.primitives):
            np.testing.assert_allclose(a.positions, b.positions, atol=1e-6)
            np.testing.assert_allclose(a.weights, b.weights, atol=1e-6)
            used = a.weights > 0
            ours_joints = ours.skins[0].joints[a.joints]
            their_joints = loaded.skins[0].joints[b.joints]
            np.testing.assert_array_equal(ours_joints[used], their_joints[used])
    assert _without_seconds(rigged.to_dict()) == _without_seconds(report)
    # Saved, the Python rig is the CLI's file byte for byte.
    path = out / "human.glb"
    rigforge.save(ours, str(path))
    assert path.read_bytes() == glb.read_bytes()


def test_rig_report_and_every_vertex_weighted(human, rigged):
    assert rigged.rigger == "native"
    assert rigged.humanoid is not None
    assert rigged.humanoid.score >= rigforge.HUMANOID_THRESHOLD == rigged.humanoid.threshold
    assert {cue.name for cue in rigged.humanoid.cues} >= {"limbs", "head", "proportions", "symmetry"}
    assert all(0.0 <= cue.score <= 1.0 for cue in rigged.humanoid.cues)
    assert rigged.humanoid.legs == 2 and rigged.humanoid.arms == 2 and rigged.humanoid.heads == 1
    assert rigged.preparation and rigged.detected
    assert rigged.tool_stderr == ""
    assert not rigged.placement.normalized and rigged.placement.up_axis == "+Y"
    assert "rigged in place" in rigged.placement.sentence
    assert rigged.seconds > 0
    assert rigged.joint_names == rigged.character.skeletons[0].joint_names
    character = rigged.character
    character.validate()
    assert len(character.skins) == 1 and not character.clips
    bones = len(character.skins[0].joints)
    for mesh in character.meshes:
        for primitive in mesh.primitives:
            weights, joints = primitive.weights, primitive.joints
            assert weights.shape == (primitive.vertex_count, 4)
            assert np.all(weights[:, 0] > 0), "every vertex has an influence"
            np.testing.assert_allclose(weights.sum(axis=1), 1.0, atol=1e-5)
            assert joints.max() < bones
    # The input is not changed: still a static mesh under its file's nodes.
    assert not human.skins and human.skeletons[0].joint_count == 4


def test_profile_weights_and_normalize(human):
    vrm = rigforge.rig(human, profile="vrm", weights="nearest", influences=8, normalize=True)
    names = vrm.character.skeletons[0].joint_names
    assert "hips" in names and "leftLowerArm" in names
    assert vrm.character.meshes[0].primitives[0].weights.shape[1] == 8
    assert vrm.placement.normalized
    # The same through a RigOptions.
    options = rigforge.RigOptions()
    options.normalize = True
    options.rig.weights.method = "nearest"
    options.rig.weights.influences = 8
    again = rigforge.rig(human, profile="vrm", options=options)
    np.testing.assert_array_equal(again.character.meshes[0].primitives[0].weights,
                                  vrm.character.meshes[0].primitives[0].weights)
    # And with a WeightsOptions given as `weights`.
    weights = rigforge.WeightsOptions("nearest", 8)
    third = rigforge.rig(human, profile="vrm", weights=weights, normalize=True)
    np.testing.assert_array_equal(third.character.meshes[0].primitives[0].weights,
                                  vrm.character.meshes[0].primitives[0].weights)


def test_a_non_humanoid_is_refused_unless_forced(squashed):
    with pytest.raises(rigforge.InvalidDataError, match=r"expected a humanoid .*humanoid confidence 0\.\d+ below 0\.50"):
        rigforge.rig(squashed)
    with pytest.warns(rigforge.Warning, match="rigged as forced although expected a humanoid"):
        forced = rigforge.rig(squashed, force=True)
    assert forced.humanoid.score < rigforge.HUMANOID_THRESHOLD
    assert forced.warnings[0].startswith("rigged as forced")
    assert forced.character.skeletons[0].joint_count == 23


def test_a_box_is_refused_even_when_forced(out):
    path = out / "box.obj"
    _write_box_obj(path)
    box = rigforge.load(str(path))
    for force in (False, True):
        with pytest.raises(rigforge.InvalidDataError, match="expected a humanoid") as raised:
            rigforge.rig(box, force=force)
        assert raised.value.code == "invalid-data"


def test_progress_rises_and_cancels(human):
    seen = []
    rigforge.rig(human, weights="nearest", progress=lambda fraction, stage: seen.append((fraction, stage)))
    fractions = [fraction for fraction, _ in seen]
    assert len(fractions) >= 3
    assert fractions == sorted(fractions), "fractions rise"
    assert 0.0 <= fractions[0] and fractions[-1] == pytest.approx(1.0)
    stages = {stage for _, stage in seen}
    assert "preparing the mesh" in stages and "fitting the skeleton" in stages

    calls = []

    def stop(fraction, stage):
        calls.append(fraction)
        return False

    with pytest.raises(rigforge.CancelledError):
        rigforge.rig(human, progress=stop)
    assert len(calls) == 1

    class Stop(Exception):
        pass

    def fail(fraction, stage):
        if fraction > 0.2:
            raise Stop(stage)

    with pytest.raises(Stop):
        rigforge.rig(human, progress=fail)


def test_bad_arguments_raise_usage_errors(human, out):
    with pytest.raises(rigforge.UsageError, match="weights: expected heat, voxel or nearest, found 'magic'"):
        rigforge.rig(human, weights="magic")
    with pytest.raises(rigforge.UsageError, match="influences: expected 4 or 8, found 5"):
        rigforge.rig(human, influences=5)
    with pytest.raises(rigforge.UsageError, match="profile: expected one of mixamo, .*found 'klingon'"):
        rigforge.rig(human, profile="klingon")
    with pytest.raises(rigforge.UsageError, match="up: expected auto, y, z, -z or x"):
        rigforge.rig(human, up="w")
    with pytest.raises(rigforge.UsageError, match="expected a config file"):
        rigforge.rig(human, rigger="rignet")
    with pytest.raises(rigforge.UsageError, match="WeightsOptions.smooth_strength: expected a value in"):
        rigforge.WeightsOptions().smooth_strength = float("nan")
    with pytest.raises(rigforge.UsageError, match="influences: expected 4 or 8"):
        rigforge.RigOptions().rig.weights.influences = 6
    with pytest.raises(rigforge.UsageError, match="heat_fallback: expected voxel or nearest"):
        rigforge.WeightsOptions().heat_fallback = "heat"
    config = out / "riggers.json"
    config.write_text(json.dumps({"rigforge": "config", "version": 1, "riggers": []}))
    with pytest.raises(rigforge.UsageError, match="rigger: expected one of native, found 'rignet'"):
        rigforge.rig(human, rigger="rignet", config=str(config))


def test_external_rigger_from_a_config_file_equals_the_cli(human, human_mesh, cli, source_dir, out):
    script = str(source_dir / "tests" / "data" / "riggers" / "fake_rignet.py")
    config = out / "riggers.json"
    config.write_text(json.dumps({
        "rigforge": "config", "version": 1,
        "riggers": [{"name": "fake-rignet", "command": ["python3", script, "{mesh}", "{output}"],
                     "timeoutSeconds": 60}]}))
    rigged = rigforge.rig(human, rigger="fake-rignet", config=str(config))
    assert rigged.rigger == "fake-rignet"
    assert rigged.humanoid is None
    assert "fake_rignet: rigged" in rigged.tool_stderr
    assert rigged.joint_names == ["hips", "chest", "head"]
    glb = out / "cli.glb"
    subprocess.run([str(cli), "rig", str(human_mesh), "-o", str(glb), "--rigger", "fake-rignet", "--config",
                    str(config)], check=True, capture_output=True)
    loaded = rigforge.load(str(glb))
    np.testing.assert_allclose(rigged.character.meshes[0].primitives[0].weights,
                               loaded.meshes[0].primitives[0].weights, atol=1e-6)
    # The same rigger given as an object, and one that fails.
    riggers = rigforge.load_rigger_config(str(config))
    assert [r.name for r in riggers] == ["fake-rignet"]
    again = rigforge.rig(human, rigger=riggers[0])
    np.testing.assert_array_equal(again.character.meshes[0].primitives[0].weights,
                                  rigged.character.meshes[0].primitives[0].weights)
    failing = rigforge.ExternalRiggerConfig(
        "failing", ["python3", str(source_dir / "tests" / "data" / "riggers" / "failing_rigger.py"), "{mesh}",
                    "{output}"], timeout_seconds=30)
    with pytest.raises(rigforge.Error, match="CUDA out of memory"):
        rigforge.rig(human, rigger=failing)


@pytest.fixture(scope="module")
def bcn(models):
    return rigforge.load(str(models / "X" / "BCN_Epileptic.X"))


def test_compute_weights_equals_the_cli_and_leaves_the_input(bcn, models, cli, out):
    primitive = bcn.meshes[0].primitives[0]
    old_view = primitive.weights
    old_values = old_view.copy()
    weighted, report = rigforge.compute_weights(bcn)
    np.testing.assert_array_equal(old_view, old_values)
    np.testing.assert_array_equal(bcn.meshes[0].primitives[0].weights, old_values)

    glb, report_path = out / "bcn.glb", out / "bcn.json"
    subprocess.run([str(cli), "weights", str(models / "X" / "BCN_Epileptic.X"), "-o", str(glb), "--report",
                    str(report_path)], check=True, capture_output=True)
    loaded = rigforge.load(str(glb))
    assert report.to_dict() == json.loads(report_path.read_text())
    assert len(weighted.meshes) == len(loaded.meshes)
    for mesh, other in zip(weighted.meshes, loaded.meshes):
        for a, b in zip(mesh.primitives, other.primitives):
            np.testing.assert_allclose(a.weights, b.weights, atol=1e-6)
            assert np.all(a.weights[:, 0] > 0)
    skeleton = report.skeletons[0]
    assert skeleton.bones == 54 and skeleton.weights.requested == "heat"
    assert skeleton.weights.fallback_count == 0
    assert all(c.method == "heat" for c in skeleton.weights.components)


def test_compute_weights_options_and_errors(bcn):
    weighted, report = rigforge.compute_weights(bcn, method="nearest", influences=8, joint_source="bind")
    assert weighted.meshes[0].primitives[0].weights.shape[1] == 8
    assert report.skeletons[0].weights.requested == "nearest"
    options = rigforge.WeightsOptions()
    options.method = "voxel"
    options.voxel.resolution = 48
    _, voxel = rigforge.compute_weights(bcn, options=options)
    assert voxel.skeletons[0].weights.requested == "voxel"
    with pytest.raises(rigforge.UsageError, match="joint_source: expected rest or bind"):
        rigforge.compute_weights(bcn, joint_source="pose")
    with pytest.raises(rigforge.UsageError, match="fallback: expected voxel or nearest"):
        rigforge.compute_weights(bcn, fallback="heat")
    with pytest.raises(rigforge.UsageError, match="expected a skeleton with a mesh"):
        rigforge.compute_weights(rigforge.Character())
    with pytest.raises(rigforge.CancelledError):
        rigforge.compute_weights(bcn, progress=lambda fraction, stage: False)


def test_synthetic_humanoids_are_deterministic():
    a = rigforge.generate_humanoid(seed=7)
    b = rigforge.generate_humanoid(rigforge.random_humanoid_params(7))
    np.testing.assert_array_equal(a.character.meshes[0].primitives[0].positions,
                                  b.character.meshes[0].primitives[0].positions)
    np.testing.assert_array_equal(a.joint_positions, b.joint_positions)
    assert a.joint_positions.shape == (23, 3)
    assert a.joint_names == rigforge.HUMANOID_JOINT_NAMES == a.character.skeletons[0].joint_names
    np.testing.assert_allclose(
        rigforge.joint_positions(a.character.skeletons[0], a.character.skeletons[0].rest_pose), a.joint_positions,
        atol=1e-5)
    positions = a.character.meshes[0].primitives[0].positions
    assert abs(positions[:, 1].min()) < 0.01, "feet on y = 0"
    assert a.height == pytest.approx(a.params.height, rel=0.02)
    other = rigforge.generate_humanoid(seed=8)
    assert not np.array_equal(other.joint_positions, a.joint_positions)
    params = rigforge.SyntheticHumanoidParams.t_pose()
    assert params.arm_angle == 90
    params.height = 3.0
    with pytest.raises(rigforge.UsageError):
        rigforge.generate_humanoid(params)


def test_fingers_spread_are_generated_and_fitted_fused_ones_are_not():
    params = rigforge.SyntheticHumanoidParams.t_pose()
    params.voxel_size = 0.005
    params.fingers = "spread"
    assert "fingers='spread'" in repr(params)
    spread = rigforge.generate_humanoid(params)
    assert spread.finger_joint_positions.shape == (40, 3)
    names = spread.character.skeletons[0].joint_names
    assert len(names) == 63 and names[23] == "LeftHandThumb1" and names[62] == "RightHandPinky4"
    primitive = spread.character.meshes[0].primitives[0]
    fit = rigforge.fit_humanoid(primitive.positions, primitive.indices)
    assert fit.finger_joint_positions.shape == (40, 3)
    error = np.linalg.norm(fit.finger_joint_positions - spread.finger_joint_positions, axis=1)
    assert error.mean() < 0.003 * spread.height and error.max() < 0.01 * spread.height
    assert fit.skeleton().joint_names == names
    assert len(fit.found_from) == 63 and "behind its web" in fit.found_from[27]
    params.fingers = "fused"
    fused = rigforge.generate_humanoid(params)
    primitive = fused.character.meshes[0].primitives[0]
    fit = rigforge.fit_humanoid(primitive.positions, primitive.indices)
    assert fit.finger_joint_positions.shape == (0, 3)
    assert sum("no separate fingers" in line for line in fit.detected) == 2
    assert rigforge.generate_humanoid().finger_joint_positions.shape == (0, 3)
    with pytest.raises(rigforge.UsageError, match="expected none, spread, together or fused"):
        params.fingers = "webbed"
    params.fingers = "together"
    params.voxel_size = 0.01
    with pytest.raises(rigforge.UsageError, match="separate fingers"):
        rigforge.generate_humanoid(params)


def test_a_body_of_separate_pieces_is_rigged_whole_and_each_joint_says_where_it_came_from():
    params = rigforge.random_humanoid_params(71, 0.015)
    params.separate_parts = True
    humanoid = rigforge.generate_humanoid(params)
    rig = rigforge.rig(humanoid.character)
    assert any("facing" in line.lower() for line in rig.preparation)
    skeleton = rig.character.skeletons[0]
    assert len(rig.found_from) == skeleton.joint_count == 23
    assert "thigh's line" in rig.found_from[skeleton.joint_names.index("LeftUpLeg")]
    fitted = rigforge.joint_positions(skeleton, skeleton.rest_pose)
    left_hand = fitted[skeleton.joint_names.index("LeftHand")]
    truth = humanoid.joint_positions[rigforge.HUMANOID_JOINT_NAMES.index("LeftHand")]
    assert np.linalg.norm(left_hand - truth) < 0.05 * humanoid.height, "faces +Z: the left hand is on the left"


def test_fit_assess_and_weights_of_a_bare_mesh():
    humanoid = rigforge.generate_humanoid(seed=2)
    primitive = humanoid.character.meshes[0].primitives[0]
    fit = rigforge.fit_humanoid(primitive.positions, primitive.indices)
    error = np.linalg.norm(fit.joint_positions - humanoid.joint_positions, axis=1)
    assert error.mean() < 0.03 * humanoid.height
    assert fit.skeleton().joint_names == rigforge.HUMANOID_JOINT_NAMES
    confidence = rigforge.assess_humanoid(primitive.positions, primitive.indices, fit.joint_positions)
    assert confidence.score >= rigforge.HUMANOID_THRESHOLD
    skeleton = humanoid.character.skeletons[0]
    joints, weights, report = rigforge.compute_skin_weights(primitive.positions, primitive.indices, skeleton,
                                                            method="nearest")
    assert joints.shape == weights.shape == (primitive.vertex_count, 4)
    assert joints.max() < skeleton.joint_count and np.all(weights[:, 0] > 0)
    np.testing.assert_allclose(weights.sum(axis=1), 1.0, atol=1e-5)
    assert report.requested == "nearest"
    with pytest.raises(rigforge.UsageError, match="indices: expected vertex indices in"):
        rigforge.compute_skin_weights(primitive.positions, np.array([[0, 1, 10 ** 7]]), skeleton)
    bad = primitive.positions.copy()
    bad[5, 0] = np.nan
    with pytest.raises(rigforge.UsageError, match="positions: expected finite values"):
        rigforge.fit_humanoid(bad, primitive.indices)


def test_scan_damage_returns_a_new_character():
    humanoid = rigforge.generate_humanoid(seed=4)
    damage = rigforge.ScanDamage()
    damage.holes = 3
    damage.loose_pieces = 2
    damaged, applied = rigforge.apply_scan_damage(humanoid.character, damage)
    assert len(applied) >= 2
    before = humanoid.character.meshes[0].primitives[0]
    after = damaged.meshes[0].primitives[0]
    assert after.triangle_count != before.triangle_count
    assert before.triangle_count == rigforge.generate_humanoid(seed=4).character.meshes[0].primitives[0].triangle_count
