"""No memory leak over 1 000 calls: loading, retargeting, array views and raised errors keep the process's
resident size flat once warmed up."""

import gc

import pytest

import rigforge


def resident_bytes():
    with open("/proc/self/statm") as statm:
        pages = int(statm.read().split()[1])
    import resource
    return pages * resource.getpagesize()


def short_bvh(walk_bvh, path, frames):
    """The walk cut to its first `frames` frames (a BVH file of its own)."""
    lines = walk_bvh.read_text().splitlines()
    motion = lines.index("MOTION")
    head = lines[:motion + 1] + [f"Frames: {frames}", lines[motion + 2]]
    path.write_text("\n".join(head + lines[motion + 3:motion + 3 + frames]) + "\n")
    return path


def one_round(path, missing):
    walk = rigforge.load(str(path))
    result = rigforge.retarget(walk, walk)
    views = (result.record.effectors, walk.skeletons[0].rest_rotations, result.character.skeletons[0].parents)
    assert all(view.size > 0 for view in views)
    with pytest.raises(rigforge.IoError):
        rigforge.load(str(missing))


def test_a_thousand_calls_do_not_grow_the_process(walk_bvh, out):
    path = short_bvh(walk_bvh, out / "walk12.bvh", 12)
    missing = out / "missing.bvh"
    for _ in range(100):
        one_round(path, missing)
    gc.collect()
    before = resident_bytes()
    for _ in range(1000):
        one_round(path, missing)
    gc.collect()
    grown = resident_bytes() - before
    # A leak of the smallest object involved (the 12-frame record, ~40 kB, or the skeleton) per call would be
    # over 10 MB here; allocator noise stays well under 4 MB.
    assert grown < 4 * 1024 * 1024, f"resident size grew by {grown / 1e6:.1f} MB over 1000 calls"
