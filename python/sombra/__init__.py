"""sombra from Python: pixel-precise hard shadows from point lights on arbitrary triangle soups.

Scenes come from mesh files, procedural specs or NumPy arrays; every shadow method of the CLI
renders them into NumPy masks; ``compare``, ``methods`` and ``bench`` return what the CLI's
commands of those names write. The guide is docs/PYTHON.md.

Keyword arguments are the CLI's flags: ``counting="zfail"`` is ``--counting zfail``,
``sm_size=2048`` is ``--sm-size 2048``, ``dpsv_coherent=True`` is ``--dpsv-coherent on``. They
are checked by the CLI's own option definitions, so a bad name or value raises ``InputError`` (a
``ValueError``) with the message the CLI prints; a method the device cannot run raises
``UnsupportedError`` (a ``RuntimeError``) naming the missing feature.
"""

import csv
import io
import os
from numbers import Integral, Real

from . import _sombra
from ._paths import DATA_DIRECTORY as _DATA_DIRECTORY
from ._sombra import Camera, GBuffer, InputError, Result, Scene, UnsupportedError, __version__

__all__ = [
    "Camera", "GBuffer", "InputError", "Renderer", "Result", "Scene", "Session", "UnsupportedError",
    "bench", "compare", "default_renderer", "load_scene", "method_options", "methods", "reference",
    "render", "scene_from_arrays",
]

_sombra.set_data_directory(
    os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), _DATA_DIRECTORY)))


# The CLI's spelling of the arguments.

def _number(value):
    """The shortest text that reads back as the same number (what the CLI parses)."""
    if isinstance(value, Integral) and not isinstance(value, bool):
        return str(int(value))
    return repr(float(value))


def _numbers(values):
    return values if isinstance(values, str) else ",".join(_number(v) for v in values)


def _size(size):
    if isinstance(size, str):
        return size
    if len(size) != 2:
        raise InputError(f"--size: expected (width, height), got {size!r}")
    return "{}x{}".format(*(_number(s) for s in size))


def _light_args(lights):
    """--light per light; one light may be given alone, (x, y, z[, w])."""
    if lights is None:
        return []
    if isinstance(lights, str) or all(isinstance(c, Real) for c in lights):
        lights = [lights]
    args = []
    for light in lights:
        args += ["--light", _numbers(light)]
    return args


def _camera_args(camera, fov):
    args = []
    if isinstance(camera, Camera):
        args += ["--camera", _numbers(camera.position + camera.direction + camera.up)]
        if fov is None:
            fov = camera.fov_y_degrees
    elif camera is not None:
        args += ["--camera", _numbers(camera)]
    if fov is not None:
        args += ["--fov", _number(fov)]
    return args


def _view_args(size, lights, camera, fov, ground, time=None):
    args = [] if size is None else ["--size", _size(size)]
    args += _light_args(lights) + _camera_args(camera, fov)
    if time is not None:
        args += ["--time", _number(time)]
    return args + ["--ground"] if ground else args


def _option_args(options):
    """Method options by the CLI's names: on/off for booleans, X,Y,Z for sequences."""
    args = []
    for name, value in options.items():
        if isinstance(value, bool):
            text = "on" if value else "off"
        elif isinstance(value, (str, Real)):
            text = value if isinstance(value, str) else _number(value)
        else:
            text = _numbers(value)
        args += ["--" + name.replace("_", "-"), text]
    return args


def _method_names(methods):
    if methods is None or isinstance(methods, str):
        return methods
    return ",".join(methods)


def _check_no_device_options(options):
    for name in ("device", "disable_feature"):
        if name in options:
            raise InputError(f"--{name.replace('_', '-')}: a Renderer keeps its device: give {name} to "
                             "sombra.Renderer(...), or to a module function without renderer=")


# Scenes.

