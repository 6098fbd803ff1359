"""Rendering through the module (headless EGL): contact sheets as numpy arrays equal to `rigforge render`,
PNG files, and Character._repr_png_ for Jupyter."""

import subprocess
import threading

import numpy as np
import pytest

import rigforge

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def human(human_mesh):
    return rigforge.load(str(human_mesh))


@pytest.fixture(scope="module")
def walk(walk_bvh):
    return rigforge.load(str(walk_bvh))


@pytest.fixture(scope="module")
def rigged(human):
    return rigforge.rig(human, weights="nearest")


def _background(image):
    """The most common colour of an image: the background."""
    colours, counts = np.unique(image.reshape(-1, image.shape[2]), axis=0, return_counts=True)
    return colours[np.argmax(counts)]


def _differs(image, colour, tolerance=24):
    return np.abs(image.astype(int) - colour.astype(int)).sum(axis=-1) > tolerance


def _shows_something(cell):
    """Pixels other than the background cover a good share of the cell and of its middle (not only the frame,
    the label and the grid)."""
    differs = _differs(cell, _background(cell))
    h, w = differs.shape
    return differs.mean() > 0.05 and differs[h // 4:3 * h // 4, w // 4:3 * w // 4].mean() > 0.05


def test_render_is_an_image_of_the_character(human):
    image = rigforge.render(human)
    assert image.shape == (256, 256, 4) and image.dtype == np.uint8
    assert np.all(image[..., 3] == 255)
    assert _shows_something(image)
    rgb = rigforge.render(human, alpha=False)
    assert rgb.shape == (256, 256, 3)
    np.testing.assert_array_equal(rgb, image[..., :3])


def test_render_equals_the_cli(human, human_mesh, walk, walk_bvh, cli, out):
    path = out / "human.png"
    subprocess.run([str(cli), "render", str(human_mesh), "-o", str(path), "--size", "128x96", "--view", "side"],
                   check=True, capture_output=True)
    np.testing.assert_array_equal(rigforge.render(human, size=(128, 96), view="side"), rigforge.load_png(str(path)))
    path = out / "walk.png"
    subprocess.run([str(cli), "render", str(walk_bvh), "-o", str(path), "--size", "96x96", "--frames", "0:200:100",
                    "--contacts"], check=True, capture_output=True)
    np.testing.assert_array_equal(rigforge.render(walk, size=(96, 96), frames="0:200:100", contacts=True),
                                  rigforge.load_png(str(path)))


def test_sheet_layout_and_options(walk, rigged):
    three = rigforge.render(walk, size=(64, 64), frames="0:200:100")
    assert three.shape == (64, 3 * 64, 4)
    grid = rigforge.render(walk, size=(64, 64), frames="0:300:100", columns=2)
    assert grid.shape == (2 * 64, 2 * 64, 4)
    beside = rigforge.render(walk, size=(64, 64), frames="0:200:100", compare=walk)
    assert beside.shape == (64, 6 * 64, 4)
    # Views, heat maps, markers and foot contacts change the picture.
    front = rigforge.render(rigged.character, size=(96, 96))
    assert not np.array_equal(front, rigforge.render(rigged.character, size=(96, 96), view="top"))
    heat = rigforge.render(rigged.character, size=(96, 96), weights="LeftArm")
    assert not np.array_equal(front, heat)
    marked = rigforge.render(rigged.character, size=(96, 96), markers=[rigforge.JointMarker(10, radius=0.08)])
    assert not np.array_equal(front, marked)
    contacts = rigforge.foot_contact_markers(walk)
    assert contacts and all(0 <= m.joint < walk.skeletons[0].joint_count and m.start <= m.end for m in contacts)
    # The left foot is planted from 6.97 s to 9.03 s (frames 837 to 1084 at 120 fps).
    planted = rigforge.render(walk, size=(64, 64), frames="850:1050:100")
    assert not np.array_equal(rigforge.render(walk, size=(64, 64), frames="850:1050:100", contacts=True), planted)


def test_bad_render_arguments(human, walk):
    with pytest.raises(rigforge.UsageError, match="view: expected front, side, top or persp, found 'back'"):
        rigforge.render(human, view="back")
    with pytest.raises(rigforge.UsageError, match="size: expected a cell size"):
        rigforge.render(human, size=(8, 8))
    with pytest.raises(rigforge.UsageError, match="weights: expected a joint of the character, found 'Nope'"):
        rigforge.render(human, weights="Nope")
    with pytest.raises(rigforge.UsageError, match="clip: no clip called 'nope'"):
        rigforge.render(walk, clip="nope")
    with pytest.raises(rigforge.UsageError, match="frames"):
        rigforge.render(walk, frames="a:b")
    with pytest.raises(rigforge.UsageError, match="columns: expected 1 to 1000"):
        rigforge.render(walk, columns=0)
    with pytest.raises(rigforge.UsageError, match="markers: expected joint indices below"):
        rigforge.render(walk, markers=[rigforge.JointMarker(1000)])


def test_png_files(human, out):
    image = rigforge.render(human, size=(64, 48))
    path = out / "image.png"
    rigforge.save_png(image, str(path))
    assert path.read_bytes().startswith(PNG_SIGNATURE)
    np.testing.assert_array_equal(rigforge.load_png(str(path)), image)
    rigforge.save_png(image[..., :3], str(path))
    np.testing.assert_array_equal(rigforge.load_png(str(path), alpha=False), image[..., :3])
    grey = np.arange(64 * 48, dtype=np.uint8).reshape(48, 64)
    rigforge.save_png(grey, str(path))
    loaded = rigforge.load_png(str(path))
    np.testing.assert_array_equal(loaded[..., 0], grey)
    np.testing.assert_array_equal(loaded[..., 2], grey)
    with pytest.raises(rigforge.UsageError, match="image: expected a uint8 array"):
        rigforge.save_png(image.astype(np.float32), str(path))
    with pytest.raises(rigforge.UsageError, match=r"found \(48, 64, 2\)"):
        rigforge.save_png(image[..., :2], str(path))
    missing = out / "no such folder" / "image.png"
    with pytest.raises(rigforge.IoError):
        rigforge.save_png(image, str(missing))
    assert not missing.exists()
    with pytest.raises(rigforge.Error):
        rigforge.load_png(str(out / "absent.png"))


def test_repr_png_shows_the_character(human, walk, out):
    png = human._repr_png_()
    assert isinstance(png, bytes) and png.startswith(PNG_SIGNATURE)
    path = out / "repr.png"
    path.write_bytes(png)
    still = rigforge.load_png(str(path))
    assert still.shape == (192, 2 * 192, 4), "front and side of the rest pose"
    assert _shows_something(still[:, :192]) and _shows_something(still[:, 192:])
    path.write_bytes(walk._repr_png_())
    assert rigforge.load_png(str(path)).shape == (192, 4 * 192, 4), "four frames of the clip"
    assert rigforge.Character()._repr_png_() is None


def test_rendering_from_threads_gives_the_same_pictures(human, walk):
    expected = [rigforge.render(human, size=(64, 64)), rigforge.render(walk, size=(64, 64), frames="0:100:50")]
    results = {}

    def draw(key, character, **kwargs):
        results[key] = rigforge.render(character, size=(64, 64), **kwargs)

    threads = [threading.Thread(target=draw, args=(i, human)) for i in range(3)]
    threads += [threading.Thread(target=draw, args=(10 + i, walk), kwargs={"frames": "0:100:50"}) for i in range(3)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for i in range(3):
        np.testing.assert_array_equal(results[i], expected[0])
        np.testing.assert_array_equal(results[10 + i], expected[1])
    assert "llvmpipe" in rigforge.opengl_description() or rigforge.opengl_description()
