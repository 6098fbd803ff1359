"""Characters and clips made from numpy arrays: they validate, save and load back to the same arrays, pose
and skin as the library does, and bad shapes or values raise UsageError."""

import numpy as np
import pytest

import rigforge


def two_bone_skeleton():
    skeleton = rigforge.Skeleton()
    skeleton.name = "arm"
    skeleton.add_joint("root")
    skeleton.add_joint("elbow", 0, rigforge.Transform(translation=[0, 1, 0]))
    skeleton.add_joint("hand", 1, rigforge.Transform(translation=[0, 1, 0]))
    return skeleton


def bar_mesh():
    """A thin bar along +Y from 0 to 2 m: 4 vertices per ring, 9 rings."""
    rings = np.linspace(0.0, 2.0, 9)
    square = np.array([[0.05, 0.05], [-0.05, 0.05], [-0.05, -0.05], [0.05, -0.05]])
    positions = np.array([[x, y, z] for y in rings for x, z in square], dtype=np.float32)
    triangles = []
    for ring in range(8):
        for side in range(4):
            a, b = ring * 4 + side, ring * 4 + (side + 1) % 4
            triangles += [[a, b, b + 4], [a, b + 4, a + 4]]
    return positions, np.array(triangles)


def test_a_skinned_character_from_arrays_round_trips(out):
    skeleton = two_bone_skeleton()
    positions, triangles = bar_mesh()
    # Each vertex follows the bone it lies along, blended near the elbow.
    heights = positions[:, 1]
    elbow_weight = np.clip((heights - 0.8) / 0.4, 0.0, 1.0)
    joints = np.stack([np.zeros(len(heights)), np.ones(len(heights))], axis=1).astype(np.int64)
    weights = np.stack([1.0 - elbow_weight, elbow_weight], axis=1)
    character = rigforge.make_character(skeleton=skeleton, positions=positions, triangles=triangles, joints=joints,
                                        weights=weights, name="bar")
    character.validate()
    primitive = character.meshes[0].primitives[0]
    np.testing.assert_array_equal(primitive.positions, positions)
    np.testing.assert_array_equal(primitive.indices, triangles)
    assert primitive.influences_per_vertex == 4
    np.testing.assert_allclose(primitive.weights.sum(axis=1), 1.0, atol=1e-6)

    times = np.array([0.0, 0.5, 1.0], dtype=np.float32)
    translations = np.repeat(skeleton.rest_translations[None], 3, axis=0)
    rotations = np.repeat(skeleton.rest_rotations[None], 3, axis=0)
    bend = np.array([0.0, np.pi / 4, np.pi / 2])
    rotations[:, 1] = np.stack([np.zeros(3), np.zeros(3), np.sin(bend / 2), np.cos(bend / 2)], axis=1)
    clip = rigforge.clip_from_poses(skeleton, times, translations, rotations, name="bend")
    animated = rigforge.make_character(skeleton=skeleton, positions=positions, triangles=triangles,
                                       joints=joints, weights=weights, clips=[clip], name="bar")
    path = out / "bar.glb"
    rigforge.save(animated, str(path))
    back = rigforge.load(str(path))
    np.testing.assert_allclose(back.meshes[0].primitives[0].positions, positions, atol=1e-6)
    np.testing.assert_allclose(back.meshes[0].primitives[0].weights, primitive.weights, atol=1e-6)
    # The GLB holds the mesh's node beside the joints: compare the joints by name.
    arm = [back.skeletons[0].find_joint(name) for name in ("root", "elbow", "hand")]
    np.testing.assert_allclose(rigforge.sample_positions(back, "bend", times)[:, arm],
                               rigforge.sample_positions(animated, "bend", times), atol=1e-5)
    # At the end of the clip the elbow is bent 90° about +Z: the hand is at (-1, 1, 0).
    np.testing.assert_allclose(rigforge.sample_positions(back, 0, [1.0])[0, arm[2]], [-1, 1, 0], atol=1e-5)

    # Skinning the bent pose moves the tip of the bar with the hand and leaves its base alone.
    pose = rigforge.sample(back.skeletons[0], back.clips[0], 1.0)
    posed = rigforge.posed_vertices(back, pose)[0]
    tip = np.argmax(positions[:, 1])
    base = np.argmin(positions[:, 1])
    np.testing.assert_allclose(posed[base], positions[base], atol=1e-5)
    assert posed[tip][0] < -0.9 and abs(posed[tip][1] - 1.0) < 0.1


def test_a_static_mesh_from_arrays():
    positions, triangles = bar_mesh()
    character = rigforge.make_character(positions=positions, triangles=triangles)
    assert len(character.skeletons) == 0 and character.meshes[0].vertex_count == len(positions)
    assert character.meshes[0].primitives[0].influences_per_vertex == 0


def test_bad_arrays_raise_usage_errors():
    skeleton = two_bone_skeleton()
    positions, triangles = bar_mesh()
    with pytest.raises(rigforge.UsageError, match=r"positions: expected an array of shape \(N, 3\)"):
        rigforge.make_character(positions=positions[:, :2], triangles=triangles)
    with pytest.raises(rigforge.UsageError, match="triangles: expected vertex indices"):
        rigforge.make_character(positions=positions, triangles=triangles + 100)
    with pytest.raises(rigforge.UsageError, match="expected finite values"):
        bad = positions.copy()
        bad[3, 1] = np.nan
        rigforge.make_character(positions=bad, triangles=triangles)
    with pytest.raises(rigforge.UsageError, match="joints and weights"):
        rigforge.make_character(skeleton=skeleton, positions=positions, triangles=triangles,
                                joints=np.full((len(positions), 1), 7), weights=np.ones((len(positions), 1)))
    with pytest.raises(rigforge.UsageError, match="expected both or neither"):
        rigforge.make_character(skeleton=skeleton, positions=positions, triangles=triangles,
                                joints=np.zeros((len(positions), 1)))
    times = np.array([0.0, 1.0])
    with pytest.raises(rigforge.UsageError, match="rotations"):
        rigforge.clip_from_poses(skeleton, times, np.zeros((2, 3, 3)), np.zeros((2, 3, 4)))
    with pytest.raises(rigforge.UsageError, match=r"translations: expected an array of shape \(2, 3, 3\)"):
        rigforge.clip_from_poses(skeleton, times, np.zeros((2, 2, 3)), np.zeros((2, 3, 4)))
    with pytest.raises(rigforge.Error):
        rigforge.clip_from_poses(skeleton, np.array([1.0, 0.0]), np.zeros((2, 3, 3)),
                                 np.tile([0, 0, 0, 1.0], (2, 3, 1)))
