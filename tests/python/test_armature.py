"""Armature analysis, skeleton matching and chain maps through the module, compared with `rigforge match`."""

import copy
import pickle
import subprocess
import warnings

import numpy as np
import pytest

import rigforge

MAIN_LABELS = {"spine", "arm.L", "arm.R", "leg.L", "leg.R"}


@pytest.fixture(scope="module")
def bcn_path(models):
    return models / "X" / "BCN_Epileptic.X"


@pytest.fixture(scope="module")
def walk(walk_bvh):
    return rigforge.load(str(walk_bvh))


@pytest.fixture(scope="module")
def bcn(bcn_path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rigforge.Warning)
        return rigforge.load(str(bcn_path))


@pytest.fixture(scope="module")
def walk_analysis(walk):
    return rigforge.analyze(walk)


@pytest.fixture(scope="module")
def bcn_analysis(bcn):
    return rigforge.analyze(bcn)


def limb_joint_names(analysis, label):
    limb = analysis.limb(label)
    return [analysis.joint_names[j] for j in limb.joints]


def test_analysis_of_the_walk_labels_its_limbs(walk, walk_analysis):
    a = walk_analysis
    assert isinstance(a, rigforge.ArmatureAnalysis)
    assert a.skeleton == 0 and a.skeleton_name == "01_01"
    assert a.joint_names == walk.skeletons[0].joint_names
    np.testing.assert_array_equal(a.parents, walk.skeletons[0].parents)
    assert a.rest_positions.shape == (38, 3) and a.rest_positions.dtype == np.float32
    np.testing.assert_allclose(a.rest_positions, rigforge.joint_positions(walk.skeletons[0], walk.skeletons[0].rest_pose),
                               atol=1e-6)
    assert MAIN_LABELS <= set(a.labels)
    assert a.labels == [limb.label for limb in a.limbs]
    assert limb_joint_names(a, "leg.L")[:4] == ["LHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot"]
    assert limb_joint_names(a, "arm.R") == ["RightShoulder", "RightArm", "RightForeArm", "RightHand"]
    assert a.find_limb("arm.L") == a.labels.index("arm.L")
    assert a.find_limb("tail") == -1 and a.limb("tail") is None
    for limb in a.limbs:
        assert all(a.parents[child] == parent for parent, child in zip(limb.joints, limb.joints[1:]))
    assert len(a.joint_roles) == 38 and a.joint_roles[a.joint_names.index("Head_End")] == "end site"
    for index, limb in enumerate(a.limbs):
        assert all(a.limb_of_joint[j] == index for j in limb.joints)
    # The body frame: BVH is +Y up and faces +Z after loading; the pelvis is the origin.
    frame = a.frame
    assert frame.up_detected and frame.up @ np.array([0, 1, 0]) > 0.99
    assert frame.facing @ np.array([0, 0, 1]) > 0.99
    np.testing.assert_allclose(frame.left, np.cross(frame.up, frame.facing), atol=1e-5)
    assert 1.3 < frame.height < 1.8
    assert a.labels[frame.legs[0]] == "leg.L" and a.labels[frame.legs[1]] == "leg.R"
    assert a.labels[frame.arms[0]] == "arm.L" and a.labels[frame.arms[1]] == "arm.R"
    np.testing.assert_allclose(frame.to_body(frame.origin), 0.0, atol=1e-6)
    # Names follow CMU's convention.
    assert a.profile.profile is not None and a.profile.profile.name == "cmu"
    assert a.profile.fraction == pytest.approx(1.0)
    canonical = a.canonical_joint_names()
    assert canonical[a.joint_names.index("LeftForeArm")] == "lowerArm.L"


