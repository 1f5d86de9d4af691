#!/usr/bin/env python3
"""Executes every notebook of docs/notebooks with nbclient, each in a fresh kernel in its own
scratch directory, and fails when a cell raises (the notebooks assert their checks in cells).

usage: run_notebooks.py --notebooks DIR --work DIR [--only NAME]
The executed copies (with their outputs and plots) are written to the work directory, so a
reader can open them; the committed notebooks stay without outputs.
"""
import argparse
import pathlib
import shutil
import sys
import time

import nbformat
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--notebooks", required=True, type=pathlib.Path)
    ap.add_argument("--work", required=True, type=pathlib.Path)
    ap.add_argument("--only", default="")
    ap.add_argument("--timeout", type=int, default=600, help="per cell [s]")
    a = ap.parse_args()
    books = sorted(p for p in a.notebooks.glob("*.ipynb") if a.only in p.name)
    if not books:
        print(f"no notebooks matching '{a.only}' in {a.notebooks}", file=sys.stderr)
        return 1
    failed = []
    for path in books:
        work = a.work / path.stem
        shutil.rmtree(work, ignore_errors=True)
        work.mkdir(parents=True)
        nb = nbformat.read(path, as_version=4)
        if any(c.get("outputs") for c in nb.cells if c.cell_type == "code"):
            print(f"{path.name}: committed with outputs; clear them (the executed copy is in the work dir)")
            failed.append(path.name)
            continue
        t = time.perf_counter()
        client = NotebookClient(nb, timeout=a.timeout, kernel_name="python3",
                                resources={"metadata": {"path": str(work)}})
        try:
            client.execute()
            print(f"{path.name}: ok ({time.perf_counter() - t:.1f} s)")
        except CellExecutionError as e:
            print(f"{path.name}: FAILED\n{e}")
            failed.append(path.name)
        nbformat.write(nb, work / path.name)
    if failed:
        print("failed: " + ", ".join(failed), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
