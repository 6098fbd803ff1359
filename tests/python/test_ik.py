"""IK through the module: every solver by name on a leg of CMU's 01_01, settings by name, constraints, armatures
and their files, compared with `rigforge ik` where the CLI does the same job."""

import copy
import math
import pickle
import subprocess

import numpy as np
import pytest

import rigforge

SOLVERS = [
    "jacobian-transpose",
    "pseudo-inverse",
    "dls",
    "sdls",
    "ccd-backward",
    "ccd-forward",
    "fabrik",
    "two-bone",
    "hybrid",
]
MODES = ["sequential", "multi-fabrik", "jacobian", "priority"]


def quat_mul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array([
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ])


def quat_conj(q):
    return np.array([-q[0], -q[1], -q[2], q[3]])


def axis_angle(axis, angle):
    axis = np.asarray(axis, float)
    axis = axis / np.linalg.norm(axis)
    return np.r_[axis * math.sin(angle / 2), math.cos(angle / 2)]


@pytest.fixture(scope="module")
def walk(walk_bvh):
    return rigforge.load(str(walk_bvh))


@pytest.fixture(scope="module")
def skeleton(walk):
    return walk.skeletons[0]


@pytest.fixture(scope="module")
def rest(skeleton):
    return rigforge.Pose.rest(skeleton)


def bent_leg(skeleton, rest, side="Left", hip_angle=-0.6, knee_angle=0.9):
    """The rest pose with the hip swung and the knee bent: its foot position is reachable by construction."""
    pose = rest.copy()
    rotations = pose.rotations
    hip = skeleton.find_joint(f"{side}UpLeg")
    knee = skeleton.find_joint(f"{side}Leg")
    rotations[hip] = quat_mul(rotations[hip], axis_angle([1, 0, 0.3], hip_angle))
    rotations[knee] = quat_mul(rotations[knee], axis_angle([1, 0, 0], knee_angle))
    pose.rotations = rotations
    return pose


def foot_goal(skeleton, rest, side="Left", **angles):
    return rigforge.joint_positions(skeleton, bent_leg(skeleton, rest, side, **angles))[
        skeleton.find_joint(f"{side}Foot")]


def test_solver_names_are_the_cli_names():
    assert rigforge.solver_names() == SOLVERS
    assert rigforge.armature_mode_names() == MODES


@pytest.mark.parametrize("solver", SOLVERS)
def test_every_solver_reaches_a_reachable_leg_target(skeleton, rest, solver):
    goal = foot_goal(skeleton, rest)
    chain = rigforge.IkChain(skeleton, "LeftUpLeg", "LeftFoot", solver=solver)
    assert chain.solver == solver and len(chain) == 3
    assert [skeleton.joint_names[j] for j in chain.joints] == ["LeftUpLeg", "LeftLeg", "LeftFoot"]
    before = rest.rotations
    result, solved = rigforge.solve_chain(skeleton, chain, rest, goal, rigforge.SolveParameters(max_iterations=200))
    assert isinstance(result, rigforge.SolveResult) and isinstance(solved, rigforge.Pose)
    assert result.converged and result.reachable
    assert result.position_error < 1e-4
    effector = rigforge.joint_positions(skeleton, solved)[chain.effector]
    assert np.linalg.norm(effector - goal) < 2e-4
    # Only the chain's joints turn; the pose passed in is untouched.
    others = [j for j in range(skeleton.joint_count) if j not in chain.joints]
    np.testing.assert_array_equal(solved.rotations[others], before[others])
    np.testing.assert_array_equal(solved.translations, rest.translations)
    np.testing.assert_array_equal(rest.rotations, before)


