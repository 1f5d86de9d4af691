#!/usr/bin/env python3
"""Throughput of the Python module's batch paths beside a numpy baseline, in one run.

  xyz       spectrad.xyz on an (N, 471) array of 1 nm reflectances under D65, and numpy's matrix
            product of the same array with a (471, 3) weight matrix (what any XYZ of sampled
            spectra costs at least: one pass over the values);
  delta_e   spectrad.delta_e (CIEDE2000) on N pairs, and numpy's CIE76 (a Euclidean norm,
            the cheapest colour difference) as the baseline.
Best of 5 runs each; threads = 1 and all cores. usage: PYTHONPATH=build python3 bench/python_batch.py
"""
import os
import time

import numpy as np

import spectrad


def best(fn, repeat=5):
    t = []
    for _ in range(repeat):
        s = time.perf_counter()
        fn()
        t.append(time.perf_counter() - s)
    return min(t)


def main():
    rng = np.random.default_rng(1)
    nm = np.arange(360.0, 831.0, 1.0)
    n = 100_000
    V = rng.random((n, nm.size))
    W = rng.random((nm.size, 3))
    print(f"machine: {os.cpu_count()} cores; numpy {np.__version__}")
    print(f"xyz, ({n}, {nm.size}) float64 reflectances under D65 [spectra/s]:")
    print(f"  numpy V @ W (baseline)     {n / best(lambda: V @ W):12.3e}")
    print(f"  numpy einsum               {n / best(lambda: np.einsum('nk,kc->nc', V, W)):12.3e}")
    for th in (1, 0):
        t = best(lambda: spectrad.xyz(V, nm, illuminant="D65", threads=th))
        print(f"  spectrad.xyz threads={th or 'all'}    {n / t:12.3e}")
    m = 1_000_000
    a = rng.random((m, 3)) * [100, 200, 200] - [0, 100, 100]
    b = a + rng.normal(size=a.shape)
    print(f"delta_e, {m} pairs [pairs/s]:")
    print(f"  numpy CIE76 norm (baseline) {m / best(lambda: np.linalg.norm(a - b, axis=1)):12.3e}")
    for th in (1, 0):
        t = best(lambda: spectrad.delta_e(a, b, threads=th))
        print(f"  spectrad CIEDE2000 threads={th or 'all'} {m / t:12.3e}")


if __name__ == "__main__":
    main()