def load_scene(path, importer="auto", import_timeout=60):
    """The scene of a mesh file (OBJ, PLY, STL, and every format Assimp reads) or a procedural
    spec ("default", "spheres:4x4", "cube-edge", ...), as the CLI loads it.

    importer: "auto" (sombra's exact readers for OBJ, PLY, STL) or "assimp" (Assimp for all).
    import_timeout: seconds an Assimp import may take (0: no limit, in this process).
    """
    return _sombra.load_scene(os.fspath(path),
                              ["--importer", importer, "--import-timeout", _number(import_timeout)])


def scene_from_arrays(vertices, triangles, name="arrays"):
    """A scene of float32 vertices (N, 3) and integer triangles (M, 3) indexing them, with the
    default light and camera of its bounds (as a file's). Raises InputError naming the problem
    for another shape or dtype, a vertex that is not finite or an index out of range."""
    return _sombra.scene_from_arrays(vertices, triangles, name)


# Rendering.

class Session:
    """One GPU method set up for one scene and size, rendering frame after frame: cameras and
    lights change per frame without rebuilding anything that depends on the scene alone."""

    def __init__(self, renderer, scene, method, args):
        self._session = _sombra.Session(renderer._device, scene, method, args)

    @property
    def width(self):
        return self._session.width

    @property
    def height(self):
        return self._session.height

    def resize(self, width, height):
        """The next frame renders at width x height; the scene's resources are kept."""
        self._session.resize(width, height)

    def render(self, lights=None, camera=None, fov=None, time=None):
        """One frame: a Result. Lights and camera left out are those the session was opened with;
        time: first set_time(time)."""
        if time is not None:
            self.set_time(time)
        return self._session.render(_light_args(lights) + _camera_args(camera, fov))

    def update_positions(self, positions):
        """Moves the session's scene for every later frame: positions is a float32 (N, 3) array,
        one finite row per vertex of the scene the session was opened with (Scene.vertices, then
        the ground's 4 with ground=True), over the same triangles. Returns the update's
        milliseconds (also the next Result's stage_ms["update"]). Raises InputError naming the
        dtype, shape, count or the first row that is not finite."""
        return self._session.update_positions(positions)

    def set_time(self, seconds):
        """Moves an animated scene (spheres:NxM:orbit, hairball:N:wave, a file with node animation)
        to its pose at `seconds`, as render(time=) and the CLI's --time pose it; the ground of
        ground=True stays. Returns the update's milliseconds; InputError for a scene without
        motion."""
        return self._session.set_time(float(seconds))


class Renderer:
    """A Vulkan device (a GPU, or Mesa's lavapipe on the CPU), created when the first method that
    runs on it needs it and kept across calls, with what depends only on a scene (adjacency,
    octrees, uploaded geometry) kept while the scene stays the same.

    device: a substring of the device's name (default: a GPU if there is one).
    disable_feature: device features to treat as missing (the CLI's --disable-feature).
    validation: the Vulkan validation layer; an error it reports fails the call.
    Use a Renderer and its sessions from one thread at a time (each call holds its lock).
    """

    def __init__(self, device=None, disable_feature=(), validation=False):
        if isinstance(disable_feature, str):
            disable_feature = [disable_feature]
        self._device = _sombra.Device(device or "", list(disable_feature), bool(validation))

    @property
    def device_name(self):
        return self._device.name

    @property
    def driver_name(self):
        return self._device.driver

    @property
    def validation_errors(self):
        return self._device.validation_errors

    def render(self, scene, method="cssv", size=(1280, 720), lights=None, camera=None, fov=None,
               ground=False, time=None, **options):
        """See sombra.render."""
        _check_no_device_options(options)
        return self._device.render(scene, method,
                                   _view_args(size, lights, camera, fov, ground, time) + _option_args(options))

    def open(self, scene, method="cssv", size=(1280, 720), lights=None, camera=None, fov=None,
             ground=False, time=None, **options):
        """A Session of a GPU method on this device; lights and camera are its frames' defaults;
        time: the scene starts at that pose of its motion (Session.set_time)."""
        _check_no_device_options(options)
        return Session(self, scene, method,
                       _view_args(size, lights, camera, fov, ground, time) + _option_args(options))

    def compare(self, scene, methods=None, size=(640, 360), lights=None, camera=None, fov=None,
                ground=False, time=None, **options):
        """See sombra.compare."""
        _check_no_device_options(options)
        names = _method_names(methods)
        return self._device.compare(scene, None if names is None else names.split(","),
                                    _view_args(size, lights, camera, fov, ground, time) + _option_args(options))

    def methods(self):
        """See sombra.methods."""
        return self._device.methods()["methods"]

    def bench(self, scene=None, **arguments):
        """See sombra.bench."""
        return bench(scene, renderer=self, **arguments)


