"""Bad input raises InputError (a ValueError) and a method the device cannot run UnsupportedError
(a RuntimeError), with the CLI's message where the CLI takes the same input."""

import numpy
import pytest

import sombra
from helpers import cli_message

SIZE = (32, 24)


@pytest.fixture(scope="module")
def scene():
    return sombra.load_scene("default")


def raises_as_the_cli(call, cli, cli_args, error=sombra.InputError, exit_code=2):
    """`call` raises `error` with the message the CLI prints for `cli_args` (exiting `exit_code`)."""
    with pytest.raises(error) as raised:
        call()
    assert type(raised.value) is error
    process = cli(*cli_args, check=False)
    assert process.returncode == exit_code, process.stderr
    assert str(raised.value) == cli_message(process)
    return str(raised.value)


def render_flags(out, *flags):
    """sombra render of the default scene with `flags`, at SIZE unless they give --size."""
    size = [] if "--size" in flags else ["--size", "32x24"]
    return ["render", "default", *size, "--out", out, *flags]


@pytest.mark.parametrize("method, options, flags, says", [
    ("cssv", {"counting": "zfial"}, ["--counting", "zfial"], "zfial not in"),
    ("cssv", {"countin": "zfail"}, ["--countin", "zfail"], "--countin"),
    ("cssv", {"sm_size": 512}, ["--sm-size", "512"], "method cssv does not take --sm-size"),
    ("cube", {"depth_bias": "much"}, ["--depth-bias", "much"], "much"),
    ("dpsv", {"dpsv_coherent": "maybe"}, ["--dpsv-coherent", "maybe"], "maybe"),
])
def test_a_bad_method_option(method, options, flags, says, scene, renderer, cli, tmp_path):
    message = raises_as_the_cli(lambda: sombra.render(scene, method, size=SIZE, renderer=renderer, **options), cli,
                                render_flags(tmp_path, "--method", method, *flags))
    assert says in message


def test_a_bad_shadow_map_size_is_the_methods_error(scene, renderer, cli, tmp_path):
    raises_as_the_cli(lambda: sombra.render(scene, "cube", size=SIZE, renderer=renderer, sm_size=300), cli,
                      render_flags(tmp_path, "--method", "cube", "--sm-size", "300"))


@pytest.mark.parametrize("arguments, flags", [
    ({"method": "nope"}, ["--method", "nope"]),
    ({"size": (0, 24)}, ["--size", "0x24"]),
    ({"size": (32.5, 24)}, ["--size", "32.5x24"]),
    ({"lights": (0, 10, 0, -1)}, ["--light", "0,10,0,-1"]),
    ({"lights": [(1, 2, float("nan"))]}, ["--light", "1,2,nan"]),
    ({"lights": [(1, 2)]}, ["--light", "1,2"]),
    ({"camera": (0, 0, 5, 0, 0, 0)}, ["--camera", "0,0,5,0,0,0"]),
    ({"camera": (0, 0, 5, 0, 1, 0, 0, 2, 0)}, ["--camera", "0,0,5,0,1,0,0,2,0"]),
    ({"fov": 200}, ["--fov", "200"]),
])
def test_a_bad_view(arguments, flags, scene, renderer, cli, tmp_path):
    arguments = {"method": "cssv", "size": SIZE, **arguments}
    method = [] if "--method" in flags else ["--method", "cssv"]
    raises_as_the_cli(lambda: sombra.render(scene, renderer=renderer, **arguments), cli,
                      render_flags(tmp_path, *method, *flags))


def test_a_missing_device_feature(scene, cli, tmp_path):
    raises_as_the_cli(lambda: sombra.render(scene, "rt", size=SIZE, disable_feature="rayQuery"), cli,
                      render_flags(tmp_path, "--method", "rt", "--disable-feature", "rayQuery"),
                      sombra.UnsupportedError, 1)


def test_an_unknown_device_feature(scene, cli, tmp_path):
    raises_as_the_cli(lambda: sombra.render(scene, "rt", size=SIZE, disable_feature="wings"), cli,
                      render_flags(tmp_path, "--method", "rt", "--disable-feature", "wings"))


@pytest.mark.parametrize("spec", ["/nonexistent/scene.obj", "spheres:0x3", "no-such-scene"])
def test_a_bad_scene(spec, cli):
    raises_as_the_cli(lambda: sombra.load_scene(spec), cli, ["info", spec])


def test_a_bad_importer(cli):
    raises_as_the_cli(lambda: sombra.load_scene("default", importer="mine"), cli,
                      ["info", "default", "--importer", "mine"])


def test_a_bad_method_list(scene, renderer, cli, tmp_path):
    raises_as_the_cli(lambda: sombra.compare(scene, ["cssv", "nope"], size=SIZE, renderer=renderer), cli,
                      ["compare", "default", "--methods", "cssv,nope", "--size", "32x24", "--out", tmp_path])


