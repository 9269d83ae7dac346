#!/usr/bin/python3
"""Summarizes the work counters of a `sombra bench --work-counters` CSV as Markdown: per scene and
method configuration, each counter's mean per frame over the path, and for the per-sample tree
walks the bound docs/PERFORMANCE.md states with the measured ratio to it:
  dpsv_nodes_per_sample          2 log2(N), N the scene's triangles (a balanced TOP tree's path, each
                                 triangle's edge node and capping node on the way counted: the
                                 issue's and the thesis' O(log N) per sample, Table 8.6)
  mtsv_nodes_per_sample          1 + 2 log2(N / 8): the root's ball and both children's of every inner
                                 node on one root-to-leaf path of the ball tree (8 triangles a leaf)
  mtsv_triangle_tests_per_sample 8: one leaf's triangles
  dpm_triangle_tests_per_sample  dpm_list_length_per_sample of the same run: a sample decides at most
                                 the triangles of its texels' and face's lists (those that test every
                                 triangle, dpm_every_triangle_samples, add N each)
  ofts_triangle_sample_tests_per_sample
                                 ofts_list_length / ofts_samples of the same run: the lists' samples
                                 a triangle walks, per sample (each walk decides at most its list)
Usage: bench/work_counters.py counters.csv > work_counters.md"""
import collections
import csv
import math
import sys

SKIPPED = {"redecided_pixels", "ofts_active_faces", "z_fail_lights", "shadow_map_layers"}


def bound(quantity, triangles, means):
    """means: the configuration's counters, for the bounds that another counter of the run gives."""
    n = max(triangles, 2)
    if quantity == "dpsv_nodes_per_sample":
        return 2.0 * math.log2(n)
    if quantity == "mtsv_nodes_per_sample":
        return 1.0 + 2.0 * max(math.log2(n / 8.0), 0.0)
    if quantity == "mtsv_triangle_tests_per_sample":
        return 8.0
    if quantity == "dpm_triangle_tests_per_sample":
        return means.get("dpm_list_length_per_sample")
    if quantity == "ofts_triangle_sample_tests_per_sample" and means.get("ofts_samples"):
        return means.get("ofts_list_length", 0.0) / means["ofts_samples"]
    return None


def main(path):
    sums = collections.defaultdict(float)
    frames = collections.defaultdict(set)
    triangles = {}
    for row in csv.DictReader(open(path)):
        if row["unit"] != "count" or row["quantity"] in SKIPPED:
            continue
        key = (row["scene"], row["width"] + "x" + row["height"], row["label"], row["quantity"])
        sums[key] += float(row["value"])
        frames[key].add(row["frame"])
        triangles[row["scene"]] = int(row["triangles"])
    print("| scene (triangles N) | size | method | counter | mean per frame | bound | ratio |")
    print("|---|---|---|---|---|---|---|")
    means = collections.defaultdict(dict)
    for key, total in sums.items():
        means[key[:3]][key[3]] = total / len(frames[key])
    for (scene, size, label, quantity), mean in sorted((k, means[k[:3]][k[3]]) for k in sums):
        b = bound(quantity, triangles[scene], means[(scene, size, label)])
        shown = (f"{b:.1f}", f"{mean / b:.2f}") if b else ("", "")
        print(f"| {scene} ({triangles[scene]}) | {size} | {label} | {quantity} | {mean:.6g} | {shown[0]} | {shown[1]} |")


if __name__ == "__main__":
    main(sys.argv[1])
