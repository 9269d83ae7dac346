#!/usr/bin/python3
"""Pixel checks of `sombra view` screenshots against what the headless commands write.

  same SHOT SHADED MASK       the screenshot is the CLI's shaded image, whose mask has shadow
  recorded SHOT SHADED MASK RENDER_JSON
                              a frame recorded on the device (Session::record): the CLI's shaded
                              image but where the method doubted, which the frame shades lit
                              and render had the exact referee decide: at most the render's
                              redecided pixels differ, each in the render's shadow
  silhouette BASE SHOT DUMP RENDER_JSON
                              the pixels the overlay changed have multiplicity colours and lie
                              on the dump's edges projected with the camera of render.json
  volume BASE SHOT SILHOUETTE_SHOT
                              the overlay changed pixels to its colour only, and covers the
                              silhouette edges (each side quad holds its edge)
  difference BASE SHOT COMPARE_DIFFERENCE
                              red and green pixels are those of `sombra compare`'s difference.png
  octree BASE SHOT RENDER_JSON
                              the light's voxel (white) is drawn around the light's projection,
                              its ancestors in greens
  faces BASE SHOT             every changed pixel is its base blended halfway with a face colour,
                              and several faces show
"""
import csv
import json
import math
import sys

import numpy as np
from PIL import Image

MULTIPLICITY_COLOURS = {(255, 255, 0), (255, 150, 0), (255, 0, 255), (0, 255, 255), (0, 120, 255), (160, 0, 255)}
VOLUME_COLOUR = (120, 160, 255)


def rgb(path):
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.int32)


def changed(base, shot):
    if base.shape != shot.shape:
        sys.exit(f"sizes differ: {base.shape} vs {shot.shape}")
    return np.any(base != shot, axis=2)


def colours_at(image, where):
    return {tuple(int(c) for c in image[y, x]) for y, x in zip(*np.nonzero(where))}


def shot_and_render(shot_path, shaded_path, mask_path):
    """The screenshot, the render's shaded image and its shadow (mask 0), of one size, the mask
    holding both shadow and light (else a comparison would say nothing)."""
    shot, shaded = rgb(shot_path), rgb(shaded_path)
    mask = np.asarray(Image.open(mask_path).convert("L"))
    if shot.shape != shaded.shape:
        sys.exit(f"screenshot {shot.shape[1]}x{shot.shape[0]}, render {shaded.shape[1]}x{shaded.shape[0]}")
    shadow = mask == 0
    if not shadow.any() or shadow.all():
        sys.exit("the render's mask has no shadow or nothing lit: the comparison would say nothing")
    return shot, shaded, shadow


def check_same(shot_path, shaded_path, mask_path):
    shot, shaded, shadow = shot_and_render(shot_path, shaded_path, mask_path)
    differing = np.any(shot != shaded, axis=2)
    if differing.any():
        sys.exit(f"{int(differing.sum())} pixels differ from the headless render, "
                 f"{int((differing & shadow).sum())} of its {int(shadow.sum())} shadowed pixels")
    print(f"identical to the headless render, {int(shadow.sum())} shadowed pixels")


def check_recorded(shot_path, shaded_path, mask_path, render_json):
    shot, shaded, shadow = shot_and_render(shot_path, shaded_path, mask_path)
    redecided = sum(light["redecided_pixels"] for light in json.load(open(render_json))["per_light"])
    differing = np.any(shot != shaded, axis=2)
    if int(differing.sum()) > redecided or (differing & ~shadow).any():
        sys.exit(f"{int(differing.sum())} pixels differ from the headless render ({int((differing & ~shadow).sum())} "
                 f"of them lit there), more than its {redecided} redecided pixels or not where it decided shadow")
    print(f"the headless render but {int(differing.sum())} of its {redecided} redecided pixels, "
          f"{int(shadow.sum())} shadowed pixels")


class Projection:
    """The PinholeRays convention (core/src/reference/pinhole_rays.cpp)."""

    def __init__(self, camera, width, height):
        self.origin = np.array(camera["position"], dtype=np.float64)
        f = np.array(camera["direction"], dtype=np.float64)
        self.forward = f / np.linalg.norm(f)
        r = np.cross(self.forward, np.array(camera["up"], dtype=np.float64))
        self.right = r / np.linalg.norm(r)
        self.up = np.cross(self.right, self.forward)
        self.half_height = math.tan(math.radians(camera["fov_y_degrees"]) * 0.5)
        self.half_width = self.half_height * width / height
        self.scale = 2 * self.half_height / height

    def depth(self, p):
        return float(np.dot(p - self.origin, self.forward))

    def project(self, p):
        d = p - self.origin
        z = np.dot(d, self.forward)
        return np.array([(np.dot(d, self.right) / z + self.half_width) / self.scale,
                         (self.half_height - np.dot(d, self.up) / z) / self.scale])


def distance_to_segment(points, a, b):
    ab = b - a
    t = np.clip(((points - a) @ ab) / max(float(ab @ ab), 1e-12), 0.0, 1.0)
    return np.linalg.norm(points - (a + t[:, None] * ab), axis=1)