@pytest.mark.parametrize("solver", SOLVERS)
def test_an_unreachable_target_stretches_the_chain_towards_it(skeleton, rest, solver):
    chain = rigforge.IkChain(skeleton, "LeftUpLeg", "LeftFoot", solver=solver)
    positions = rigforge.joint_positions(skeleton, rest)
    root = positions[chain.root]
    far = root + np.array([2.0, -1.0, 1.5], dtype=np.float32)
    result, solved = rigforge.solve_chain(skeleton, chain, rest, far)
    assert not result.reachable and not result.converged
    assert np.isfinite(result.position_error)
    assert np.isfinite(solved.rotations).all() and np.isfinite(solved.translations).all()
    moved = rigforge.joint_positions(skeleton, solved)
    assert np.isfinite(moved).all()
    reach = sum(np.linalg.norm(positions[b] - positions[a]) for a, b in zip(chain.joints, chain.joints[1:]))
    direction = (moved[chain.effector] - root) / np.linalg.norm(moved[chain.effector] - root)
    wanted = (far - root) / np.linalg.norm(far - root)
    assert direction @ wanted > 0.999
    assert result.position_error == pytest.approx(np.linalg.norm(far - root) - reach, abs=1e-3)


def test_unknown_solver_names_raise_usage_error_listing_the_names(skeleton, rest):
    with pytest.raises(rigforge.UsageError) as raised:
        rigforge.IkChain(skeleton, "LeftUpLeg", "LeftFoot", solver="fabrk")
    for name in SOLVERS:
        assert name in str(raised.value)
    assert "'fabrk'" in str(raised.value)
    chain = rigforge.IkChain(skeleton, "LeftUpLeg", "LeftFoot")
    with pytest.raises(rigforge.UsageError, match="jacobian-transpose"):
        chain.solver = "newton"
    with pytest.raises(rigforge.UsageError, match="two-bone"):
        rigforge.solve_chain(skeleton, chain, rest, (0, 0, 0), solver="magic")
    assert chain.solver == "fabrik"
    # "ccd" is accepted for backward CCD, as on the command line.
    chain.solver = "ccd"
    assert chain.solver == "ccd-backward"


def test_bad_chains_and_targets_raise_usage_error(skeleton, rest):
    with pytest.raises(rigforge.UsageError, match="LeftTentacle"):
        rigforge.IkChain(skeleton, "LeftUpLeg", "LeftTentacle")
    with pytest.raises(rigforge.UsageError, match="below"):
        rigforge.IkChain(skeleton, "LeftUpLeg", "RightFoot")
    with pytest.raises(rigforge.UsageError, match="three joints|3 joints|exactly"):
        rigforge.ChainSolver(skeleton, rigforge.IkChain(skeleton, "Hips", "LeftFoot", solver="two-bone"))
    chain = rigforge.IkChain(skeleton, "LeftUpLeg", "LeftFoot")
    with pytest.raises(rigforge.UsageError, match="target"):
        rigforge.solve_chain(skeleton, chain, rest, (math.nan, 0, 0))
    with pytest.raises(rigforge.UsageError, match="IkTarget or a position"):
        rigforge.solve_chain(skeleton, chain, rest, "up")
    with pytest.raises(rigforge.UsageError, match="joints"):
        rigforge.solve_chain(skeleton, chain, rigforge.Pose(3), (0, 0, 0))
    chain.joints = [2, 4]
    with pytest.raises(rigforge.UsageError, match="parent"):
        chain.validate(skeleton)
    with pytest.raises(rigforge.UsageError):
        rigforge.IkTarget((0, 0, 0), position_weight=-1)


def test_orientation_targets_are_met_by_the_jacobian_solvers(skeleton, rest):
    bent = bent_leg(skeleton, rest)
    foot = skeleton.find_joint("LeftFoot")
    model = rigforge.model_matrices(skeleton, bent)[foot]
    orientation = rigforge.Transform.from_matrix(model).rotation
    target = rigforge.IkTarget(model[:3, 3], orientation)
    chain = rigforge.IkChain(skeleton, "LeftUpLeg", "LeftFoot", solver="dls")
    result, solved = rigforge.solve_chain(skeleton, chain, rest, target, rigforge.SolveParameters(max_iterations=200))
    assert result.converged, result
    assert result.orientation_error < 1e-3
    assert result.position_error < 1e-4
    np.testing.assert_allclose(target.orientation, orientation / np.linalg.norm(orientation), atol=1e-6)


