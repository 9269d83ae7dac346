"""sombra.compare, methods and bench return what the CLI's compare, methods and bench write; the
referee's masks are those compare judges by."""

import csv
import json

import numpy
import pytest

import sombra
from helpers import read_json, reference_of_difference

WIDTH, HEIGHT = 64, 48
METHODS = ["cssv", "cube", "rt-cpu"]
LIGHTS = [(2.5, 9.0, 1.5, 1.0), (-0.3, 1.0, 0.2, 0.0)]
LIGHT_FLAGS = ["--light", "2.5,9,1.5,1", "--light", "-0.3,1,0.2,0"]


def without_times(report):
    """The report without what is measured rather than computed: every "time_ms"."""
    if isinstance(report, dict):
        return {key: without_times(value) for key, value in report.items() if key != "time_ms"}
    if isinstance(report, list):
        return [without_times(value) for value in report]
    return report


@pytest.fixture(scope="module")
def scene():
    return sombra.load_scene("default")


@pytest.fixture(scope="module")
def compared(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("compare")
    cli("compare", "default", "--methods", ",".join(METHODS), "--size", f"{WIDTH}x{HEIGHT}", "--out", out,
        *LIGHT_FLAGS)
    return out


def test_compare_is_compare_json(scene, renderer, compared):
    report = sombra.compare(scene, METHODS, size=(WIDTH, HEIGHT), lights=LIGHTS, renderer=renderer)
    expected = read_json(compared / "compare.json")
    assert list(report["methods"]) == METHODS
    assert report["methods"]["cube"]["differing"] > 0, "the shadow map is scored, not exact"
    assert without_times(report) == without_times(expected)
    for method in METHODS:
        assert set(report["methods"][method]["time_ms"]) == set(expected["methods"][method]["time_ms"])


@pytest.mark.parametrize("method", ["cssv", "cube"])
def test_the_referee_judges_as_compare(method, scene, renderer, compared):
    """The referee's masks of a method's own samples are the reference of compare's difference
    image, its compared pixels and differing counts compare.json's."""
    result = sombra.render(scene, method, size=(WIDTH, HEIGHT), lights=LIGHTS, renderer=renderer)
    masks, counted = sombra.reference(scene, gbuffer=result, return_compared=True)
    assert len(masks) == len(counted) == 2
    # A Result's camera and lights are the defaults.
    same_view = sombra.reference(scene, lights=LIGHTS, camera=result.camera, gbuffer=result.gbuffer) \
        if method == "cssv" else masks
    report = read_json(compared / "compare.json")["methods"][method]["per_light"]
    for light, (mask, count) in enumerate(zip(masks, counted)):
        assert mask.dtype == numpy.uint8 and mask.shape == (HEIGHT, WIDTH)
        assert numpy.array_equal(mask, same_view[light])
        assert numpy.array_equal(mask, reference_of_difference(compared / method / f"difference_{light}.png"))
        assert numpy.count_nonzero(count) == report[light]["compared_pixels"]
        differing = numpy.count_nonzero((result.masks[light] != mask) & (count == 1))
        assert differing == report[light]["differing"]
        assert result.redecided_pixels[light] == report[light]["redecided_pixels"]
    assert report[0]["differing"] > 0 if method == "cube" else report[0]["differing"] == 0


def test_the_referee_decides_the_gbuffers_triangles(scene, renderer):
    """Of a G-buffer of one's own: its background pixels are lit and not compared, the others
    keep the bits of the same triangles."""
    result = sombra.render(scene, "cssv", size=(WIDTH, HEIGHT), renderer=renderer)
    masks, counted = sombra.reference(scene, gbuffer=result, return_compared=True)
    triangles = result.gbuffer.triangles.copy()
    triangles[:, : WIDTH // 2] = sombra.GBuffer.NO_HIT
    mine = sombra.GBuffer(triangles)
    assert numpy.array_equal(mine.triangles, triangles) and not mine.positions.any()
    cut, cut_counted = sombra.reference(scene, camera=result.camera, gbuffer=mine, return_compared=True)
    left = numpy.s_[:, : WIDTH // 2]
    assert numpy.count_nonzero(masks[0][left] == 0) > 0, "the cut removes shadow"
    assert numpy.all(cut[0][left] == 1) and numpy.all(cut_counted[0][left] == 0)
    assert numpy.array_equal(cut[0][:, WIDTH // 2:], masks[0][:, WIDTH // 2:])
    assert numpy.array_equal(cut_counted[0][:, WIDTH // 2:], counted[0][:, WIDTH // 2:])


def test_the_referee_of_the_exact_gbuffer(scene, compared):
    masks = sombra.reference(scene, size=(WIDTH, HEIGHT), lights=LIGHTS)
    for light, mask in enumerate(masks):
        assert numpy.array_equal(mask, reference_of_difference(compared / "rt-cpu" / f"difference_{light}.png"))


def test_methods_is_methods_json(renderer, cli):
    expected = json.loads(cli("methods", "--json").stdout)
    listed = sombra.methods(renderer)
    assert listed == expected["methods"]
    assert [m["method"] for m in listed][:2] == ["rt-cpu", "rt"]
    assert renderer.device_name == expected["device"]


def read_csv(path):
    with open(path, newline="") as file:
        return list(csv.DictReader(file))


# What differs between two runs of the same benchmark: the times, when it ran, and the commit
# where the module and the CLI were linked at different ones (a build of one target alone).
MEASURED = {"value", "date", "commit"}


def test_bench_rows_are_the_csvs(renderer, cli, tmp_path):
    flags = ["--methods", "cssv,rt-cpu", "--frames", "2", "--size", "32x24", "--warmup", "1"]
    cli("bench", "default", *flags, "--csv", tmp_path / "bench.csv")
    expected = read_csv(tmp_path / "bench.csv")
    rows = sombra.bench("default", methods=["cssv", "rt-cpu"], frames=2, size=(32, 24), warmup=1, as_frame=False,
                        renderer=renderer)
    assert len(rows) == len(expected) > 0
    assert list(rows[0]) == list(expected[0])
    for row, line in zip(rows, expected):
        assert {k: str(v) if v is not None else "" for k, v in row.items() if k not in MEASURED} == \
               {k: v for k, v in line.items() if k not in MEASURED}
        assert row["value"] >= 0.0 and isinstance(row["frame"], int)
    times = [row for row in rows if row["quantity"] == "shadow"]
    assert {(row["method"], row["frame"]) for row in times} == {(m, f) for m in ("cssv", "rt-cpu") for f in (0, 1)}
    assert all(isinstance(row["differing_pixels"], int) for row in rows)


def test_bench_gives_a_data_frame(renderer):
    import pandas
    frame = sombra.bench("default", methods="rt-cpu", frames=1, size=[(16, 12), (24, 18)], renderer=renderer)
    assert isinstance(frame, pandas.DataFrame)
    assert sorted(frame["width"].unique()) == [16, 24]
    assert set(frame[frame["quantity"] == "shadow"]["method"]) == {"rt-cpu"}
    rows = sombra.bench("default", methods="rt-cpu", frames=1, size=(16, 12), as_frame=False, renderer=renderer)
    assert list(frame.columns) == list(rows[0])


def test_bench_finds_the_built_in_suites(renderer):
    with pytest.raises(ValueError, match="none of 'none' is a method or label of suite triangles"):
        sombra.bench(suite="triangles", methods="none", renderer=renderer)
