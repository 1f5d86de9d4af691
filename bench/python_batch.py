#!/usr/bin/env python3
"""Throughput of the Python module's batch paths beside numpy, in one run.

  xyz       spectrad.xyz on an (N, 471) array of 1 nm reflectances under D65, and numpy's matrix
            product of the same array with a (471, 3) weight matrix (what any XYZ of sampled
            spectra costs at least: one pass over the values);
  delta_e   spectrad.delta_e (CIEDE2000) on N pairs, and CIEDE2000 written in numpy below as
            colour-science 0.4's delta_E_CIE2000 computes it (whole-array operations: hypot,
            arctan2 in degrees, np.where for the hue branches, x ** 7, four cosines, exp).
            colour-science is not a Debian package, so its algorithm is here, not its code;
  Lab, Luv  spectrad.Lab / spectrad.Luv on (N, 3) XYZ, and numpy's (np.cbrt with np.where for
            the linear segment, as colour-science's XYZ_to_Lab / XYZ_to_Luv).
The numpy versions are checked against spectrad before they are timed (the largest difference
is printed). Best of `--repeat` runs; numpy runs on one thread, spectrad on 1 and all cores.
Every path of the vectorised kernels can be timed by setting SPECTRAD_SIMD (portable, avx2,
avx512) for the whole run: `--simd` runs this script once per path in subprocesses.

usage: PYTHONPATH=build python3 bench/python_batch.py [--n N] [--repeat R] [--simd] [--json]
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np

import spectrad


def best(fn, repeat):
    t = []
    for _ in range(repeat):
        s = time.perf_counter()
        fn()
        t.append(time.perf_counter() - s)
    return min(t)


# ---- numpy references (Sharma, Wu & Dalal 2005 eqs. 2-22; CIE 15:2004 eqs. 8.1-8.11) -----------
def np_delta_e_2000(lab1, lab2, kL=1.0, kC=1.0, kH=1.0):
    L1, a1, b1 = lab1[..., 0], lab1[..., 1], lab1[..., 2]
    L2, a2, b2 = lab2[..., 0], lab2[..., 1], lab2[..., 2]
    C1ab, C2ab = np.hypot(a1, b1), np.hypot(a2, b2)
    Cbar7 = ((C1ab + C2ab) / 2) ** 7
    G = 0.5 * (1 - np.sqrt(Cbar7 / (Cbar7 + 25**7)))
    a1p, a2p = (1 + G) * a1, (1 + G) * a2
    C1p, C2p = np.hypot(a1p, b1), np.hypot(a2p, b2)
    h1p = np.where((b1 == 0) & (a1p == 0), 0, np.degrees(np.arctan2(b1, a1p)) % 360)
    h2p = np.where((b2 == 0) & (a2p == 0), 0, np.degrees(np.arctan2(b2, a2p)) % 360)
    dLp, dCp = L2 - L1, C2p - C1p
    hd = h2p - h1p
    prod = C1p * C2p
    dhp = np.where(prod == 0, 0, np.where(hd > 180, hd - 360, np.where(hd < -180, hd + 360, hd)))
    dHp = 2 * np.sqrt(prod) * np.sin(np.radians(dhp / 2))
    Lbp, Cbp = (L1 + L2) / 2, (C1p + C2p) / 2
    hs = h1p + h2p
    hbp = np.where(prod == 0, hs, np.where(np.abs(h1p - h2p) <= 180, hs / 2, np.where(hs < 360, (hs + 360) / 2, (hs - 360) / 2)))
    T = (1 - 0.17 * np.cos(np.radians(hbp - 30)) + 0.24 * np.cos(np.radians(2 * hbp))
         + 0.32 * np.cos(np.radians(3 * hbp + 6)) - 0.20 * np.cos(np.radians(4 * hbp - 63)))
    dtheta = 30 * np.exp(-(((hbp - 275) / 25) ** 2))
    Cbp7 = Cbp**7
    RC = 2 * np.sqrt(Cbp7 / (Cbp7 + 25**7))
    L50 = (Lbp - 50) ** 2
    SL = 1 + 0.015 * L50 / np.sqrt(20 + L50)
    SC, SH = 1 + 0.045 * Cbp, 1 + 0.015 * Cbp * T
    RT = -np.sin(np.radians(2 * dtheta)) * RC
    tL, tC, tH = dLp / (kL * SL), dCp / (kC * SC), dHp / (kH * SH)
    return np.sqrt(tL**2 + tC**2 + tH**2 + RT * tC * tH)


def _lab_f(t):
    d = 6 / 29
    return np.where(t > d**3, np.cbrt(t), t / (3 * d * d) + 4 / 29)


def np_lab(xyz, white):
    f = _lab_f(xyz / white)
    return np.stack([116 * f[..., 1] - 16, 500 * (f[..., 0] - f[..., 1]), 200 * (f[..., 1] - f[..., 2])], axis=-1)


def np_luv(xyz, white):
    X, Y, Z = xyz[..., 0], xyz[..., 1], xyz[..., 2]
    L = 116 * _lab_f(Y / white[1]) - 16
    d = X + 15 * Y + 3 * Z
    dw = white[0] + 15 * white[1] + 3 * white[2]
    with np.errstate(divide="ignore", invalid="ignore"):
        u = np.where(d == 0, 0, 13 * L * (4 * X / d - 4 * white[0] / dw))
        v = np.where(d == 0, 0, 13 * L * (9 * Y / d - 9 * white[1] / dw))
    return np.stack([L, u, v], axis=-1)


def run(n, repeat):
    rng = np.random.default_rng(1)
    rows = []

    def row(kernel, side, threads, rate, unit, **extra):
        rows.append(dict(kernel=kernel, side=side, threads=threads, rate=rate, unit=unit, **extra))

    nm = np.arange(360.0, 831.0, 1.0)
    ns = max(n // 10, 1000)
    V = rng.random((ns, nm.size))
    W = rng.random((nm.size, 3))
    row("xyz", "numpy V @ W", 1, ns / best(lambda: V @ W, repeat), "spectra/s")
    for th in (1, 0):
        t = best(lambda: spectrad.xyz(V, nm, illuminant="D65", threads=th), repeat)
        row("xyz", "spectrad", th, ns / t, "spectra/s")

    a = rng.random((n, 3)) * [100, 256, 256] - [0, 128, 128]
    b = a + rng.normal(size=a.shape) * rng.choice([0.01, 1.0, 10.0], size=(n, 1))
    ref = spectrad.delta_e(a, b)
    diff = float(np.max(np.abs(np_delta_e_2000(a, b) - ref)))
    row("delta_e_2000", "numpy", 1, n / best(lambda: np_delta_e_2000(a, b), repeat), "pairs/s", max_abs_diff=diff)
    for th in (1, 0):
        row("delta_e_2000", "spectrad", th, n / best(lambda: spectrad.delta_e(a, b, threads=th), repeat), "pairs/s")

    xyz = rng.random((n, 3)) * [96, 100, 109]
    white = np.array([95.047, 100.0, 108.883])
    for name, npf, sdf in (("Lab", np_lab, spectrad.Lab), ("Luv", np_luv, spectrad.Luv)):
        diff = float(np.max(np.abs(npf(xyz, white) - sdf(xyz, white))))
        row(name, "numpy", 1, n / best(lambda: npf(xyz, white), repeat), "rows/s", max_abs_diff=diff)
        for th in (1, 0):
            row(name, "spectrad", th, n / best(lambda: sdf(xyz, white, threads=th), repeat), "rows/s")
    return rows


def ratios(rows):
    """spectrad's rate over numpy's, per kernel and thread count."""
    out = {}
    for k in dict.fromkeys(r["kernel"] for r in rows):
        base = next(r["rate"] for r in rows if r["kernel"] == k and r["side"] != "spectrad")
        for r in rows:
            if r["kernel"] == k and r["side"] == "spectrad":
                out[f"{k} threads={r['threads'] or 'all'}"] = r["rate"] / base
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=1_000_000, help="pairs and rows (spectra: n / 10)")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--simd", action="store_true", help="once per supported path (SPECTRAD_SIMD)")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    if args.simd:
        out = {}
        for isa in spectrad.simd_paths():
            env = dict(os.environ, SPECTRAD_SIMD=isa)
            cmd = [sys.executable, __file__, "--n", str(args.n), "--repeat", str(args.repeat), "--json"]
            out[isa] = json.loads(subprocess.run(cmd, env=env, check=True, capture_output=True, text=True).stdout)
        if args.json:
            print(json.dumps(out, indent=1))
            return
        for isa, res in out.items():
            print(f"== SPECTRAD_SIMD={isa}")
            for k, v in res["ratio"].items():
                print(f"  {k:28s} {v:6.2f}x numpy")
        return
    rows = run(args.n, args.repeat)
    res = {"machine": {"cores": os.cpu_count(), "numpy": np.__version__, "simd": spectrad.simd_path()},
           "rows": rows, "ratio": ratios(rows)}
    if args.json:
        print(json.dumps(res, indent=1))
        return
    m = res["machine"]
    print(f"machine: {m['cores']} cores; numpy {m['numpy']}; spectrad's path {m['simd']}")
    for r in rows:
        extra = f"   (|numpy - spectrad| <= {r['max_abs_diff']:.1e})" if "max_abs_diff" in r else ""
        who = r["side"] if r["side"] != "spectrad" else f"spectrad threads={r['threads'] or 'all'}"
        print(f"  {r['kernel']:13s} {who:22s} {r['rate']:10.3e} {r['unit']}{extra}")
    for k, v in res["ratio"].items():
        print(f"  {k:28s} {v:6.2f}x numpy")


if __name__ == "__main__":
    main()