def test_settings_by_name_round_trip():
    names = [name for name, _ in rigforge.SolverSettings.parameters()]
    assert names == [
        "maxStepAngle", "singularValueCutoff", "damping", "adaptiveDamping", "sdlsMaxAngle", "ccdMaxAngle",
        "poleVector", "softReach", "hybridFirst", "hybridSecond", "hybridBlend", "hybridCleanupIterations"
    ]
    assert all(description for _, description in rigforge.SolverSettings.parameters())
    values = {
        "maxStepAngle": 0.25, "singularValueCutoff": 1e-3, "damping": 0.2, "adaptiveDamping": True,
        "sdlsMaxAngle": 0.5, "ccdMaxAngle": 0.7, "poleVector": [0.1, -0.2, 1.5], "softReach": 0.1,
        "hybridFirst": "ccd-forward", "hybridSecond": "sdls", "hybridBlend": 0.3, "hybridCleanupIterations": 7
    }
    settings = rigforge.SolverSettings()
    defaults = rigforge.SolverSettings()
    for name, value in values.items():
        settings.set(name, value)
        got = settings.get(name)
        if name == "poleVector":
            np.testing.assert_allclose(got, value, rtol=1e-6)
        else:
            assert got == value, name
        attribute = "".join("_" + c.lower() if c.isupper() else c for c in name)
        assert np.all(getattr(settings, attribute) == got), attribute
        assert settings.get(attribute, as_text=True) == settings.get(name, as_text=True)
    assert settings != defaults
    # The text form (the CLI's --param) reads back to the same settings.
    again = rigforge.SolverSettings()
    for name in names:
        again.set(name, settings.get(name, as_text=True))
    assert again == settings
    assert rigforge.SolverSettings(**settings.to_dict()) == settings
    assert pickle.loads(pickle.dumps(settings)) == settings
    assert copy.deepcopy(settings) == settings and settings.copy() == settings
    # Attributes set by name too, keyword construction takes either spelling.
    assert rigforge.SolverSettings(damping=0.2).damping == 0.2
    assert rigforge.SolverSettings(max_step_angle=0.1).get("maxStepAngle") == 0.1
    assert rigforge.SolverSettings(adaptiveDamping="true").adaptive_damping is True
    assert "damping=0.2" in repr(settings)


def test_bad_settings_raise_usage_error_naming_the_parameter():
    settings = rigforge.SolverSettings()
    with pytest.raises(rigforge.UsageError) as raised:
        settings.set("dampening", 0.2)
    assert "maxStepAngle" in str(raised.value) and "hybridCleanupIterations" in str(raised.value)
    with pytest.raises(rigforge.UsageError, match="damping"):
        settings.damping = -1.0
    with pytest.raises(rigforge.UsageError, match="softReach"):
        settings.soft_reach = 0.5
    with pytest.raises(rigforge.UsageError, match="hybridFirst"):
        settings.hybrid_first = "hybrid"
    with pytest.raises(rigforge.UsageError, match="adaptiveDamping"):
        settings.adaptive_damping = 1
    with pytest.raises(rigforge.UsageError, match="hybridCleanupIterations"):
        settings.set("hybridCleanupIterations", 2.5)
    with pytest.raises(rigforge.UsageError, match="poleVector"):
        settings.pole_vector = [1, 2]
    with pytest.raises(rigforge.UsageError):
        settings.get("nothing")
    with pytest.raises(rigforge.UsageError, match="max_iterations"):
        rigforge.SolveParameters(max_iterations=-1)
    with pytest.raises(rigforge.UsageError, match="tolerance"):
        rigforge.SolveParameters().tolerance = math.inf
    assert settings == rigforge.SolverSettings(), "a refused value leaves the settings as they were"


