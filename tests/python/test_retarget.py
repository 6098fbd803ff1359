"""Retargeting from Python: the same result as `rigforge retarget`, the per-frame record as arrays, options by
name, progress and cancellation, and two retargets at once on two threads (the GIL is released)."""

import json
import subprocess
import threading

import numpy as np
import pytest

import rigforge


@pytest.fixture(scope="module")
def walk(walk_bvh):
    return rigforge.load(str(walk_bvh))


@pytest.fixture(scope="module")
def bcn(models):
    return rigforge.load(str(models / "X" / "BCN_Epileptic.X"))


@pytest.fixture(scope="module")
def walk_onto_bcn(walk, bcn):
    return rigforge.retarget(walk, bcn)


def test_the_result_equals_the_cli_output(walk_bvh, models, cli, out, walk, bcn, walk_onto_bcn):
    cli_path = out / "cli.glb"
    report = subprocess.run([str(cli), "retarget", "--source", str(walk_bvh), "--target",
                             str(models / "X" / "BCN_Epileptic.X"), "-o", str(cli_path), "--json"],
                            check=True, capture_output=True, text=True)
    cli_metrics = json.loads(report.stdout)[0]["metrics"]
    python_path = out / "python.glb"
    rigforge.save(walk_onto_bcn.character, str(python_path))
    assert python_path.read_bytes() == cli_path.read_bytes()
    metrics = walk_onto_bcn.metrics.as_dict()
    for name in ("effectorErrorMean", "effectorErrorMax", "footSlidingAfterCm", "plantedFootGapMax", "liftMax"):
        assert metrics[name] == pytest.approx(cli_metrics[name], rel=1e-6, abs=1e-9), name


def test_the_record_is_a_set_of_read_only_views(walk, walk_onto_bcn):
    record = walk_onto_bcn.record
    frames, chains = record.frames, record.chains
    assert frames == walk.clips[0].max_key_count
    assert record.effectors.shape == (frames, chains, 3) and record.goals.shape == (frames, chains, 3)
    assert record.ankles.shape == (frames, 2, 3)
    assert record.final_rotations.size == 0, "local poses are kept only when asked"
    assert record.final_positions.size == 0, "so are every joint's positions"
    assert 0 < record.joint_acceleration_mean and record.bone_length_change_max < 1e-5
    for array in (record.effectors, record.times, record.ankles, record.sole_heights):
        assert not array.flags.writeable and not array.flags.owndata
    errors = record.effector_errors
    np.testing.assert_allclose(errors, np.linalg.norm(record.effectors - record.goals, axis=2), atol=1e-6)
    assert errors.max() == pytest.approx(walk_onto_bcn.metrics.effector_error_max, rel=1e-4)
    assert errors.max() < 0.005
    assert len(record.feet) == 2 and all(foot.contact_frames > 20 for foot in record.feet)
    np.testing.assert_allclose(record.up, [0, 1, 0], atol=1e-6)
    assert 1.5 < record.target_height < 2.0 and np.isfinite(record.floor_height)
    assert record.feet[0].contact.dtype == np.bool_ and record.feet[0].contact.shape == (frames,)
    labels = {chain.label for chain in walk_onto_bcn.chains}
    assert {"leg.L", "leg.R", "arm.L", "arm.R"} <= labels
    # The record outlives the result it came from.
    times = rigforge.retarget(walk, walk).record.times
    assert times.shape == (frames,) and np.all(np.diff(times) > 0)


def test_the_record_keeps_local_poses_when_asked(walk, bcn, walk_onto_bcn):
    options = rigforge.RetargetOptions()
    options.bake.record_poses = True
    result = rigforge.retarget(walk, bcn, options=options)
    record = result.record
    for poses in (record.imitated_rotations, record.final_rotations):
        assert poses.shape == (record.frames, record.joints, 4)
        np.testing.assert_allclose(np.linalg.norm(poses, axis=2), 1.0, atol=1e-5)
    assert record.final_translations.shape == (record.frames, record.joints, 3)
    assert record.final_positions.shape == (record.frames, record.joints, 3)
    np.testing.assert_array_equal(record.ankles, walk_onto_bcn.record.ankles)
    ankles = [chain.target_joints[-1] for chain in result.chains if chain.label.startswith("leg")]
    np.testing.assert_array_equal(record.final_positions[:, ankles], record.ankles)
    timed = ("secondsPerFrame",)
    kept = {name: value for name, value in result.metrics.as_dict().items() if name not in timed}
    assert kept == {name: value for name, value in walk_onto_bcn.metrics.as_dict().items() if name not in timed}
    divergence = record.rotation_divergence_max
    assert divergence.shape == (record.frames,) and divergence.max() == pytest.approx(
        result.metrics.rotation_divergence_max, rel=1e-6)