def test_analysis_of_bcn_and_of_a_bare_skeleton(bcn, bcn_analysis):
    assert MAIN_LABELS <= set(bcn_analysis.labels)
    assert bcn_analysis.skeleton == rigforge.main_skeleton_index(bcn)
    assert bcn_analysis.frame.up @ np.array([0, 1, 0]) > 0.99
    assert "B_Hand_Left" in limb_joint_names(bcn_analysis, "arm.L")
    bare = rigforge.analyze(bcn.skeletons[bcn_analysis.skeleton])
    assert MAIN_LABELS <= set(bare.labels)
    geometry = rigforge.analyze(bcn, use_names=False)
    assert geometry.profile.profile is None and MAIN_LABELS <= set(geometry.labels)
    options = rigforge.ArmatureOptions(keep_stubs=True)
    assert len(rigforge.analyze(bcn, options=options).limbs) >= len(bcn_analysis.limbs)
    with pytest.raises(rigforge.UsageError):
        rigforge.analyze(bcn, 5)
    with pytest.raises(rigforge.UsageError, match="Character, Skeleton"):
        rigforge.analyze("BCN_Epileptic.X")
    with pytest.raises(rigforge.UsageError):
        rigforge.ArmatureOptions(profile_threshold=2.0)
    with pytest.raises(rigforge.UnsupportedError):
        rigforge.analyze(rigforge.Character())
    assert copy.deepcopy(bcn_analysis).labels == bcn_analysis.labels


def run_match(cli, source, target, out, *flags):
    path = out / ("cli" + "".join(f.strip("-") for f in flags) + ".json")
    subprocess.run([str(cli), "match", str(source), str(target), "-o", str(path), *flags], check=True,
                   capture_output=True)
    return path


def test_match_equals_the_chain_map_rigforge_match_writes(cli, walk_bvh, bcn_path, walk_analysis, bcn_analysis, out):
    chain_map = rigforge.match(walk_analysis, bcn_analysis)
    assert isinstance(chain_map, rigforge.ChainMap)
    assert chain_map.source == "01_01" and chain_map.target == bcn_analysis.skeleton_name
    assert MAIN_LABELS <= set(chain_map.labels)
    path = run_match(cli, walk_bvh, bcn_path, out)
    assert rigforge.chain_map_to_text(chain_map) == path.read_text()
    # Read back and resolved against the same analyses, the CLI's file is the module's map, field for field.
    from_cli = rigforge.load_chain_map(str(path))
    assert all(not p.source_joints for p in from_cli.pairs), "joint lists stay empty until resolved"
    assert rigforge.resolve_chain_map(from_cli, walk_analysis, bcn_analysis, str(path)) == chain_map
    # Characters are analysed on the way; the CLI's options have keyword counterparts.
    assert rigforge.match(rigforge.load(str(walk_bvh)), bcn_analysis) == chain_map
    strict = rigforge.match(walk_analysis, bcn_analysis, threshold=0.85)
    assert rigforge.chain_map_to_text(strict) == run_match(cli, walk_bvh, bcn_path, out, "--threshold", "0.85").read_text()
    assert len(strict) < len(chain_map) and strict.unmatched_source
    geometry = rigforge.match(rigforge.load(str(walk_bvh)), rigforge.load(str(bcn_path)), use_names=False)
    assert rigforge.chain_map_to_text(geometry) == run_match(cli, walk_bvh, bcn_path, out, "--geometry-only").read_text()
    weights = rigforge.MatchWeights(effector=2.0, direction=0.5)
    weighted = rigforge.match(walk_analysis, bcn_analysis, options=rigforge.MatchOptions(weights=weights))
    cli_weighted = run_match(cli, walk_bvh, bcn_path, out, "--alpha", "2", "--gamma", "0.5")
    assert rigforge.chain_map_to_text(weighted) == cli_weighted.read_text()


def test_pairs_carry_labels_joints_and_scores(walk_analysis, bcn_analysis):
    chain_map = rigforge.match(walk_analysis, bcn_analysis)
    for pair in chain_map:
        assert isinstance(pair, rigforge.ChainPair)
        assert walk_analysis.joint_names[pair.source_joints[0]] == pair.source_root
        assert walk_analysis.joint_names[pair.source_joints[-1]] == pair.source_effector
        assert bcn_analysis.joint_names[pair.target_joints[0]] == pair.target_root
        assert bcn_analysis.joint_names[pair.target_joints[-1]] == pair.target_effector
        assert walk_analysis.limbs[pair.source_limb].joints == pair.source_joints
        assert bcn_analysis.limbs[pair.target_limb].joints == pair.target_joints
        assert 0.55 <= pair.score <= 1.0
        terms = pair.terms
        assert pair.score == pytest.approx(rigforge.total_score(terms), abs=1e-6)
        assert terms == rigforge.score_chains(walk_analysis, pair.source_limb, bcn_analysis, pair.target_limb)
    arm = chain_map["arm.L"]
    assert (arm.source_root, arm.source_effector) == ("LeftShoulder", "LeftHand")
    assert (arm.target_root, arm.target_effector) == ("B_Clavicle_Left", "B_Hand_Left")
    assert tuple(arm.target) == ("B_Clavicle_Left", "B_Hand_Left")
    assert chain_map.find("leg.R").target_effector == "B_Toe_Right"
    assert chain_map.find("pinky.L") is None
    assert [tuple(e) for e in chain_map.unmatched_target] == [("B_LowerPelvis", "B_LowerPelvis"),
                                                                ("B_PTail1", "B_PTail3")]
    with pytest.raises(rigforge.UsageError, match="arm.L"):
        chain_map.find("wing.L")
    with pytest.raises(KeyError):
        chain_map["tail"]
    with pytest.raises(IndexError):
        chain_map[99]