def test_settings_reach_the_solver(skeleton, rest):
    goal = foot_goal(skeleton, rest)
    chain = rigforge.IkChain(skeleton, "LeftUpLeg", "LeftFoot", solver="ccd-backward")
    parameters = rigforge.SolveParameters(max_iterations=200)
    free, _ = rigforge.solve_chain(skeleton, chain, rest, goal, parameters)
    chain.settings.ccd_max_angle = 0.01  # refers into the chain
    assert chain.settings.ccd_max_angle == 0.01
    slow, _ = rigforge.solve_chain(skeleton, chain, rest, goal, parameters)
    assert slow.iterations > free.iterations
    parameters_copy = copy.copy(parameters)
    parameters_copy.max_iterations = 3
    assert parameters.max_iterations == 200
    short, _ = rigforge.solve_chain(skeleton, chain, rest, goal, parameters_copy)
    assert short.iterations <= 3 and not short.converged


def test_a_hinge_limit_holds_on_the_knee(skeleton, rest):
    knee = skeleton.find_joint("LeftLeg")
    foot = skeleton.find_joint("LeftFoot")
    hinge = rigforge.JointConstraint.hinge(knee, axis=(1, 0, 0), min_angle=0.0, max_angle=0.5)
    assert hinge.kind == "hinge" and hinge.joint == knee
    chain = rigforge.IkChain(skeleton, "LeftUpLeg", "LeftFoot", solver="ccd-backward", constraints=[hinge])
    assert len(chain.constraints) == 1
    goal = foot_goal(skeleton, rest, knee_angle=1.2)
    result, solved = rigforge.solve_chain(skeleton, chain, rest, goal, rigforge.SolveParameters(max_iterations=200))
    assert np.isfinite(result.position_error)
    relative = quat_mul(quat_conj(skeleton.rest_rotations[knee]), solved.rotations[knee])
    bone = skeleton.rest_translations[foot] / np.linalg.norm(skeleton.rest_translations[foot])
    assert hinge.violation(relative, bone) < 1e-3
    assert hinge.violation(axis_angle([1, 0, 0], 1.0), bone) == pytest.approx(0.5, abs=1e-4)
    projected = hinge.project(axis_angle([1, 0, 0], 1.0), bone)
    np.testing.assert_allclose(np.abs(projected @ axis_angle([1, 0, 0], 0.5)), 1.0, atol=1e-6)
    with pytest.raises(rigforge.UsageError):
        rigforge.JointConstraint.hinge(knee, axis=(0, 0, 0), min_angle=0.0, max_angle=0.5)
    with pytest.raises(rigforge.UsageError):
        rigforge.JointConstraint(knee, "twist", min_angle=1.0, max_angle=0.0)
    with pytest.raises(rigforge.UsageError, match="ball-socket"):
        rigforge.JointConstraint(knee, "socket")
    swing, twist = rigforge.swing_twist(axis_angle([0, 1, 0], 0.4), (0, 1, 0))
    np.testing.assert_allclose(np.abs(twist @ axis_angle([0, 1, 0], 0.4)), 1.0, atol=1e-9)
    np.testing.assert_allclose(np.abs(swing[3]), 1.0, atol=1e-9)


def test_chain_solver_solves_frames_with_progress_and_cancel(skeleton, rest):
    chain = rigforge.IkChain(skeleton, "LeftUpLeg", "LeftFoot", solver="fabrik")
    solver = rigforge.ChainSolver(skeleton, chain)
    goals = np.array([foot_goal(skeleton, rest, knee_angle=a) for a in np.linspace(0.4, 1.2, 40)])
    reports = []
    results, poses = solver.solve_frames(rest, goals, progress=lambda f, stage: reports.append((f, stage)))
    assert len(results) == len(poses) == 40
    assert all(r.converged for r in results)
    for goal, pose in zip(goals, poses):
        assert np.linalg.norm(rigforge.joint_positions(skeleton, pose)[chain.effector] - goal) < 2e-4
    assert reports[-1] == (1.0, "solving")
    assert all(b[0] >= a[0] for a, b in zip(reports, reports[1:]))
    # The same frames one by one give the same poses.
    one, pose = solver.solve(rest, goals[7])
    np.testing.assert_array_equal(pose.rotations, poses[7].rotations)
    with pytest.raises(rigforge.CancelledError):
        solver.solve_frames(rest, goals, progress=lambda f, stage: f < 0.5)
    with pytest.raises(ZeroDivisionError):
        solver.solve_frames(rest, goals, progress=lambda f, stage: 1 / 0)
    with pytest.raises(rigforge.UsageError, match="poses"):
        solver.solve_frames([rest, rest], goals)