def test_a_bad_bench(cli):
    raises_as_the_cli(lambda: sombra.bench("default", methods=["cssv"], frames=0), cli,
                      ["bench", "default", "--methods", "cssv", "--frames", "0"])
    raises_as_the_cli(lambda: sombra.bench(suite="triangles", fov=30), cli,
                      ["bench", "--suite", "triangles", "--fov", "30"])


VERTICES = numpy.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], numpy.float32)
TRIANGLES = numpy.array([[0, 1, 2]], numpy.int32)


@pytest.mark.parametrize("vertices, triangles, says", [
    (VERTICES[:, :2], TRIANGLES, "vertices: shape (3, 2), expected (N, 3)"),
    (VERTICES.ravel(), TRIANGLES, "vertices: shape (9,), expected (N, 3)"),
    (VERTICES.astype(numpy.float64), TRIANGLES, "vertices: dtype float64, expected float32"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], TRIANGLES, "vertices: dtype int64, expected float32"),
    ("vertices", TRIANGLES, "vertices: dtype <U8, expected float32"),
    (numpy.array([[0, 0, 0], [1, numpy.nan, 0], [0, 1, 0]], numpy.float32), TRIANGLES,
     "arrays: position 1 is not finite (1, nan, 0)"),
    (numpy.array([[0, 0, 0], [1, 0, 0], [0, numpy.inf, 0]], numpy.float32), TRIANGLES,
     "arrays: position 2 is not finite (0, inf, 0)"),
    (VERTICES, TRIANGLES[:, :2], "triangles: shape (1, 2), expected (M, 3)"),
    (VERTICES, TRIANGLES.astype(numpy.float32), "triangles: dtype float32, expected integers"),
    (VERTICES, TRIANGLES.astype(bool), "triangles: dtype bool, expected integers"),
    (VERTICES, numpy.array([[0, 1, 2], [0, 2, 3]]), "triangles: triangle 1 has index 3 out of range with 3 vertices"),
    (VERTICES, numpy.array([[0, -1, 2]]), "triangles: triangle 0 has index -1 out of range with 3 vertices"),
    (VERTICES, numpy.array([[0, 1, 2 ** 32]], numpy.uint64),
     "triangles: triangle 0 has index 4294967296 out of range with 3 vertices"),
    (VERTICES, numpy.zeros((0, 3), numpy.int32), "arrays: no triangles"),
])
def test_bad_arrays(vertices, triangles, says):
    with pytest.raises(ValueError) as raised:
        sombra.scene_from_arrays(vertices, triangles)
    assert type(raised.value) is sombra.InputError
    assert str(raised.value).startswith(says), str(raised.value)


def test_a_bad_gbuffer(scene):
    with pytest.raises(ValueError, match=r"triangles: expected integers of shape \(H, W\)"):
        sombra.GBuffer(numpy.zeros((4, 4, 3), numpy.uint32))
    with pytest.raises(ValueError, match=r"triangles: pixel \(1, 0\) has triangle -2"):
        sombra.GBuffer(numpy.array([[0, -2]]))
    with pytest.raises(ValueError, match=r"positions: expected float32 of shape \(1, 2, 3\)"):
        sombra.GBuffer(numpy.zeros((1, 2), numpy.uint32), positions=numpy.zeros((1, 2, 3)))
    beyond = sombra.GBuffer(numpy.full((24, 32), len(scene), numpy.uint32))
    with pytest.raises(ValueError, match="triangle"):
        sombra.reference(scene, gbuffer=beyond)


def test_no_session_of_a_cpu_method(scene, renderer):
    with pytest.raises(ValueError, match="--method: rt-cpu runs on the CPU, without a session"):
        renderer.open(scene, "rt-cpu", size=SIZE)


def test_a_renderer_keeps_its_device(scene, renderer):
    with pytest.raises(ValueError, match="--device: a Renderer keeps its device"):
        renderer.render(scene, "cssv", size=SIZE, device="llvmpipe")
    with pytest.raises(ValueError, match="--disable-feature: a Renderer keeps its device"):
        sombra.render(scene, "cssv", size=SIZE, renderer=renderer, disable_feature="rayQuery")


def test_a_reference_of_another_size_than_its_gbuffer(scene, renderer):
    result = sombra.render(scene, "cssv", size=SIZE, renderer=renderer)
    with pytest.raises(ValueError, match="--size: 16x12 is not the G-buffer's 32x24"):
        sombra.reference(scene, size=(16, 12), gbuffer=result)


def test_bench_loads_its_own_scenes(scene):
    with pytest.raises(ValueError, match="bench: give a file path or procedural spec"):
        sombra.bench(scene, methods="cssv")