def test_an_edited_pairing_saves_loads_and_resolves(walk_analysis, bcn_analysis, out):
    chain_map = rigforge.match(walk_analysis, bcn_analysis)
    original = chain_map.copy()
    arm = chain_map["arm.L"]
    arm.target_root = "B_Upperarm_Left" if "B_Upperarm_Left" in bcn_analysis.joint_names else \
        bcn_analysis.joint_names[arm.target_joints[1]]
    new_root = arm.target_root
    assert arm.target_joints == [] and arm.target_limb == -1, "a renamed side is no longer resolved"
    assert chain_map["arm.L"].target_root == "B_Clavicle_Left", "pairs are copies until assigned back"
    chain_map["arm.L"] = arm
    del chain_map["index.L"]
    assert "index.L" not in chain_map.labels and len(chain_map) == len(original) - 1
    assert chain_map != original and original["arm.L"].target_root == "B_Clavicle_Left"

    path = out / "edited.json"
    rigforge.save_chain_map(chain_map, str(path))
    loaded = rigforge.load_chain_map(str(path))
    assert rigforge.chain_map_to_text(loaded) == rigforge.chain_map_to_text(chain_map)
    resolved = rigforge.resolve_chain_map(loaded, walk_analysis, bcn_analysis, str(path))
    assert bcn_analysis.joint_names[resolved["arm.L"].target_joints[0]] == new_root
    assert resolved["arm.L"].target_joints == original["arm.L"].target_joints[1:]
    # A map built by hand, with its unmatched lists as tuples.
    pair = rigforge.ChainPair("leg.L", "LHipJoint", "LeftToeBase", "B_Hip_Left", "B_Toe_Left", score=0.9)
    by_hand = rigforge.ChainMap("01_01", bcn_analysis.skeleton_name, [pair], unmatched_target=[("B_PTail1", "B_PTail3")])
    by_hand.append(rigforge.ChainPair("leg.R", "RHipJoint", "RightToeBase", "B_Hip_Right", "B_Toe_Right"))
    assert by_hand.unmatched_target == [rigforge.ChainEnds("B_PTail1", "B_PTail3")]
    resolved = rigforge.resolve_chain_map(by_hand, walk_analysis, bcn_analysis)
    assert [p.label for p in resolved] == ["leg.L", "leg.R"] and all(p.target_joints for p in resolved)
    assert pickle.loads(pickle.dumps(chain_map)) == loaded
    with pytest.raises(rigforge.UsageError, match="leg.R"):
        pair.label = "wing"
    with pytest.raises(rigforge.UsageError):
        pair.score = 1.5


def test_chain_map_round_trip_keeps_every_field(walk_analysis, bcn_analysis, out):
    chain_map = rigforge.match(walk_analysis, bcn_analysis)
    path = out / "map.json"
    rigforge.save_chain_map(chain_map, str(path))
    loaded = rigforge.load_chain_map(str(path))
    assert rigforge.chain_map_to_text(loaded) == rigforge.chain_map_to_text(chain_map)
    assert rigforge.resolve_chain_map(loaded, walk_analysis, bcn_analysis) == chain_map
    assert rigforge.parse_chain_map(path.read_text()) == loaded
    with pytest.warns(rigforge.Warning, match="colour"):
        rigforge.parse_chain_map(path.read_text().replace('"source":', '"colour": 1, "source":', 1), "edited.json")


