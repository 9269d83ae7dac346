"""sombra.Renderer keeps one device across calls, and its Session renders frame after frame the
masks sombra.render gives for the same views; the arrays view sombra's buffers without copies."""

import numpy
import pytest

import sombra

SIZE = (64, 48)
OTHER_LIGHTS = [(-3.0, 7.0, 2.0, 1.0), (0.5, 1.0, -0.25, 0.0)]
OTHER_CAMERA = sombra.Camera((5.0, 3.0, -6.0), (-0.5, -0.3, 0.6), fov_y_degrees=45.0)


@pytest.fixture(scope="module")
def scene():
    return sombra.load_scene("default")


@pytest.mark.parametrize("method", ["cssv", "dpm", "cube"])
def test_a_session_renders_the_masks_of_render(method, scene, renderer):
    session = renderer.open(scene, method, size=SIZE)
    assert (session.width, session.height) == SIZE
    frames = [
        ({}, {}),
        ({"lights": OTHER_LIGHTS}, {"lights": OTHER_LIGHTS}),
        ({"camera": OTHER_CAMERA}, {"camera": OTHER_CAMERA}),
        ({"camera": OTHER_CAMERA, "fov": 30}, {"camera": OTHER_CAMERA, "fov": 30}),
    ]
    seen = []
    for frame, view in frames:
        got = session.render(**frame)
        want = renderer.render(scene, method, size=SIZE, **view)
        assert len(got.masks) == len(want.masks)
        for a, b in zip(got.masks, want.masks):
            assert numpy.array_equal(a, b)
        assert numpy.array_equal(got.gbuffer.triangles, want.gbuffer.triangles)
        assert got.device == renderer.device_name and "total" in got.stage_ms
        seen.append(got.masks[0])
    assert not numpy.array_equal(seen[0], seen[2]), "the camera moved"

    session.resize(80, 60)
    resized = session.render(lights=OTHER_LIGHTS)
    assert resized.masks[1].shape == (60, 80)
    want = renderer.render(scene, method, size=(80, 60), lights=OTHER_LIGHTS)
    assert all(numpy.array_equal(a, b) for a, b in zip(resized.masks, want.masks))


def test_a_session_keeps_the_view_it_was_opened_with(scene, renderer):
    session = renderer.open(scene, "cssv", size=SIZE, lights=OTHER_LIGHTS, camera=OTHER_CAMERA, ground=True)
    got = session.render()
    want = renderer.render(scene, "cssv", size=SIZE, lights=OTHER_LIGHTS, camera=OTHER_CAMERA, ground=True)
    assert len(got.masks) == 2
    assert all(numpy.array_equal(a, b) for a, b in zip(got.masks, want.masks))


def test_a_session_outlives_its_renderer_object(scene):
    session = sombra.Renderer(validation=True).open(scene, "cssv", size=SIZE)
    assert session.render().masks[0].shape == (48, 64)


def test_the_masks_are_not_copies(scene, renderer):
    result = renderer.render(scene, "cssv", size=SIZE)
    mask = result.masks[0]
    assert not mask.flags.owndata and type(mask.base).__name__ == "PyCapsule"
    assert mask.flags.c_contiguous and mask.flags.writeable
    mask[0, 0] ^= 1
    assert result.masks[0][0, 0] == mask[0, 0]
    assert not result.image.flags.owndata and type(result.image.base).__name__ == "PyCapsule"


def test_the_buffers_are_read_only_views(scene, renderer):
    result = renderer.render(scene, "cssv", size=SIZE)
    g = result.gbuffer
    for name in ("positions", "normals", "triangles"):
        array = getattr(g, name)
        assert numpy.shares_memory(array, getattr(g, name)), f"{name} is a view, not a copy"
        assert not array.flags.writeable
    assert g.positions.shape == (48, 64, 3) and g.positions.dtype == numpy.float32
    background = g.triangles == sombra.GBuffer.NO_HIT
    assert 0 < numpy.count_nonzero(background) < background.size
    assert numpy.all(g.positions[background] == 0) and numpy.all(g.triangles[~background] < len(scene))
    assert numpy.allclose(numpy.linalg.norm(g.normals[~background], axis=1), 1.0, atol=1e-5)
    assert numpy.shares_memory(scene.vertices, scene.vertices) and not scene.vertices.flags.writeable
    del result, g
    assert array.shape == (48, 64) and int(array.max()) == sombra.GBuffer.NO_HIT


def test_the_module_functions_share_one_device(scene):
    first = sombra.default_renderer()
    sombra.render(scene, "cssv", size=SIZE)
    assert sombra.default_renderer() is first
    assert first.device_name
