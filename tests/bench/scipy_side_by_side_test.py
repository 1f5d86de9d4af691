#!/usr/bin/env python3
"""The scipy side-by-side (bench/scipy_side_by_side.py) integrates what it says: on the cases
with closed forms (Lambert rho = 0.8 at 60 deg: 0.8; normalised Phong k_s = 1 at normal
incidence: 1), scipy's nquad through the C interface and spectrad's rules both reach the
closed form, and the script's reference is that closed form. Usage: <python> this.py SCRIPT LIB
"""
import json
import subprocess
import sys

script, lib = sys.argv[1], sys.argv[2]
closed = {"lambert_t60": 0.8, "phong_n10_t0": 1.0}
cmd = [sys.executable, script, "--lib", lib, "--min-time", "0", "--scipy-tolerances", "1e-10"]
for c in closed:
    cmd += ["--case", c]
out = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
failures = []
assert [c["case"] for c in out["cases"]] == list(closed), out["cases"]
for c in out["cases"]:
    truth = closed[c["case"]]
    if c["reference"] != truth:
        failures.append(f"{c['case']}: reference {c['reference']} is not the closed form {truth}")
    sci = [r for r in c["rows"] if r["side"] == "scipy"]
    if not sci or abs(sci[0]["value"] - truth) > 1e-9 * truth or sci[0]["evaluations"] <= 0:
        failures.append(f"{c['case']}: scipy nquad gave {sci}")
    best = c["fastest"]["1e-06"]
    if best["spectrad"] is None or best["scipy"] is None or not best["ratio"] > 0:
        failures.append(f"{c['case']}: no fastest row to 1e-6: {best}")
bad = subprocess.run([sys.executable, script, "--lib", lib, "--case", "no_such_case"], capture_output=True, text=True)
if bad.returncode == 0 or "no_such_case" not in bad.stderr:
    failures.append(f"an unknown case was not refused: {bad.returncode} {bad.stderr!r}")
for f in failures:
    print("FAIL", f)
print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