BAD_CHAIN_MAPS = {
    # file: (stage that fails, error class, JSON path or line)
    "chainmap_chains_wrong_type.json": ("load", rigforge.InvalidDataError, "/chains"),
    "chainmap_duplicate_chain.json": ("resolve", rigforge.InvalidDataError, "/chains/1/source"),
    "chainmap_effector_above_root.json": ("resolve", rigforge.InvalidDataError, "/chains/0/source/effector"),
    "chainmap_empty_joint_name.json": ("load", rigforge.InvalidDataError, "/chains/0/target/root"),
    "chainmap_not_utf8.json": ("load", rigforge.ParseError, "1"),
    "chainmap_score_overflows.json": ("load", rigforge.ParseError, "1"),
    "chainmap_truncated.json": ("load", rigforge.ParseError, "1"),
    "chainmap_unknown_joint.json": ("resolve", rigforge.InvalidDataError, "/chains/0/target/root"),
    "chainmap_unknown_label.json": ("load", rigforge.InvalidDataError, "/chains/0/label"),
    "chainmap_version_from_the_future.json": ("load", rigforge.UnsupportedError, "/version"),
    "chainmap_version_wrong_type.json": ("load", rigforge.InvalidDataError, "/version"),
}


def test_every_bad_chain_map_of_the_corpus_is_covered(source_dir):
    corpus = {p.name for p in (source_dir / "tests" / "data" / "bad").glob("chainmap_*")}
    assert corpus == set(BAD_CHAIN_MAPS)


@pytest.mark.parametrize("name", sorted(BAD_CHAIN_MAPS))
def test_bad_chain_maps_raise_the_right_error_with_file_and_location(source_dir, walk_analysis, bcn_analysis, name):
    stage, expected, location = BAD_CHAIN_MAPS[name]
    path = str(source_dir / "tests" / "data" / "bad" / name)
    with pytest.raises(expected) as raised:
        chain_map = rigforge.load_chain_map(path)
        assert stage == "resolve", "loading should have failed"
        rigforge.resolve_chain_map(chain_map, walk_analysis, bcn_analysis, path)
    error = raised.value
    assert error.file == path
    assert error.location == location
    assert error.message and "\n" not in str(error)
    assert str(error).startswith(path + ":" + location + ": ")


def test_name_profiles_can_be_listed_and_found(walk):
    names = [p.name for p in rigforge.name_profiles()]
    assert names == ["mixamo", "cmu", "biovision", "vrm", "unity", "godot", "smpl", "unreal"]
    mixamo = rigforge.find_name_profile("mixamo")
    assert isinstance(mixamo, rigforge.NameProfile) and mixamo.description
    assert mixamo.joint_name("upperArm.L") == "LeftArm"
    assert mixamo.joint_name("upperArm.L", with_prefix=True) == "mixamorig:LeftArm"
    assert mixamo.find("mixamorig:LeftArm") == "upperArm.L"
    assert mixamo.find("left_arm") == "upperArm.L"
    assert mixamo.find("Tentacle") is None
    assert "LeftArm" in mixamo.joint_names["upperArm.L"]
    assert rigforge.find_name_profile("blender") is None
    with pytest.raises(rigforge.UsageError, match="upperArm.L|canonical"):
        mixamo.joint_name("elbow")
    assert set(mixamo.joint_names) <= set(rigforge.canonical_joints())
    match = rigforge.detect_name_profile(walk.skeletons[0])
    assert match.profile.name == "cmu" and match.best_name == "cmu" and match.fraction > 0.75  # end sites count here
    assert match.canonical[walk.skeletons[0].find_joint("LeftUpLeg")] == "upperLeg.L"
    renaming = rigforge.profile_renaming("cmu", "mixamo")
    assert renaming["LeftUpLeg"] == "LeftUpLeg" and renaming["LeftForeArm"] == "LeftForeArm"
    vrm = rigforge.profile_renaming(mixamo, "vrm")
    assert vrm["mixamorig:LeftForeArm"] == "leftLowerArm"
    with pytest.raises(rigforge.UsageError, match="mixamo"):
        rigforge.profile_renaming("maya", "vrm")
    assert rigforge.guess_canonical_joint("LeftForeArm") == "lowerArm.L"
    assert rigforge.limb_labels()[:6] == ["spine", "neck", "arm.L", "arm.R", "leg.L", "leg.R"]