_default = None


def default_renderer():
    """The Renderer of the module functions called without renderer=."""
    global _default
    if _default is None:
        _default = Renderer()
    return _default


def _renderer_for(renderer, options):
    device = options.pop("device", None)
    disabled = options.pop("disable_feature", None)
    if device is None and disabled is None:
        return renderer or default_renderer()
    if renderer is not None:
        _check_no_device_options({"device": device} if device is not None else {"disable_feature": disabled})
    return Renderer(device=device, disable_feature=disabled or ())


def render(scene, method="cssv", size=(1280, 720), lights=None, camera=None, fov=None, ground=False,
           time=None, renderer=None, **options):
    """One view of `scene` by `method` (any of methods(), rt-cpu included): a Result with
    .masks (per light, uint8 (H, W), 1 lit and 0 shadow, row 0 at the top: the CLI's mask.png),
    .image (the shaded uint8 (H, W, 3)), .stage_ms, .memory_bytes, .gbuffer, .device, the view's
    .camera and .lights, and .redecided_pixels (per light, those the referee decided).

    size: (width, height). lights: [(x, y, z, w), ...] (w = 0: directional, towards x, y, z), or
    one light; default the scene's. camera: a Camera, or (x, y, z, vx, vy, vz[, ux, uy, uz]);
    default the scene's. fov: vertical, degrees. ground: a receiver plane under the scene.
    time: seconds into an animated scene's motion (the CLI's --time; an error on a still scene).
    options: the method's options by the CLI's names; device= and disable_feature= make a
    Renderer for this call. renderer: the device to run on (default_renderer()).
    """
    renderer = _renderer_for(renderer, options)
    return renderer.render(scene, method, size, lights, camera, fov, ground, time, **options)


def reference(scene, size=None, lights=None, camera=None, fov=None, ground=False, gbuffer=None,
              return_compared=False):
    """The exact referee's masks (per light, uint8 (H, W), 1 lit and 0 shadow; docs/EXACTNESS.md),
    on the CPU: of the samples of `gbuffer` when given, else of the exact G-buffer traced from the
    camera at `size` (default 1280 x 720). A pixel's sample is where the camera's ray through it
    meets the plane of the G-buffer's triangle there, so `gbuffer` (a Result, or a GBuffer) must be
    of this scene with the same ground, seen by the same camera: a Result's own camera and lights
    are the defaults. With return_compared=True, also the pixels comparisons count (1 where the
    camera and the light are strictly on the same side of the sample's plane): (masks, compared).
    """
    if isinstance(gbuffer, Result):
        if camera is None and fov is None:
            camera = gbuffer.camera
        if lights is None:
            lights = gbuffer.lights
        gbuffer = gbuffer.gbuffer
    if size is None:
        size = (1280, 720) if gbuffer is None else (gbuffer.width, gbuffer.height)
    masks, compared = _sombra.reference(scene, _view_args(size, lights, camera, fov, ground), gbuffer)
    return (masks, compared) if return_compared else masks


