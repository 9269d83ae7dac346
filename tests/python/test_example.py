"""examples/python/compare_methods.py runs headless and writes its figure."""

import os
import subprocess
import sys

from helpers import environment, read_png


def test_the_example_writes_its_figure(tmp_path):
    script = os.path.join(environment("SOMBRA_SOURCE_DIR"), "examples", "python", "compare_methods.py")
    figure = tmp_path / "methods.png"
    env = dict(os.environ, MPLBACKEND="Agg")
    process = subprocess.run([sys.executable, script, "default", "--size", "48x36", "--out", figure], env=env,
                             capture_output=True, text=True)
    assert process.returncode == 0, process.stderr
    pixels = read_png(figure)
    assert pixels.ndim == 3 and pixels.shape[0] > 200 and pixels.shape[1] > 400
    assert "differ from the referee" in process.stdout
