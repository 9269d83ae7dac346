"""A session's scene moves: update_positions gives the masks of a fresh session on the moved
scene, set_time and time= pose an animated scene (procedural or a glTF's node animation) as the
CLI's --time does, and bad positions raise naming the problem."""

import numpy
import pytest

import sombra
from animated_gltf import gltf_text, posed_by_hand

SIZE = (64, 48)
ORBIT = "spheres:3x2:segments=8:orbit"


@pytest.fixture(scope="module")
def orbit():
    return sombra.load_scene(ORBIT)


@pytest.fixture(scope="module")
def box(tmp_path_factory):
    path = tmp_path_factory.mktemp("gltf") / "box.gltf"
    path.write_text(gltf_text())
    return sombra.load_scene(path)


def moved(scene):
    """The scene's vertices sheared in x by height and lifted: every triangle moves."""
    v = numpy.array(scene.vertices)
    v[:, 0] += numpy.float32(0.25) * v[:, 1]
    v[:, 1] += numpy.float32(0.5)
    return v


def assert_same_masks(got, want):
    assert len(got.masks) == len(want.masks)
    for a, b in zip(got.masks, want.masks):
        assert numpy.array_equal(a, b)


@pytest.mark.parametrize("method", ["cssv", "dpsv", "ptsv"])
def test_update_positions_gives_a_fresh_sessions_masks(method, orbit, renderer):
    session = renderer.open(orbit, method, size=SIZE)
    still = session.render()
    positions = moved(orbit)
    ms = session.update_positions(positions)
    assert ms >= 0
    got = session.render()
    assert "update" in got.stage_ms
    fresh_scene = sombra.scene_from_arrays(positions, orbit.triangles, name="moved")
    fresh = renderer.open(fresh_scene, method, size=SIZE, lights=[orbit.light], camera=orbit.camera).render()
    assert_same_masks(got, fresh)
    assert not numpy.array_equal(got.masks[0], still.masks[0]), "the scene moved"
    # Back to the file's positions: the still session's masks.
    session.update_positions(numpy.array(orbit.vertices))
    assert_same_masks(session.render(), still)


def test_set_time_poses_as_the_cli_does(orbit, renderer):
    session = renderer.open(orbit, "cssv", size=SIZE)
    for t in (1.3, 0.0, -0.7):
        session.set_time(t)
        assert_same_masks(session.render(), renderer.render(orbit, "cssv", size=SIZE, time=t))
        assert_same_masks(renderer.open(orbit, "cssv", size=SIZE, time=t).render(),
                          renderer.render(orbit, "cssv", size=SIZE, time=t))
    assert_same_masks(session.render(time=1.3), renderer.render(orbit, "cssv", size=SIZE, time=1.3))


def test_a_gltf_node_animation_poses_the_box(box, renderer):
    # Up to 1 s the box is its corners plus (1, 2 t, 0) exactly: the hand-posed scene's masks.
    hand = sombra.scene_from_arrays(numpy.array(posed_by_hand(0.5), dtype=numpy.float32), box.triangles)
    want = renderer.render(hand, "cssv", size=SIZE, lights=[box.light], camera=box.camera)
    assert_same_masks(renderer.render(box, "cssv", size=SIZE, time=0.5), want)
    session = renderer.open(box, "ptsv", size=SIZE)
    still = session.render()
    session.set_time(0.5)
    assert_same_masks(session.render(), renderer.render(hand, "ptsv", size=SIZE, lights=[box.light],
                                                        camera=box.camera))
    session.set_time(2.0)
    turned = session.render()
    assert not numpy.array_equal(turned.masks[0], still.masks[0])
    # A precise method at a moved time is the exact referee's on its own samples.
    result = renderer.compare(box, ["cssv", "ptsv"], size=SIZE, time=2.0)
    for method in ("cssv", "ptsv"):
        assert result["methods"][method]["differing_elsewhere"] == 0, result["methods"][method]


def test_bad_positions_raise(orbit, renderer):
    session = renderer.open(orbit, "cssv", size=SIZE)
    v = numpy.array(orbit.vertices)
    n = len(v)
    with pytest.raises(sombra.InputError, match=r"^positions: dtype float64, expected float32"):
        session.update_positions(v.astype(numpy.float64))
    with pytest.raises(sombra.InputError, match=r"^positions: shape \(%d, 2\), expected \(N, 3\)" % n):
        session.update_positions(v[:, :2])
    with pytest.raises(sombra.InputError, match=r"^positions: %d rows, expected the session's %d vertices" % (n - 1, n)):
        session.update_positions(v[1:])
    bad = v.copy()
    bad[3, 1] = numpy.nan
    with pytest.raises(sombra.InputError, match=r"^positions: row 3 is not finite \(.*, nan, .*\)"):
        session.update_positions(bad)
    still = renderer.open(sombra.load_scene("default"), "cssv", size=SIZE)
    with pytest.raises(sombra.InputError, match=r"^--time: scene default has no motion"):
        still.set_time(1.0)
    with pytest.raises(sombra.InputError, match=r"^--time: scene default has no motion"):
        renderer.render(sombra.load_scene("default"), "cssv", size=SIZE, time=1.0)
    # A refused update leaves the session as it was.
    assert_same_masks(session.render(), renderer.render(orbit, "cssv", size=SIZE))
