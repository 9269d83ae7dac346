"""The module imports from the installed prefix as a user's script would: cmake --install into a
temporary prefix, PYTHONPATH at its Python directory, a fresh interpreter outside the build."""

import os
import subprocess
import sys

import numpy
import pytest

from helpers import environment, read_png

SCRIPT = r"""
import sys
import numpy
import sombra
print(sombra.__file__)
print(sombra._sombra.__file__)
scene = sombra.load_scene("default")
for method in ("rt-cpu", "cssv"):
    numpy.save(f"{method}.npy", sombra.render(scene, method, size=(32, 24)).masks[0])
try:
    sombra.bench(suite="triangles", methods="none")
except ValueError as error:
    print(error)
"""


@pytest.fixture(scope="module")
def prefix(tmp_path_factory):
    prefix = tmp_path_factory.mktemp("prefix")
    subprocess.run(["cmake", "--install", environment("SOMBRA_BUILD_DIR"), "--prefix", prefix], check=True,
                   capture_output=True)
    return prefix


def test_the_installed_module_runs(prefix, tmp_path):
    site = prefix / environment("SOMBRA_PYTHON_INSTALL_DIR")
    assert (site / "sombra" / "__init__.py").is_file()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    process = subprocess.run([sys.executable, "-c", SCRIPT], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert process.returncode == 0, process.stderr
    package, extension, suites = process.stdout.splitlines()
    assert package == str(site / "sombra" / "__init__.py")
    assert extension.startswith(str(site / "sombra" / "_sombra."))
    # The installed share/sombra, found from the installed package.
    assert "none of 'none' is a method or label of suite triangles" in suites

    for method in ("rt-cpu", "cssv"):
        out = tmp_path / method
        subprocess.run([prefix / "bin" / "sombra", "render", "default", "--method", method, "--size", "32x24",
                        "--out", out], check=True, capture_output=True)
        assert numpy.array_equal(numpy.load(tmp_path / f"{method}.npy") * 255, read_png(out / "mask.png"))


def test_the_default_prefix_is_on_the_interpreters_path():
    # cmake --install without --prefix puts the package under /usr/local, where Debian's
    # interpreter looks (as it does under /usr).
    for prefix in ("/usr/local", "/usr"):
        directory = os.path.join(prefix, environment("SOMBRA_PYTHON_INSTALL_DIR"))
        code = f"import site, sys; sys.exit(0 if {directory!r} in site.getsitepackages() else 1)"
        assert subprocess.run([sys.executable, "-c", code], env={}).returncode == 0, directory