def legs_armature(skeleton, mode):
    left = rigforge.IkChain(skeleton, "LeftUpLeg", "LeftFoot", name="leftLeg")
    right = rigforge.IkChain(skeleton, "RightUpLeg", "RightFoot", name="rightLeg", solver="dls")
    spine = rigforge.IkChain(skeleton, "LowerBack", "Spine1", name="spine", weight=0.0)
    return rigforge.IkArmature("legs", [rigforge.ArmatureChain(spine, 0), left, right], mode=mode)


@pytest.mark.parametrize("mode", MODES)
def test_armature_solves_both_legs_in_every_mode(skeleton, rest, mode):
    armature = legs_armature(skeleton, mode)
    assert armature.chain_names == ["spine", "leftLeg", "rightLeg"] and armature.mode == mode
    armature.validate(skeleton)
    spine_end = rigforge.joint_positions(skeleton, rest)[skeleton.find_joint("Spine1")]
    left = foot_goal(skeleton, rest, "Left")
    right = foot_goal(skeleton, rest, "Right", hip_angle=0.4, knee_angle=0.6)
    summary, solved = rigforge.solve_armature(skeleton, armature, rest, [spine_end, left, right],
                                              rigforge.SolveParameters(max_iterations=200))
    assert summary.converged, summary
    assert summary.max_position_error < 1e-4
    assert len(summary.chains) == 3 and all(isinstance(r, rigforge.SolveResult) for r in summary.chains)
    moved = rigforge.joint_positions(skeleton, solved)
    assert np.linalg.norm(moved[skeleton.find_joint("LeftFoot")] - left) < 2e-4
    assert np.linalg.norm(moved[skeleton.find_joint("RightFoot")] - right) < 2e-4
    # Targets by chain name give the same solve.
    again, solved_again = rigforge.solve_armature(skeleton, armature, rest, {
        "rightLeg": right, "leftLeg": left, "spine": spine_end}, rigforge.SolveParameters(max_iterations=200))
    np.testing.assert_array_equal(solved_again.rotations, solved.rotations)


def test_armature_targets_are_checked(skeleton, rest):
    armature = legs_armature(skeleton, "sequential")
    solver = rigforge.ArmatureSolver(skeleton, armature)
    assert solver.chain_count == 3
    with pytest.raises(rigforge.UsageError, match="3 targets"):
        solver.solve(rest, [(0, 0, 0)])
    with pytest.raises(rigforge.UsageError, match="spine"):
        solver.solve(rest, {"leftLeg": (0, 0, 0), "rightLeg": (0, 0, 0)})
    with pytest.raises(rigforge.UsageError, match="tail"):
        solver.solve(rest, {"leftLeg": (0, 0, 0), "rightLeg": (0, 0, 0), "spine": (0, 0, 0), "tail": (0, 0, 0)})
    broken = armature.copy()
    broken.order = [0, 0, 1]
    with pytest.raises(rigforge.UsageError):
        rigforge.ArmatureSolver(skeleton, broken)
    with pytest.raises(rigforge.UsageError, match="multi-fabrik"):
        armature.mode = "parallel"


