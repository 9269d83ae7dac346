#!/usr/bin/env python3
"""Three shadow methods on one view: each one's mask, and where it differs from the exact referee
on that method's own samples (red: missing shadow, green: extra shadow), with compare's counts.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/compare_methods.py [SCENE]
        [--methods cssv,ptsv,cube] [--size 320x240] [--sm-size 512] [--out methods.png]

SCENE is a mesh file or a procedural spec (default: "default"); --sm-size goes to the shadow-map
methods among them. It draws with matplotlib's Agg backend into the PNG file, so it runs without
a display.
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy  # noqa: E402

import sombra  # noqa: E402


BACKGROUND = (205, 222, 245)


def mask_image(mask, surface):
    """White lit, black shadow on the surface; the background in blue."""
    image = numpy.empty(mask.shape + (3,), numpy.uint8)
    image[...] = BACKGROUND
    image[surface] = (255 * mask[surface, None]).astype(numpy.uint8)
    return image


def difference_image(mask, reference, surface, compared):
    """Grey where the mask agrees with the referee (light: lit, dark: shadow), red where the
    method misses a shadow, green where it adds one, on the pixels the referee compares. The
    others face away from the light: in shadow for every method, they show the method's dark."""
    image = numpy.empty(mask.shape + (3,), numpy.uint8)
    image[...] = BACKGROUND
    image[surface] = numpy.where(mask[surface, None] == 1, 192, 64)
    image[compared & (mask == 1) & (reference == 0)] = (230, 30, 30)
    image[compared & (mask == 0) & (reference == 1)] = (20, 190, 20)
    return image


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", default="default")
    parser.add_argument("--methods", default="cssv,ptsv,cube")
    parser.add_argument("--size", default="320x240")
    parser.add_argument("--sm-size", type=int, default=512)
    parser.add_argument("--out", default="methods.png")
    args = parser.parse_args()
    methods = args.methods.split(",")
    width, height = (int(v) for v in args.size.split("x"))
    takes_sm_size = {m["method"] for m in sombra.methods() if "--sm-size" in m["options"]}

    scene = sombra.load_scene(args.scene)
    counts = sombra.compare(scene, methods, size=(width, height), sm_size=args.sm_size)["methods"]
    figure, axes = plt.subplots(2, len(methods), figsize=(4 * len(methods), 6.4), squeeze=False)
    for column, method in enumerate(methods):
        options = {"sm_size": args.sm_size} if method in takes_sm_size else {}
        result = sombra.render(scene, method, size=(width, height), **options)
        references, compared = sombra.reference(scene, gbuffer=result, return_compared=True)
        reference, compared = references[0], compared[0] == 1
        surface = result.gbuffer.triangles != sombra.GBuffer.NO_HIT
        mask = result.masks[0]
        c = counts[method]
        axes[0, column].imshow(mask_image(mask, surface), interpolation="nearest")
        axes[0, column].set_title(f"{method} ({'precise' if c['precise'] else 'approximate'})" +
                                  (f", {args.sm_size}²" if options else ""))
        axes[1, column].imshow(difference_image(mask, reference, surface, compared), interpolation="nearest")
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
