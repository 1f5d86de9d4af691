#!/usr/bin/env python3
"""Runs every command block of docs/ and checks the numbers the docs state (issue 8).

Blocks are taken mechanically from the Markdown, never copied:

  ```sh        a shell block: run with bash -euo pipefail, in a scratch folder per document
               (blocks of one document share it, in order), with `spectrad` on PATH, the
               repository's scenes/, spectra/ and docs/ linked in (commands read as if run from
               the repository's root, and need no environment variable).
  ```check     one Python expression per line, each must be true; evaluated after the sh
               blocks before it. Helpers: json_file(path), csv_rows(path) (a list of dicts
               of floats where they parse), close(a, b, rel=..., abs=...), math.

Any other fence (```text, ```json, ```cpp, plain ```) is illustration and is not run.
Exit 0 when every block ran and every check held; the report names document and line.

usage: run_docs.py --bin PATH/spectrad --docs DOCS_DIR [--only NAME] [--keep DIR]
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

FENCE = re.compile(r"^```(\S*)\s*$")


def blocks(path):
    """(kind, first line number, text) for each fenced block of a Markdown file."""
    out, kind, start, buf = [], None, 0, []
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            m = FENCE.match(line.rstrip("\n"))
            if kind is None:
                if m:
                    kind, start, buf = (m.group(1) or "plain"), n + 1, []
            elif line.rstrip("\n") == "```":
                out.append((kind, start, "".join(buf)))
                kind = None
            else:
                buf.append(line)
    if kind is not None:
        raise SystemExit(f"{path}:{start - 1}: unterminated code fence")
    return out


def json_file(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def csv_rows(path):
    def num(v):
        try:
            return float(v)
        except ValueError:
            return v
    with open(path, encoding="utf-8") as f:
        lines = [l for l in f if not l.startswith("#")]
    return [{k: num(v) for k, v in r.items()} for r in csv.DictReader(lines)]


def close(a, b, rel=1e-9, abs=0.0):  # noqa: A002 (the name reads well in the docs)
    return math.isclose(a, b, rel_tol=rel, abs_tol=abs)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--docs", required=True)
    ap.add_argument("--only", default="", help="only documents whose path contains this")
    ap.add_argument("--keep", default="", help="run in this folder (kept) instead of a temporary one")
    a = ap.parse_args()
    docs = os.path.abspath(a.docs)
    binary = os.path.abspath(a.bin)
    paths = []
    for root, _, files in os.walk(docs):
        paths += [os.path.join(root, f) for f in files if f.endswith(".md")]
    paths = sorted(p for p in paths if a.only in p)
    if not paths:
        raise SystemExit("run_docs: no documents")
    bindir = tempfile.mkdtemp(prefix="spectrad-docs-bin-")
    os.symlink(binary, os.path.join(bindir, "spectrad"))
    env = dict(os.environ, PATH=bindir + os.pathsep + os.environ.get("PATH", ""))
    env.pop("DOCS", None)  # the blocks must not depend on it (issue 15)
    failures, ran, checked = [], 0, 0
    for path in paths:
        rel = os.path.relpath(path, os.path.dirname(docs))
        bl = [b for b in blocks(path) if b[0] in ("sh", "check")]
        if not bl:
            continue
        work = os.path.join(a.keep, rel.replace(os.sep, "_")) if a.keep else tempfile.mkdtemp(prefix="spectrad-docs-")
        os.makedirs(work, exist_ok=True)
        # Commands are written as run from the repository's root: its data folders are linked in.
        for d in ("scenes", "spectra", "docs"):
            src = docs if d == "docs" else os.path.join(os.path.dirname(docs), d)
            if os.path.isdir(src) and not os.path.exists(os.path.join(work, d)):
                os.symlink(src, os.path.join(work, d))
        t0 = time.time()
        for kind, line, text in bl:
            where = f"{rel}:{line}"
            if kind == "sh":
                ran += 1
                p = subprocess.run(["bash", "-euo", "pipefail", "-c", text], cwd=work, env=env,
                                   capture_output=True, text=True, timeout=900)
                if p.returncode != 0:
                    failures.append(f"{where}: exit {p.returncode}\n{text}\n--- stderr ---\n{p.stderr[-2000:]}")
                    break  # later blocks of this document depend on this one
            else:
                cwd = os.getcwd()
                os.chdir(work)
                try:
                    for k, expr in enumerate(text.splitlines()):
                        if not expr.strip() or expr.lstrip().startswith("#"):
                            continue
                        checked += 1
                        try:
                            ok = eval(expr, {"json_file": json_file, "csv_rows": csv_rows, "close": close,
                                             "math": math, "min": min, "max": max, "abs": abs, "all": all,
                                             "any": any, "len": len, "sum": sum})
                        except Exception as e:  # a check that cannot be evaluated fails
                            ok, expr = False, f"{expr}  ({type(e).__name__}: {e})"
                        if not ok:
                            failures.append(f"{rel}:{line + k}: check failed: {expr}")
                finally:
                    os.chdir(cwd)
        print(f"{rel}: {len(bl)} blocks, {time.time() - t0:.1f} s")
        if not a.keep:
            shutil.rmtree(work, ignore_errors=True)
    shutil.rmtree(bindir, ignore_errors=True)
    for f in failures:
        print("FAIL " + f, file=sys.stderr)
    print(f"{ran} command blocks run, {checked} checks, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