def test_armature_solve_frames_and_the_jacobian_reference_pose(skeleton, rest):
    armature = legs_armature(skeleton, "jacobian")
    armature.settings.null_space_gain = 0.5
    solver = rigforge.ArmatureSolver(skeleton, armature, reference_pose=rest)
    spine_end = rigforge.joint_positions(skeleton, rest)[skeleton.find_joint("Spine1")]
    frames = [[spine_end, foot_goal(skeleton, rest, "Left", knee_angle=a),
               foot_goal(skeleton, rest, "Right", knee_angle=a)] for a in np.linspace(0.2, 1.0, 12)]
    summaries, poses = solver.solve_frames(rest, np.array(frames), rigforge.SolveParameters(max_iterations=300))
    assert len(summaries) == len(poses) == 12
    assert all(s.max_position_error < 1e-3 for s in summaries)
    with pytest.raises(rigforge.CancelledError):
        solver.solve_frames(rest, frames, progress=lambda f, stage: False)


def test_one_chain_matches_rigforge_ik(cli, walk_bvh, skeleton, rest, out):
    goal = foot_goal(skeleton, rest).astype(np.float32)
    text = ",".join(f"{v:.9g}" for v in goal)
    path = out / "ik.glb"
    subprocess.run([str(cli), "ik", str(walk_bvh), "--chain", "LeftUpLeg:LeftFoot", "--target", text, "--solver",
                    "sdls", "--param", "sdlsMaxAngle=0.5", "--iterations", "80", "-o", str(path)], check=True,
                   capture_output=True)
    written = rigforge.load(str(path))
    clip = written.clips[written.find_clip("ik")]
    from_cli = rigforge.joint_positions(written.skeletons[0], rigforge.sample(written.skeletons[0], clip, 0.0))

    chain = rigforge.IkChain(skeleton, "LeftUpLeg", "LeftFoot", solver="sdls",
                             settings=rigforge.SolverSettings(sdlsMaxAngle="0.5"))
    parameters = rigforge.SolveParameters(max_iterations=80)
    summary, solved = rigforge.solve_armature(skeleton, rigforge.IkArmature("cli", [chain]), rest, [goal], parameters)
    result, single = rigforge.solve_chain(skeleton, chain, rest, goal, parameters)
    ours = rigforge.joint_positions(skeleton, solved)
    np.testing.assert_allclose(ours, from_cli, atol=1e-5)
    np.testing.assert_allclose(rigforge.joint_positions(skeleton, single), from_cli, atol=1e-5)
    assert summary.chains[0].iterations == result.iterations


def test_armature_file_round_trip(skeleton, out):
    armature = legs_armature(skeleton, "priority")
    chain = armature.chains[1]
    chain.chain.constraints = [rigforge.JointConstraint.hinge(skeleton.find_joint("LeftLeg"), (1, 0, 0), -2.5, 0.0)]
    chain.chain.settings.damping = 0.2
    chain.priority = 1
    chains = armature.chains
    chains[1] = chain
    armature.chains = chains
    armature.settings.passes = 6
    path = out / "legs.json"
    rigforge.save_armature(armature, str(path), skeleton)
    loaded = rigforge.load_armature(str(path), skeleton)
    assert rigforge.armature_to_text(loaded, skeleton) == rigforge.armature_to_text(armature, skeleton)
    assert loaded.mode == "priority" and loaded.settings.passes == 6
    assert loaded.chains[1].priority == 1 and loaded.chains[1].chain.settings.damping == 0.2
    assert loaded.chains[1].chain.constraints[0].min_angle == pytest.approx(-2.5, abs=1e-6)
    with pytest.warns(rigforge.Warning, match="colour"):
        rigforge.parse_armature(path.read_text().replace('"mode"', '"colour": 1, "mode"'), skeleton)


@pytest.mark.parametrize("name", [
    "armature_duplicate_chain_names.json", "armature_hinge_zero_axis.json", "armature_truncated.json",
    "armature_unknown_joint.json", "armature_wrong_kind.json", "armature_parameter_wrong_type.json"
])
def test_bad_armature_files_raise_with_file_and_location(source_dir, skeleton, name):
    path = str(source_dir / "tests" / "data" / "bad" / name)
    expected = rigforge.ParseError if name == "armature_truncated.json" else rigforge.InvalidDataError
    with pytest.raises(expected) as raised:
        rigforge.load_armature(path, skeleton)
    assert raised.value.file == path
    assert raised.value.location
