"""Loading and saving through the module, the Character's data as numpy arrays, and errors as exceptions."""

import numpy as np
import pytest

import rigforge


def test_bvh_loads_with_its_skeleton_and_clip(walk_bvh):
    walk = rigforge.load(str(walk_bvh))
    assert walk.source.format == "BVH"
    assert walk.source.detected_unit == "cmu"
    skeleton = walk.skeletons[0]
    assert skeleton.joint_count == 38
    assert skeleton.joint_names[0] == "Hips"
    parents = skeleton.parents
    assert parents.dtype == np.int32 and parents.shape == (38,)
    assert parents[0] == -1 and all(parents[j] < j for j in range(1, 38))
    clip = walk.clips[0]
    assert clip.skeleton == 0
    assert clip.max_key_count == 2752
    assert clip.estimated_fps == pytest.approx(120.0, rel=1e-3)
    rotations = skeleton.rest_rotations
    assert rotations.shape == (38, 4) and rotations.dtype == np.float32
    np.testing.assert_allclose(np.linalg.norm(rotations, axis=1), 1.0, atol=1e-6)
    hips = clip.find_tracks(0)
    assert hips.translation.values.shape == (2752, 3)
    assert hips.rotation.values.shape == (2752, 4)
    assert hips.rotation.interpolation == "LINEAR"
    assert clip.find_tracks(1000) is None


def test_mesh_attributes_are_views_of_the_character(models):
    bcn = rigforge.load(str(models / "X" / "BCN_Epileptic.X"))
    primitive = bcn.meshes[0].primitives[0]
    positions = primitive.positions
    assert positions.dtype == np.float32 and positions.shape == (primitive.vertex_count, 3)
    assert not positions.flags.owndata and positions.flags.writeable
    # Writing through the view changes the character itself.
    moved = positions[0].copy() + 1.0
    positions[0] = moved
    np.testing.assert_array_equal(bcn.meshes[0].primitives[0].positions[0], moved)
    weights = primitive.weights
    joints = primitive.joints
    assert weights.shape == (primitive.vertex_count, primitive.influences_per_vertex)
    assert joints.dtype == np.uint16 and joints.shape == weights.shape
    assert not weights.flags.writeable and not joints.flags.writeable
    with pytest.raises(ValueError):
        weights[0, 0] = 0.5
    np.testing.assert_allclose(weights.sum(axis=1), 1.0, atol=1e-5)
    assert np.all(np.diff(weights, axis=1) <= 1e-7), "influences sorted by decreasing weight"
    indices = primitive.indices
    assert indices.dtype == np.uint32 and indices.shape == (primitive.triangle_count, 3)
    assert indices.max() < primitive.vertex_count
    # A view keeps the character alive after the last Python name for it is gone.
    del bcn, primitive
    assert np.isfinite(positions).all()


def test_assigning_an_array_of_another_shape_is_refused(models):
    bcn = rigforge.load(str(models / "X" / "BCN_Epileptic.X"))
    primitive = bcn.meshes[0].primitives[0]
    with pytest.raises(rigforge.UsageError, match=r"positions: expected an array of shape"):
        primitive.positions = np.zeros((3, 3))
    doubled = primitive.positions * 2.0
    primitive.positions = doubled
    np.testing.assert_array_equal(primitive.positions, doubled.astype(np.float32))


def test_glb_round_trip_keeps_skin_and_clip(models, out):
    bcn = rigforge.load(str(models / "X" / "BCN_Epileptic.X"))
    path = out / "bcn.glb"
    rigforge.save(bcn, str(path))
    again = rigforge.load(str(path))
    assert rigforge.detect_format(str(path)) == "glb"
    assert again.skeletons[0].joint_names == bcn.skeletons[0].joint_names
    np.testing.assert_allclose(again.skeletons[0].rest_translations, bcn.skeletons[0].rest_translations, atol=1e-6)
    for a, b in zip(bcn.meshes, again.meshes):
        for pa, pb in zip(a.primitives, b.primitives):
            np.testing.assert_allclose(pb.positions, pa.positions, atol=1e-6)
            np.testing.assert_allclose(pb.weights, pa.weights, atol=1e-6)
            np.testing.assert_array_equal(pb.joints, pa.joints)
    assert len(again.clips) == len(bcn.clips)