def compare(scene, methods=None, size=(640, 360), lights=None, camera=None, fov=None, ground=False,
            time=None, renderer=None, **options):
    """Each method's masks against the exact reference of its own G-buffer: a dict with the
    structure of the CLI's compare.json (per method the differing pixels, those at a shadow
    boundary and elsewhere, the coverage scores, per light). methods: names (default: all)."""
    renderer = _renderer_for(renderer, options)
    return renderer.compare(scene, methods, size, lights, camera, fov, ground, time, **options)


def methods(renderer=None):
    """Every method with its traits and whether the device runs it: the "methods" list of
    `sombra methods --json`."""
    return (renderer or default_renderer()).methods()


_INTEGER_COLUMNS = {"configuration", "triangles", "width", "height", "frames", "repeat", "warmup", "frame",
                    "memory_bytes", "differing_pixels"}
_NUMBER_COLUMNS = {"value"}


def _typed(row):
    typed = {}
    for column, text in row.items():
        if column in _INTEGER_COLUMNS:
            typed[column] = int(text) if text else None
        elif column in _NUMBER_COLUMNS:
            typed[column] = float(text)
        else:
            typed[column] = text
    return typed


def bench(scene=None, methods=None, size=None, frames=None, repeat=None, orbit=False, flythrough=None,
          lights=None, fov=None, ground=False, exactness=True, suite=None, scenes=None, shard=None,
          importer="auto", import_timeout=60, as_frame=None, renderer=None, **options):
    """Times methods along camera paths, as `sombra bench`: the tidy rows of its CSV (one per
    configuration, frame and quantity), a list of dicts, or a pandas DataFrame where pandas is
    installed (as_frame=None; True or False to choose).

    scene: a file path or procedural spec (bench loads each scene itself), or suite= a built-in
    suite ("quick", "thesis", ...) or a suite file, narrowed by scenes= labels and methods=.
    size: (width, height) or a list of them (default 1280 x 720); frames (30) along an orbit
    (default) or a flythrough= keyframe file, each rendered repeat (1) times after the warmup=
    (2) frames; exactness=False skips counting the pixels that differ from the reference;
    shard: "i/N". Arguments left out keep the CLI's defaults (or the suite's).
    """
    renderer = _renderer_for(renderer, options)
    args = ["--importer", importer, "--import-timeout", _number(import_timeout)]
    if suite is not None:
        args += ["--suite", os.fspath(suite)]
    for label in scenes or []:
        args += ["--scenes", label]
    if methods is not None:
        args += ["--methods", _method_names(methods)]
    if size is not None:
        sizes = [size] if isinstance(size, str) or isinstance(size[0], Integral) else size
        args += ["--size", ",".join(_size(s) for s in sizes)]
    if frames is not None:
        args += ["--frames", _number(frames)]
    if repeat is not None:
        args += ["--repeat", _number(repeat)]
    if orbit:
        args.append("--orbit")
    if flythrough is not None:
        args += ["--flythrough", os.fspath(flythrough)]
    args += _light_args(lights) + _camera_args(None, fov)
    if ground:
        args.append("--ground")
    if not exactness:
        args.append("--no-exactness")
    if shard is not None:
        args += ["--shard", shard if isinstance(shard, str) else "{}/{}".format(*shard)]
    args += _option_args(options)
    if scene is not None:
        if isinstance(scene, Scene):
            raise InputError("bench: give a file path or procedural spec; bench loads every scene itself")
        args += ["--", os.fspath(scene)]
    text, _ = renderer._device.bench(args)
    reader = csv.DictReader(io.StringIO(text))
    rows = [_typed(row) for row in reader]
    if as_frame is None or as_frame:
        try:
            import pandas
        except ImportError:
            if as_frame:
                raise
        else:
            return pandas.DataFrame(rows, columns=reader.fieldnames)
    return rows


def method_options():
    """Every method option: its keyword name, CLI flag, allowed values ([] for a free value),
    default and help."""
    return [dict(name=s["flag"][2:].replace("-", "_"), **s) for s in _sombra.option_schemas()]
