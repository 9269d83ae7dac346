"""A scene from NumPy arrays is the scene of the same geometry in an OBJ file: same vertices,
triangles, default view and masks."""

import numpy
import pytest

import sombra

WIDTH, HEIGHT = 80, 60


def geometry():
    """A ground quad and a tilted floating quad above it, at coordinates no decimal spells exactly."""
    rng = numpy.random.default_rng(31)
    ground = numpy.array([[-2, 0, -2], [2, 0, -2], [2, 0, 2], [-2, 0, 2]], numpy.float32)
    roof = numpy.array([[-0.7, 1.1, -0.6], [0.8, 1.3, -0.5], [0.6, 1.2, 0.7], [-0.5, 1.0, 0.6]], numpy.float32)
    vertices = numpy.concatenate([ground, roof]) + rng.uniform(-0.01, 0.01, (8, 3)).astype(numpy.float32)
    triangles = numpy.array([[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]], numpy.int64)
    return vertices.astype(numpy.float32), triangles


def write_obj(path, vertices, triangles):
    with open(path, "w") as file:
        for v in vertices:
            file.write("v {:.9g} {:.9g} {:.9g}\n".format(*v))
        for t in triangles:
            file.write("f {} {} {}\n".format(*(t + 1)))


@pytest.fixture(scope="module")
def scenes(tmp_path_factory):
    vertices, triangles = geometry()
    path = tmp_path_factory.mktemp("obj") / "quads.obj"
    write_obj(path, vertices, triangles)
    return sombra.scene_from_arrays(vertices, triangles), sombra.load_scene(path)


def test_the_scenes_are_equal(scenes):
    arrays, obj = scenes
    vertices, triangles = geometry()
    assert numpy.array_equal(arrays.vertices, vertices) and numpy.array_equal(obj.vertices, vertices)
    assert numpy.array_equal(arrays.triangles, triangles) and numpy.array_equal(obj.triangles, triangles)
    assert arrays.vertices.dtype == numpy.float32 and arrays.triangles.dtype == numpy.uint32
    assert len(arrays) == 4 and arrays.name == "arrays"
    assert arrays.light == obj.light
    assert arrays.camera == obj.camera
    assert arrays.bounds == obj.bounds


@pytest.mark.parametrize("method", ["cssv", "rt-cpu"])
def test_the_masks_are_equal(method, scenes, renderer):
    arrays, obj = scenes
    from_arrays = sombra.render(arrays, method, size=(WIDTH, HEIGHT), renderer=renderer).masks[0]
    from_obj = sombra.render(obj, method, size=(WIDTH, HEIGHT), renderer=renderer).masks[0]
    assert numpy.count_nonzero(from_arrays == 0) > 100, "the roof casts a shadow on the ground"
    assert numpy.array_equal(from_arrays, from_obj)


@pytest.mark.parametrize("dtype", [numpy.int32, numpy.uint32, numpy.int64, numpy.uint16])
def test_every_integer_type_and_layout_gives_the_same_scene(dtype, scenes):
    vertices, triangles = geometry()
    same = sombra.scene_from_arrays(numpy.asfortranarray(vertices), numpy.asfortranarray(triangles.astype(dtype)))
    assert numpy.array_equal(same.vertices, scenes[0].vertices)
    assert numpy.array_equal(same.triangles, scenes[0].triangles)


def test_the_arrays_are_copied(scenes):
    vertices, triangles = geometry()
    scene = sombra.scene_from_arrays(vertices, triangles)
    vertices[0] = 100
    triangles[0] = 0
    assert numpy.array_equal(scene.vertices, scenes[0].vertices)
    assert numpy.array_equal(scene.triangles, scenes[0].triangles)
    with pytest.raises(ValueError):
        scene.vertices[0, 0] = 1