def test_the_baked_clip_plays_what_the_record_says(walk, bcn):
    options = rigforge.RetargetOptions()
    options.bake.record_poses = True
    result = rigforge.retarget(walk, bcn, options=options)
    character = result.character
    clip = result.clip
    record = result.record
    picked = [0, record.frames // 2, record.frames - 1]
    played = rigforge.sample_positions(character, 0, record.times[picked])
    np.testing.assert_allclose(played, record.final_positions[picked], atol=1e-4)
    assert clip.skeleton == 0 and len(character.clips) == 1


def test_options_by_name(walk, bcn):
    options = rigforge.RetargetOptions()
    options.root.in_place = True
    options.ik.solver = "fabrik"
    options.indexing = "index"
    options.limb_scale_by_label = {"arm.L": 0.0}
    options.bake.record_poses = True
    assert options.limb_scale_by_label == {"arm.L": 0.0}
    assert options.ik.solver == "fabrik" and options.indexing == "index"
    result = rigforge.retarget(walk, bcn, options=options)
    hips = result.record.final_positions[:, 0, :]
    assert np.ptp(hips[:, 0]) < 0.05 and np.ptp(hips[:, 2]) < 0.05, "in place: no horizontal root motion"
    assert {chain.solver for chain in result.chains} == {"fabrik"}
    with pytest.raises(rigforge.UsageError, match="ik.solver: expected a solver name"):
        options.ik.solver = "magic"
    with pytest.raises(rigforge.UsageError, match="indexing"):
        options.indexing = "sideways"
    with pytest.raises(rigforge.UsageError, match="limb label"):
        options.limb_scale_by_label = {"tentacle": 1.0}
    options.ik.solver = None
    assert options.ik.solver is None


def test_bad_inputs_raise(walk, models):
    box = rigforge.load(str(models / "OBJ" / "box.obj"))
    with pytest.raises(rigforge.InvalidDataError, match="rig it first"):
        rigforge.retarget(walk, box)
    with pytest.raises(rigforge.UsageError, match=r"clip: expected one of \["):
        rigforge.retarget(walk, walk, clip="no such clip")
    with pytest.raises(rigforge.UsageError, match="clip: expected an index"):
        rigforge.retarget(walk, walk, clip=3)
    with pytest.raises(rigforge.UsageError, match="source_pose"):
        rigforge.retarget(walk, walk, source_pose="sideways")


def test_progress_rises_and_can_cancel(walk, bcn):
    heard = []
    rigforge.retarget(walk, bcn, progress=lambda fraction, stage: heard.append((fraction, stage)))
    fractions = [fraction for fraction, _ in heard]
    assert fractions == sorted(fractions) and fractions[-1] == 1.0
    assert {"solving", "baking"} <= {stage for _, stage in heard}

    calls = []

    def stop_when_solving(fraction, stage):
        calls.append(stage)
        return stage != "solving"

    with pytest.raises(rigforge.CancelledError) as cancelled:
        rigforge.retarget(walk, bcn, progress=stop_when_solving)
    assert cancelled.value.code == "cancelled"
    assert calls[-1] == "solving"

    def broken(fraction, stage):
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        rigforge.retarget(walk, bcn, progress=broken)


def test_two_threads_retarget_at_once(walk, bcn, walk_onto_bcn):
    reports = []
    results = [None, None]
    lock = threading.Lock()

    def run(slot):
        def heard(fraction, stage):
            with lock:
                reports.append(slot)
        results[slot] = rigforge.retarget(walk, bcn, progress=heard)

    threads = [threading.Thread(target=run, args=(slot,)) for slot in (0, 1)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for result in results:
        np.testing.assert_array_equal(result.record.ankles, walk_onto_bcn.record.ankles)
        np.testing.assert_array_equal(result.record.effectors, walk_onto_bcn.record.effectors)
    # With the GIL held for the whole call, one thread's reports would all come before the other's.
    switches = sum(1 for a, b in zip(reports, reports[1:]) if a != b)
    assert switches >= 3, f"the two retargets did not overlap: {reports}"