def test_bvh_round_trip(walk_bvh, out):
    walk = rigforge.load(str(walk_bvh))
    path = out / "walk.bvh"
    rigforge.save(walk, str(path), units_per_metre=100.0)
    again = rigforge.load(str(path), unit="cm")
    times = np.linspace(0.0, walk.clips[0].duration, 9)
    np.testing.assert_allclose(rigforge.sample_positions(again, 0, times), rigforge.sample_positions(walk, 0, times),
                               atol=1e-4)


def test_a_missing_file_raises_an_io_error_naming_it(out):
    missing = out / "nothing-here.glb"
    with pytest.raises(rigforge.IoError) as raised:
        rigforge.load(str(missing))
    assert raised.value.code == "io"
    assert raised.value.file == str(missing)
    assert isinstance(raised.value, rigforge.Error) and isinstance(raised.value, RuntimeError)


def test_a_broken_bvh_raises_a_parse_error_with_its_line(source_dir):
    bad = source_dir / "tests" / "data" / "bad" / "bvh_truncated_last_frame.bvh"
    with pytest.raises(rigforge.Error) as raised:
        rigforge.load(str(bad))
    assert raised.value.code in ("parse", "invalid-data")
    assert raised.value.file == str(bad)
    assert raised.value.location != ""
    assert str(bad) in str(raised.value)


def test_bad_arguments_raise_usage_errors(walk_bvh):
    with pytest.raises(rigforge.UsageError, match="unit: expected"):
        rigforge.load(str(walk_bvh), unit="furlong")
    with pytest.raises(rigforge.UsageError, match="up: expected"):
        rigforge.load(str(walk_bvh), up="w")
    with pytest.raises(rigforge.UsageError):
        rigforge.Transform(rotation=[0, 0, 0, 0])


def test_a_failed_save_leaves_no_file(walk_bvh, out):
    walk = rigforge.load(str(walk_bvh))
    target = out / "no-such-folder" / "walk.glb"
    with pytest.raises(rigforge.IoError):
        rigforge.save(walk, str(target))
    assert not target.exists()
    with pytest.raises(rigforge.Error):
        rigforge.save(walk, str(out / "walk.unknown"))
    assert not (out / "walk.unknown").exists()


def test_repairs_arrive_as_warnings(models):
    morph = models / "glTF2" / "glTF-Sample-Models" / "AnimatedMorphCube-glTF" / "AnimatedMorphCube.gltf"
    with pytest.warns(rigforge.Warning, match="dropped 2 morph target"):
        cube = rigforge.load(str(morph))
    assert any("morph target" in sentence for sentence in cube.source.warnings)


def test_skeleton_built_in_python():
    skeleton = rigforge.Skeleton()
    root = skeleton.add_joint("root")
    child = skeleton.add_joint("child", root, rigforge.Transform(translation=[0, 1, 0]))
    assert (root, child) == (0, 1) and skeleton.children(0) == [1] and skeleton.depth(1) == 1
    with pytest.raises(rigforge.UsageError):
        skeleton.add_joint("child", 0)
    with pytest.raises(rigforge.UsageError):
        skeleton.add_joint("orphan", 7)
    pose = rigforge.Pose.rest(skeleton)
    rotations = pose.rotations
    rotations[0] = [0, 0, np.sin(np.pi / 4), np.cos(np.pi / 4)]  # 90° about +Z
    pose.rotations = rotations
    np.testing.assert_allclose(rigforge.joint_positions(skeleton, pose)[1], [-1, 0, 0], atol=1e-6)
    skeleton.validate()


def test_transform_matrix_round_trip():
    t = rigforge.Transform(translation=[1, 2, 3], rotation=[0, 0.6, 0, 0.8], scale=[2, 2, 2])
    m = t.matrix()
    assert m.shape == (4, 4)
    back = rigforge.Transform.from_matrix(m)
    np.testing.assert_allclose(back.translation, [1, 2, 3], atol=1e-6)
    np.testing.assert_allclose(back.scale, [2, 2, 2], atol=1e-6)
    np.testing.assert_allclose(np.abs(back.rotation), [0, 0.6, 0, 0.8], atol=1e-6)
    np.testing.assert_allclose(t.apply([1, 0, 0]), m[:3, :3] @ [1, 0, 0] + m[:3, 3], atol=1e-6)
