#!/usr/bin/env python3
"""The cost of a sharded render's merge (issue 29, docs/distributed.md): part size, merge time
and memory against pixels x parts, measured on this machine.

For each image size and shard count: the N shards of the default scene are rendered (`spectrad
render --shard K/N`, the file sizes summed), then `spectrad merge` runs under GNU time (wall
seconds, peak resident memory). Side by side, in the same run, pbrt-v4's way of combining
shards (`imgtool average`: the equal-weight mean of N images), written here in numpy over N
in-memory float32 images of the same pixel count and the channels of a render's EXR (pbrt-v4
cannot be installed here; this is its algorithm, not its program, and reads no files). The
mean of images is a different estimator (the shards' own noise estimates are lost; the merge
pools sums and replicates exactly) and needs no decoding, so it bounds what the merge's
arithmetic could cost, the rest being reading the parts and the report.

Prints one JSON document: {"rows": [{"width", "height", "pixels", "shards", "spp",
"part_bytes", "parts_bytes", "bytes_per_pixel_per_part", "merge_s", "merge_peak_rss_mb",
"numpy_average_s"}]}.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np


def run(cmd, cwd):
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: {r.stderr}")
    return r


def measure(bin_, width, height, shards, spp, folder):
    size = f"{width}x{height}"
    parts = []
    for k in range(shards):
        p = f"part-{k}.exr"
        run([bin_, "render", "--size", size, "--spp", str(spp), "--shard", f"{k}/{shards}", "-o", p, "--quiet",
             "--force"], folder)
        parts.append(p)
    part_bytes = [os.path.getsize(os.path.join(folder, p)) for p in parts]
    t = run(["/usr/bin/time", "-f", "%e %M", bin_, "merge", *parts, "-o", "merged.exr", "--no-png", "--quiet",
             "--force"], folder)
    wall, rss_kb = t.stderr.strip().splitlines()[-1].split()
    # pbrt-v4 imgtool average's algorithm: the mean of N images (spectral and RGB layers, the
    # Delta E and noise maps: 12 float channels per pixel), in memory
    imgs = [np.random.default_rng(k).random((height, width, 12), dtype=np.float32) for k in range(shards)]
    t0 = time.perf_counter()
    acc = np.zeros_like(imgs[0])
    for im in imgs:
        acc += im
    acc /= shards
    numpy_s = time.perf_counter() - t0
    for p in parts:
        os.remove(os.path.join(folder, p))
    n = width * height
    return {"width": width, "height": height, "pixels": n, "shards": shards, "spp": spp,
            "part_bytes": sum(part_bytes) // shards, "parts_bytes": sum(part_bytes),
            "bytes_per_pixel_per_part": sum(part_bytes) / shards / n, "merge_s": float(wall),
            "merge_peak_rss_mb": int(rss_kb) / 1024.0, "numpy_average_s": numpy_s}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", required=True, help="the spectrad command line")
    ap.add_argument("--sizes", default="64x48,128x96,256x192", help="image sizes WxH, comma-separated")
    ap.add_argument("--shards", default="2,8,32", help="shard counts, comma-separated")
    ap.add_argument("--spp", type=int, default=64)
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for s in a.sizes.split(","):
            w, h = (int(v) for v in s.split("x"))
            for n in (int(v) for v in a.shards.split(",")):
                rows.append(measure(a.bin, w, h, n, a.spp, d))
                print(json.dumps(rows[-1]), file=sys.stderr)
    print(json.dumps({"rows": rows}, indent=1))


if __name__ == "__main__":
    main()
