"""What several of the Python module's tests use: ctest's variables, the CLI's images, JSON and messages."""

import json
import os

import numpy
import pytest
from PIL import Image


def environment(name):
    """A variable ctest sets (tests/CMakeLists.txt)."""
    value = os.environ.get(name)
    if not value:
        pytest.fail(f"{name} is not set: run these tests through ctest (tests/CMakeLists.txt)")
    return value


def read_png(path):
    """The pixels of a PNG file, uint8 (H, W) or (H, W, 3)."""
    with Image.open(path) as image:
        return numpy.asarray(image)


def read_json(path):
    with open(path) as file:
        return json.load(file)


def cli_message(process):
    """What the CLI said went wrong: the first line of its stderr, without "sombra: error: "."""
    first = process.stderr.splitlines()[0]
    prefix = "sombra: error: "
    return first[len(prefix):] if first.startswith(prefix) else first


def reference_of_difference(path):
    """The reference mask a difference.png of `sombra compare` shows: lit where it is light grey
    (both lit) or green (extra shadow), shadow where dark grey or red (missing shadow)."""
    rgb = read_png(path).astype(int)
    grey = (rgb[..., 0] == rgb[..., 1]) & (rgb[..., 1] == rgb[..., 2])
    assert numpy.all(numpy.where(grey, numpy.isin(rgb[..., 0], (64, 192)), rgb[..., 2] == 0))
    return numpy.where(grey, rgb[..., 0] == 192, rgb[..., 1] == 255).astype(numpy.uint8)
