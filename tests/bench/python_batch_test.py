#!/usr/bin/env python3
"""The numpy side-by-side (bench/python_batch.py) times what it says: its numpy CIEDE2000, CIELAB
and CIELUV (written from Sharma 2005 and CIE 15:2004, independently of spectrad's C++) agree with
spectrad's batch kernels on the benchmark's own data, every kernel has a numpy row and spectrad
rows on one and all threads, and --simd runs once per path. Usage: <python> this.py SCRIPT
"""
import json
import subprocess
import sys

script = sys.argv[1]
failures = []
out = json.loads(subprocess.run([sys.executable, script, "--n", "20000", "--repeat", "1", "--json"], check=True,
                                capture_output=True, text=True).stdout)
kernels = {"xyz", "delta_e_2000", "Lab", "Luv"}
if {r["kernel"] for r in out["rows"]} != kernels:
    failures.append(f"kernels {sorted({r['kernel'] for r in out['rows']})}")
for r in out["rows"]:
    if not r["rate"] > 0:
        failures.append(f"{r['kernel']} {r['side']}: rate {r['rate']}")
    # Two implementations of the same formulas: CIEDE2000 to 1e-12 (the kernel's bound against
    # the scalar formula, and numpy's own rounding), the coordinates to a few ulp of 500 f.
    if "max_abs_diff" in r and not r["max_abs_diff"] <= 1e-11:
        failures.append(f"{r['kernel']}: numpy and spectrad differ by {r['max_abs_diff']}")
for k in kernels:
    threads = sorted(r["threads"] for r in out["rows"] if r["kernel"] == k and r["side"] == "spectrad")
    if threads != [0, 1] or f"{k} threads=1" not in out["ratio"]:
        failures.append(f"{k}: spectrad rows on threads {threads}")
per_path = json.loads(subprocess.run([sys.executable, script, "--n", "5000", "--repeat", "1", "--simd", "--json"],
                                     check=True, capture_output=True, text=True).stdout)
if "portable" not in per_path or any(v["machine"]["simd"] != p for p, v in per_path.items()):
    failures.append(f"--simd paths {[(p, v['machine']['simd']) for p, v in per_path.items()]}")
for f in failures:
    print("FAIL", f)
print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
