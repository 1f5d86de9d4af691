#!/usr/bin/env python3
"""spectrad's albedo rules and scipy's nested adaptive quadrature on the same integrands.

scipy.integrate.nquad (QUADPACK's adaptive Gauss-Kronrod, nested: mu inside, phi outside)
integrates f_r cos(theta_i) over (mu, phi) = (cos theta_i, phi_i) through a
scipy.LowLevelCallable into bench/scipy_integrand.cpp, which calls spectrad's BRDF code, so
both sides pay the same per evaluation. spectrad's deterministic rules (gauss, lobe, peak at
4..64 nodes; adaptive at 1e-2..1e-8) run in the same process through the same library, timed
there as `spectrad bench` times them (without the sampling cross-check). The reference per
case is the suite's (a closed form or the graded quadrature, validate/bench_suite.h).

Prints one JSON document: {"scipy_version", "cases": [{"case", "reference",
"reference_error", "rows": [{"side", "method", "budget", "time_s", "error", "evaluations"}],
"fastest": {"1e-3": {"spectrad": row, "scipy": row, "ratio"}, "1e-6": ...}}]}; `error` is
the relative error against the reference, `ratio` scipy's time over spectrad's.
"""
import argparse
import ctypes
import json
import math
import sys
import time
import warnings

import scipy
import scipy.integrate


def load(path):
    lib = ctypes.CDLL(path)
    lib.sd_case_count.restype = ctypes.c_int
    lib.sd_case_name.restype = ctypes.c_char_p
    lib.sd_case_name.argtypes = [ctypes.c_int]
    lib.sd_case_handle.restype = ctypes.c_void_p
    lib.sd_case_handle.argtypes = [ctypes.c_int]
    lib.sd_case_reference.restype = ctypes.c_double
    lib.sd_case_reference.argtypes = [ctypes.c_int, ctypes.POINTER(ctypes.c_double)]
    lib.sd_integrand.restype = ctypes.c_double
    lib.sd_integrand.argtypes = [ctypes.c_int, ctypes.POINTER(ctypes.c_double), ctypes.c_void_p]
    lib.sd_evaluations.restype = ctypes.c_long
    lib.sd_evaluations.argtypes = [ctypes.c_void_p]
    lib.sd_reset_evaluations.argtypes = [ctypes.c_void_p]
    lib.sd_spectrad.restype = ctypes.c_int
    lib.sd_spectrad.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_double, ctypes.c_double,
                                ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_double),
                                ctypes.POINTER(ctypes.c_long), ctypes.POINTER(ctypes.c_double)]
    return lib


def scipy_row(lib, handle, llc, tol, reference, min_time):
    """nquad at relative tolerance `tol` (absolute 1e-3 tol |ref|, so neither level stops on
    an absolute criterion first), repeated until min_time has passed."""
    opts = {"epsabs": 1e-3 * tol * abs(reference), "epsrel": tol, "limit": 200}
    reps, start = 0, time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", scipy.integrate.IntegrationWarning)
        while True:
            lib.sd_reset_evaluations(handle)
            value, _ = scipy.integrate.nquad(llc, [[0.0, 1.0], [0.0, 2.0 * math.pi]], opts=[opts, opts])
            reps += 1
            elapsed = time.perf_counter() - start
            if elapsed >= min_time or reps >= 1000:
                break
    return {"side": "scipy", "method": "nquad", "budget": tol, "time_s": elapsed / reps,
            "value": value, "evaluations": lib.sd_evaluations(handle)}


def spectrad_row(lib, index, method, budget, min_time):
    value, est, secs = ctypes.c_double(), ctypes.c_double(), ctypes.c_double()
    evals = ctypes.c_long()
    if lib.sd_spectrad(index, method.encode(), budget, min_time, ctypes.byref(value), ctypes.byref(est),
                       ctypes.byref(evals), ctypes.byref(secs)) != 0:
        raise RuntimeError(f"spectrad method {method} failed")
    return {"side": "spectrad", "method": method, "budget": budget, "time_s": secs.value,
            "value": value.value, "estimate": est.value, "evaluations": evals.value}


def fastest(rows, side, tol):
    ok = [r for r in rows if r["side"] == side and r["error"] <= tol]
    return min(ok, key=lambda r: r["time_s"]) if ok else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lib", required=True, help="path to libspectrad_scipy_integrand.so")
    ap.add_argument("--case", action="append", default=[], help="only this case (repeatable)")
    ap.add_argument("--min-time", type=float, default=0.02, help="repeat each row for this long [s]")
    ap.add_argument("--scipy-tolerances", default="1e-3,1e-5,1e-7,1e-9,1e-11")
    args = ap.parse_args()
    lib = load(args.lib)
    names = [lib.sd_case_name(i).decode() for i in range(lib.sd_case_count())]
    unknown = [c for c in args.case if c not in names]
    if unknown:
        sys.exit(f"scipy_side_by_side: unknown case {unknown[0]}; known: {', '.join(names)}")
    callback = ctypes.cast(lib.sd_integrand, ctypes.CFUNCTYPE(ctypes.c_double, ctypes.c_int,
                                                              ctypes.POINTER(ctypes.c_double), ctypes.c_void_p))
    tolerances = [float(t) for t in args.scipy_tolerances.split(",")]
    out = {"scipy_version": scipy.__version__, "cases": []}
    for i, name in enumerate(names):
        if args.case and name not in args.case:
            continue
        ref_err = ctypes.c_double(0.0)
        reference = lib.sd_case_reference(i, ctypes.byref(ref_err))
        if not math.isfinite(reference):
            sys.exit(f"scipy_side_by_side: no reference for {name}")
        handle = lib.sd_case_handle(i)
        llc = scipy.LowLevelCallable(callback, ctypes.c_void_p(handle))
        rows = [scipy_row(lib, handle, llc, t, reference, args.min_time) for t in tolerances]
        for method in ("gauss", "lobe", "peak"):
            rows += [spectrad_row(lib, i, method, n, args.min_time) for n in (4, 8, 16, 24, 32, 48, 64)]
        for method in ("adaptive", "nested"):
            rows += [spectrad_row(lib, i, method, t, args.min_time) for t in (1e-2, 1e-4, 1e-6, 1e-8)]
        for r in rows:
            r["error"] = abs(r["value"] - reference) / abs(reference)
        best = {}
        for tol in (1e-3, 1e-6):
            s, q = fastest(rows, "spectrad", tol), fastest(rows, "scipy", tol)
            best[f"{tol:g}"] = {"spectrad": s, "scipy": q,
                                "ratio": q["time_s"] / s["time_s"] if s and q else None}
        out["cases"].append({"case": name, "reference": reference, "reference_error": ref_err.value,
                             "rows": rows, "fastest": best})
    json.dump(out, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
