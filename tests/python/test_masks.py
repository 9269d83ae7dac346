"""sombra.render gives the CLI's masks and shaded images, pixel for pixel: two scenes, a stencil, a
view-sample, a shadow-map method and the CPU reference; the view's and the methods' options."""

import os

import numpy
import pytest

import sombra
from helpers import read_png

WIDTH, HEIGHT = 96, 72

# The shadow map at another size than its default, so that the option visibly reaches the method.
METHODS = [("cssv", {}, []), ("ptsv", {}, []), ("cube", {"sm_size": 256}, ["--sm-size", "256"]), ("rt-cpu", {}, [])]


def scene_specs(scenes_dir):
    # The default scene as it is; the small bunny on a ground plane (--ground).
    return [("default", False), (os.path.join(scenes_dir, "stanford-bunny", "npm-bunny-converted.obj"), True)]


@pytest.fixture(scope="module")
def scenes(scenes_dir):
    return {spec: (sombra.load_scene(spec), ground) for spec, ground in scene_specs(scenes_dir)}


@pytest.mark.parametrize("scene_index", [0, 1])
@pytest.mark.parametrize("method, options, flags", METHODS)
def test_masks_and_image_are_the_clis(scene_index, method, options, flags, scenes, scenes_dir, renderer, cli,
                                      tmp_path):
    spec, ground = scene_specs(scenes_dir)[scene_index]
    scene, _ = scenes[spec]
    result = sombra.render(scene, method, size=(WIDTH, HEIGHT), ground=ground, renderer=renderer, **options)
    cli("render", spec, "--method", method, "--size", f"{WIDTH}x{HEIGHT}", "--out", tmp_path,
        *(["--ground"] if ground else []), *flags)

    assert len(result.masks) == 1
    mask = result.masks[0]
    assert mask.dtype == numpy.uint8 and mask.shape == (HEIGHT, WIDTH)
    assert set(numpy.unique(mask)) == {0, 1}, "a view with both shadow and light"
    assert numpy.array_equal(mask * 255, read_png(tmp_path / "mask.png"))
    assert result.image.shape == (HEIGHT, WIDTH, 3)
    assert numpy.array_equal(result.image, read_png(tmp_path / "shaded.png"))
    assert result.method == method
    assert result.stage_ms["shadow"] > 0.0
    if method == "rt-cpu":
        assert result.device.startswith("CPU: ") and result.memory_bytes == {"rt-cpu": 0}
    else:
        assert result.device == renderer.device_name and result.memory_bytes[method] > 0


def test_a_method_option_changes_the_mask(scenes, scenes_dir, renderer):
    scene, _ = scenes["default"]
    small = sombra.render(scene, "cube", size=(WIDTH, HEIGHT), renderer=renderer, sm_size=256).masks[0]
    default = sombra.render(scene, "cube", size=(WIDTH, HEIGHT), renderer=renderer).masks[0]
    assert numpy.count_nonzero(small != default) > 0


def test_lights_camera_and_fov_are_the_clis(scenes, renderer, cli, tmp_path):
    scene, _ = scenes["default"]
    lights = [(2.5, 9.0, 1.5, 1.0), (-0.3, 1.0, 0.2, 0.0)]
    camera = (6.0, 4.5, 7.0, -0.6, -0.4, -0.7)
    result = sombra.render(scene, "cssv", size=(WIDTH, HEIGHT), lights=lights, camera=camera, fov=40,
                           renderer=renderer, counting="zfail", extrusion="infinite")
    cli("render", "default", "--method", "cssv", "--size", f"{WIDTH}x{HEIGHT}", "--out", tmp_path,
        "--light", "2.5,9,1.5,1", "--light", "-0.3,1,0.2,0", "--camera", "6,4.5,7,-0.6,-0.4,-0.7", "--fov", "40",
        "--counting", "zfail", "--extrusion", "infinite")
    assert len(result.masks) == 2
    for light, mask in enumerate(result.masks):
        assert numpy.array_equal(mask * 255, read_png(tmp_path / f"mask_{light}.png"))
    assert not numpy.array_equal(result.masks[0], result.masks[1])
    assert numpy.array_equal(result.image, read_png(tmp_path / "shaded.png"))


def test_a_camera_object_carries_its_field_of_view(scenes, renderer):
    scene, _ = scenes["default"]
    camera = sombra.Camera((6.0, 4.5, 7.0), (-0.6, -0.4, -0.7), fov_y_degrees=40.0)
    assert camera.up == (0.0, 1.0, 0.0)
    by_object = sombra.render(scene, "rt-cpu", size=(WIDTH, HEIGHT), camera=camera, renderer=renderer)
    by_tuple = sombra.render(scene, "rt-cpu", size=(WIDTH, HEIGHT), camera=(6, 4.5, 7, -0.6, -0.4, -0.7), fov=40,
                             renderer=renderer)
    wider = sombra.render(scene, "rt-cpu", size=(WIDTH, HEIGHT), camera=camera, fov=60, renderer=renderer)
    assert numpy.array_equal(by_object.masks[0], by_tuple.masks[0])
    assert not numpy.array_equal(by_object.image, wider.image)
    assert scene.camera == sombra.load_scene("default").camera


@pytest.mark.parametrize("method, options, flags", [
    ("sm", {"spot_direction": (0.2, -1, 0.1), "spot_fov": 100.5}, ["--spot-direction", "0.2,-1,0.1", "--spot-fov", "100.5"]),
    ("dpsv", {"dpsv_coherent": True, "warmup": 0}, ["--dpsv-coherent", "on", "--warmup", "0"]),
    ("cube", {"depth_bias": 2.5, "cube_culling": "none", "sm_depth_format": "d16"},
     ["--depth-bias", "2.5", "--cube-culling", "none", "--sm-depth-format", "d16"]),
])
def test_option_values_of_every_kind(method, options, flags, scenes, renderer, cli, tmp_path):
    """Booleans are on/off, sequences X,Y,Z, numbers as they read: the CLI's mask for its flags."""
    scene, _ = scenes["default"]
    mask = sombra.render(scene, method, size=(WIDTH, HEIGHT), renderer=renderer, **options).masks[0]
    cli("render", "default", "--method", method, "--size", f"{WIDTH}x{HEIGHT}", "--out", tmp_path, *flags)
    assert numpy.array_equal(mask * 255, read_png(tmp_path / "mask.png"))
