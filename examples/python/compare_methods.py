#!/usr/bin/env python3
"""Three shadow methods on one view: each one's mask, and where it differs from the exact referee
on that method's own samples (red: missing shadow, green: extra shadow), with compare's counts.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/compare_methods.py [SCENE]
        [--methods cssv,ptsv,cube] [--size 320x240] [--out methods.png]

SCENE is a mesh file or a procedural spec (default: "default"). It draws with matplotlib's Agg
backend into the PNG file, so it runs without a display.
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy  # noqa: E402

import sombra  # noqa: E402


def facing_light(gbuffer, light):
    """The samples whose visible side faces the light: only those can be lit, by any method."""
    x, y, z, w = light
    towards = numpy.array([x, y, z], numpy.float32) - w * gbuffer.positions
    facing = numpy.einsum("hwc,hwc->hw", gbuffer.normals, towards) > 0
    return facing & (gbuffer.triangles != sombra.GBuffer.NO_HIT)


def difference_image(mask, reference, compared):
    """Grey where the mask agrees with the reference (light: lit, dark: shadow), red where the
    method misses the shadow, green where it adds shadow; white off the compared samples."""
    image = numpy.full(mask.shape + (3,), 255, numpy.uint8)
    agree = compared & (mask == reference)
    image[agree] = numpy.where(reference[agree, None] == 1, 192, 64)
    image[compared & (mask == 1) & (reference == 0)] = (230, 30, 30)
    image[compared & (mask == 0) & (reference == 1)] = (30, 180, 30)
    return image


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", default="default")
    parser.add_argument("--methods", default="cssv,ptsv,cube")
    parser.add_argument("--size", default="320x240")
    parser.add_argument("--out", default="methods.png")
    args = parser.parse_args()
    methods = args.methods.split(",")
    width, height = (int(v) for v in args.size.split("x"))

    scene = sombra.load_scene(args.scene)
    counts = sombra.compare(scene, methods, size=(width, height))["methods"]
    figure, axes = plt.subplots(2, len(methods), figsize=(4 * len(methods), 6.4), squeeze=False)
    for column, method in enumerate(methods):
        result = sombra.render(scene, method, size=(width, height))
        reference = sombra.reference(scene, gbuffer=result)[0]
        compared = facing_light(result.gbuffer, scene.light)
        mask = result.masks[0]
        c = counts[method]
        axes[0, column].imshow(mask, cmap="gray", vmin=0, vmax=1, interpolation="nearest")
        axes[0, column].set_title(f"{method} ({'precise' if c['precise'] else 'approximate'})")
        axes[1, column].imshow(difference_image(mask, reference, compared), interpolation="nearest")
        axes[1, column].set_title(f"{c['differing']} differ, {c['differing_elsewhere']} off boundaries")
        for axis in axes[:, column]:
            axis.set_axis_off()
        print(f"{method}: {c['differing']} of {c['compared_pixels']} compared pixels differ from the referee, "
              f"{c['differing_elsewhere']} away from shadow boundaries; lit coverage {c['lit_coverage']:.4f}, "
              f"dark coverage {c['dark_coverage']:.4f}")
    figure.suptitle(f"{scene.name}, {width}x{height}: masks (white lit) and differences from the referee "
                    "(red missing, green extra shadow)")
    figure.tight_layout()
    figure.savefig(args.out, dpi=100)
    print(f"-> {args.out}")


if __name__ == "__main__":
    main()
