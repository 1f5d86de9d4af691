"""The vectorised kernels' instruction-set paths through the bindings: every path the CPU runs gives
the same bits (each in its own interpreter, capped by SPECTRAD_SIMD), a name that is no path is a
ValueError naming the variable, and the batch results agree with numpy's evaluation of the CIE
formulas computed here."""
import os
import subprocess
import sys

import numpy as np
import pytest

SCRIPT = r"""
import sys, numpy as np, spectrad as sd
rng = np.random.default_rng(32)
a = rng.random((10007, 3)) * [100, 256, 256] - [0, 128, 128]
b = a + rng.normal(size=a.shape) * rng.choice([1e-3, 1.0, 30.0], size=(10007, 1))
X = rng.random((10007, 3)) * [96, 100, 109]
w = np.array([95.047, 100.0, 108.883])
out = np.concatenate([sd.delta_e(a, b), sd.delta_e(a, a[3]), sd.Lab(X, w).ravel(), sd.Luv(X, w).ravel()])
import hashlib
sys.stdout.write(sd.simd_path() + " " + hashlib.sha256(out.tobytes()).hexdigest())
"""


def run_with(path):
    env = dict(os.environ, SPECTRAD_SIMD=path)
    r = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True, text=True)
    return r


def test_every_path_gives_the_same_bits(sd):
    paths = sd.simd_paths()
    assert paths[0] == "portable" and sd.simd_path() in paths
    results = {}
    for p in paths:
        r = run_with(p)
        assert r.returncode == 0, r.stderr
        got_path, digest = r.stdout.split()
        assert got_path == p
        results[p] = digest
    assert len(set(results.values())) == 1, results


def test_a_name_that_is_no_path_is_a_value_error():
    r = run_with("avx1024")
    assert r.returncode != 0
    assert "ValueError" in r.stderr and "SPECTRAD_SIMD" in r.stderr and "portable, avx2 or avx512" in r.stderr


def test_lab_and_luv_batches_against_numpy_and_threads(sd):
    rng = np.random.default_rng(76)
    white = np.array([95.047, 100.0, 108.883])
    X = rng.random((50001, 3)) * white * 1.2
    X[:5] = [[0, 0, 0], [np.nan, 1, 1], [1, np.inf, 1], [-1, -2, 3], white]
    f = lambda t: np.where(t > (6 / 29) ** 3, np.cbrt(t), t / (3 * (6 / 29) ** 2) + 4 / 29)
    with np.errstate(invalid="ignore"):
        fx, fy, fz = (f(X[:, i] / white[i]) for i in range(3))
    lab = np.stack([116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)], axis=-1)  # CIE 15:2004 eqs. 8.1-8.6
    got = sd.Lab(X, white)
    np.testing.assert_allclose(got[5:], lab[5:], rtol=1e-12, atol=1e-12)
    # NaN in X reaches a* only (through f(X/Xn)); Y = inf gives L* = inf, a* = -inf, b* = inf.
    assert np.isnan(got[1, 1]) and not np.isnan(got[1, 0]) and not np.isnan(got[1, 2])
    assert list(got[2]) == [np.inf, -np.inf, np.inf] and np.allclose(got[4], [100, 0, 0], atol=1e-12)
    assert np.array_equal(got, sd.Lab(X, white, threads=1), equal_nan=True)
    luv = sd.Luv(X, white, threads=2)
    assert np.array_equal(luv[0], [0, 0, 0]) and np.allclose(luv[4], [100, 0, 0], atol=1e-12)
    assert np.array_equal(luv, sd.Luv(X, white, threads=1), equal_nan=True)
    with pytest.raises(ValueError, match="white"):
        sd.Lab(X, [1, 2])