def check_silhouette(base_path, shot_path, dump_path, render_json_path):
    base, shot = rgb(base_path), rgb(shot_path)
    drawn = changed(base, shot)
    if drawn.sum() < 20:
        sys.exit(f"the overlay changed only {int(drawn.sum())} pixels")
    bad = colours_at(shot, drawn) - MULTIPLICITY_COLOURS
    if bad:
        sys.exit(f"overlay pixels of colours that are no multiplicity's: {sorted(bad)[:5]}")
    report = json.load(open(render_json_path))
    height, width = shot.shape[:2]
    projection = Projection(report["camera"], width, height)
    centres = np.array([(x + 0.5, y + 0.5) for y, x in zip(*np.nonzero(drawn))])
    nearest = np.full(len(centres), np.inf)
    edges = 0
    with open(dump_path) as f:
        for row in csv.DictReader(f):
            a = np.array([float(row["x0"]), float(row["y0"]), float(row["z0"])])
            b = np.array([float(row["x1"]), float(row["y1"]), float(row["z1"])])
            if projection.depth(a) <= 1e-3 or projection.depth(b) <= 1e-3:
                continue  # every dump edge of the default view lies in front of the camera
            edges += 1
            nearest = np.minimum(nearest, distance_to_segment(centres, projection.project(a), projection.project(b)))
    # A pixel the line passes through has its centre within half a diagonal of it.
    off = nearest > math.sqrt(0.5) + 1e-3
    if edges == 0 or off.any():
        sys.exit(f"{int(off.sum())} of {len(centres)} overlay pixels lie off the {edges} projected dump edges")
    print(f"{len(centres)} overlay pixels, all on the {edges} projected silhouette edges")


def check_volume(base_path, shot_path, silhouette_shot_path):
    base, shot, silhouette = rgb(base_path), rgb(shot_path), rgb(silhouette_shot_path)
    drawn = changed(base, shot)
    if drawn.sum() < 20:
        sys.exit(f"the overlay changed only {int(drawn.sum())} pixels")
    bad = colours_at(shot, drawn) - {VOLUME_COLOUR}
    if bad:
        sys.exit(f"volume overlay pixels of other colours: {sorted(bad)[:5]}")
    edges = changed(base, silhouette)
    covered = (edges & drawn).sum() / max(int(edges.sum()), 1)
    if covered < 0.95:
        sys.exit(f"the volume sides cover only {covered:.1%} of the silhouette edge pixels")
    print(f"{int(drawn.sum())} volume pixels, covering {covered:.1%} of the silhouette's")


def check_difference(base_path, shot_path, difference_path):
    base, shot, expected = rgb(base_path), rgb(shot_path), rgb(difference_path)
    red = np.array([255, 0, 0])
    green = np.array([0, 255, 0])
    drawn = changed(base, shot)
    for name, colour in (("red", red), ("green", green)):
        want = np.all(expected == colour, axis=2)
        got = drawn & np.all(shot == colour, axis=2)
        if not np.array_equal(want, got):
            sys.exit(f"{name}: {int(got.sum())} overlay pixels, {int(want.sum())} in compare's difference.png, "
                     f"{int((got != want).sum())} disagree")
    if not (np.all(expected == red, axis=2) | np.all(expected == green, axis=2)).any():
        sys.exit("compare's difference.png shows no difference: the check would say nothing")
    if (drawn & ~(np.all(shot == red, axis=2) | np.all(shot == green, axis=2))).any():
        sys.exit("the difference overlay changed pixels that are neither red nor green")
    print(f"{int(drawn.sum())} differing pixels, as compare's difference.png")


OCTREE_LEVEL_COLOURS = {(255, 255, 255)} | {(int(40 * t), int(90 + 140 * t), int(60 * t)) for t in (0, 0.25, 0.5, 0.75)}
FACE_COLOURS = [(255, 60, 60), (120, 0, 0), (60, 255, 60), (0, 120, 0), (60, 60, 255), (0, 0, 120)]


def check_octree(base_path, shot_path, render_json_path):
    base, shot = rgb(base_path), rgb(shot_path)
    drawn = changed(base, shot)
    bad = colours_at(shot, drawn) - OCTREE_LEVEL_COLOURS
    if bad:
        sys.exit(f"octree pixels of colours no level has: {sorted(bad)[:5]}")
    white = drawn & np.all(shot == 255, axis=2)
    green = drawn & ~white
    if not white.any() or not green.any():
        sys.exit(f"{int(white.sum())} voxel pixels, {int(green.sum())} ancestor pixels: both must show")
    report = json.load(open(render_json_path))
    light = np.array(report["light"][:3]) / report["light"][3]
    height, width = shot.shape[:2]
    x, y = Projection(report["camera"], width, height).project(light)
    ys, xs = np.nonzero(white)
    if not (xs.min() <= x <= xs.max() + 1 and ys.min() <= y <= ys.max() + 1):
        sys.exit(f"the light projects to ({x:.1f}, {y:.1f}), outside its voxel's pixels "
                 f"x {xs.min()}..{xs.max()}, y {ys.min()}..{ys.max()}")
    print(f"voxel of {int(white.sum())} pixels around the light at ({x:.1f}, {y:.1f}), {int(green.sum())} ancestor pixels")


def check_faces(base_path, shot_path):
    base, shot = rgb(base_path), rgb(shot_path)
    drawn = changed(base, shot)
    faces = set()
    for y, x in zip(*np.nonzero(drawn)):
        blends = [f for f, colour in enumerate(FACE_COLOURS)
                  if all((int(base[y, x, c]) + colour[c] + 1) // 2 == shot[y, x, c] for c in range(3))]
        if not blends:
            sys.exit(f"pixel ({x}, {y}) {tuple(shot[y, x])} is no face colour's blend with {tuple(base[y, x])}")
        faces.add(blends[0])
    if drawn.mean() < 0.2 or len(faces) < 2:
        sys.exit(f"the overlay tinted {drawn.mean():.1%} of the image with {len(faces)} faces")
    print(f"{int(drawn.sum())} pixels tinted by {len(faces)} faces")


if __name__ == "__main__":
    checks = {"same": check_same, "recorded": check_recorded, "silhouette": check_silhouette, "volume": check_volume,
              "difference": check_difference, "octree": check_octree, "faces": check_faces}
    checks[sys.argv[1]](*sys.argv[2:])
