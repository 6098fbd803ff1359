"""Forward kinematics, clip sampling and skinning from Python agree with each other and with the data."""

import numpy as np
import pytest

import rigforge


@pytest.fixture(scope="module")
def bcn(models):
    return rigforge.load(str(models / "X" / "BCN_Epileptic.X"))


def test_model_matrices_and_joint_positions_agree(walk_bvh):
    walk = rigforge.load(str(walk_bvh))
    skeleton = walk.skeletons[0]
    pose = rigforge.sample(skeleton, walk.clips[0], 3.0)
    matrices = rigforge.model_matrices(skeleton, pose)
    assert matrices.shape == (skeleton.joint_count, 4, 4)
    np.testing.assert_allclose(matrices[:, :3, 3], rigforge.joint_positions(skeleton, pose), atol=1e-5)
    np.testing.assert_allclose(matrices[:, 3], np.tile([0, 0, 0, 1], (skeleton.joint_count, 1)), atol=1e-6)
    # Each joint's matrix is its parent's times its local transform.
    parents = skeleton.parents
    for joint in range(1, skeleton.joint_count):
        local = pose[joint].matrix()
        np.testing.assert_allclose(matrices[joint], matrices[parents[joint]] @ local, atol=1e-4)
    # sample_positions is the same forward kinematics over many times.
    times = [0.0, 3.0, 10.0]
    sampled = rigforge.sample_positions(walk, 0, times)
    np.testing.assert_allclose(sampled[1], rigforge.joint_positions(skeleton, pose), atol=1e-5)


def test_sampling_clamps_to_the_clip(walk_bvh):
    walk = rigforge.load(str(walk_bvh))
    clip = walk.clips[0]
    before = rigforge.sample_positions(walk, 0, [clip.start_time - 5.0, clip.start_time])
    np.testing.assert_allclose(before[0], before[1], atol=1e-6)
    after = rigforge.sample_positions(walk, 0, [clip.end_time, clip.end_time + 5.0])
    np.testing.assert_allclose(after[0], after[1], atol=1e-6)


def test_skinning_at_the_bind_pose_gives_the_bind_positions(bcn):
    skeleton = bcn.skeletons[0]
    posed = rigforge.posed_vertices(bcn, rigforge.Pose.rest(skeleton))
    primitives = [p for instance in bcn.instances for p in bcn.meshes[instance.mesh].primitives]
    assert len(posed) == len(primitives)
    for vertices, primitive in zip(posed, primitives):
        assert vertices.shape == (primitive.vertex_count, 3)
        np.testing.assert_allclose(vertices, primitive.positions, atol=2e-4)


def test_skinning_follows_a_bent_joint(bcn):
    skeleton = bcn.skeletons[0]
    pose = rigforge.Pose.rest(skeleton)
    primitive = bcn.meshes[bcn.instances[0].mesh].primitives[0]
    skin = bcn.skins[bcn.instances[0].skin]
    # The joint that moves most vertices fully: turn it 90° and its vertices move, the others stay.
    top = primitive.joints[:, 0][primitive.weights[:, 0] > 0.999]
    joint_in_skin = np.bincount(top).argmax()
    joint = skin.joints[joint_in_skin]
    rotations = pose.rotations
    quarter = np.array([np.sin(np.pi / 4), 0, 0, np.cos(np.pi / 4)])
    x, y, z, w = rotations[joint]
    a, b, c, d = quarter
    rotations[joint] = [w * a + x * d + y * c - z * b, w * b - x * c + y * d + z * a,
                        w * c + x * b - y * a + z * d, w * d - x * a - y * b - z * c]
    pose.rotations = rotations
    moved = rigforge.posed_vertices(bcn, pose)[0]
    delta = np.linalg.norm(moved - primitive.positions, axis=1)
    bound = (primitive.joints[:, 0] == joint_in_skin) & (primitive.weights[:, 0] > 0.999)
    assert np.median(delta[bound]) > 0.01
    unaffected = ~np.isin(primitive.joints, np.flatnonzero(np.isin(skin.joints, [joint] + descendants(skeleton, joint)))).any(axis=1)
    assert np.max(delta[unaffected], initial=0.0) < 1e-4


def descendants(skeleton, joint):
    found, frontier = [], [joint]
    while frontier:
        children = [c for j in frontier for c in skeleton.children(j)]
        found += children
        frontier = children
    return found


def test_a_pose_of_the_wrong_size_is_refused(bcn, walk_bvh):
    walk = rigforge.load(str(walk_bvh))
    with pytest.raises(rigforge.UsageError, match="pose: expected"):
        rigforge.joint_positions(bcn.skeletons[0], rigforge.Pose.rest(walk.skeletons[0]))
    with pytest.raises(rigforge.UsageError, match="clip: expected an index or a name"):
        rigforge.sample_positions(walk, walk.clips[0], [0.0])
    with pytest.raises(rigforge.UsageError, match="skeleton: expected an index"):
        rigforge.posed_vertices(bcn, rigforge.Pose.rest(bcn.skeletons[0]), skeleton=4)
