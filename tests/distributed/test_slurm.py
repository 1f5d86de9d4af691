"""A sharded render on a real Slurm cluster (issue 29, items 5 and 6): a job array of shards and
a merge job after it (--dependency=afterok) give the one-process render; a task killed mid-render
leaves no part, the merge then names the missing shard, and the one task resubmitted completes
the render with the same result.

The cluster is a single node started on this machine by slurm_cluster.py and stopped by its
process ids. SPECTRAD_BIN is the command line under test.
"""
import json
import os
import subprocess
import textwrap
import time

import pytest

from slurm_cluster import SlurmCluster

BIN = os.environ.get("SPECTRAD_BIN", "")
# Long enough per shard (about a second on one core) that a task can be killed while it renders.
RENDER = ["render", "--size", "64x48", "--spp", "512", "--no-png", "--threads", "1"]
SHARDS = 4

pytestmark = pytest.mark.skipif(not BIN, reason="SPECTRAD_BIN (the command line) not given")


def spectrad(*args, cwd):
    return subprocess.run([BIN, *args], capture_output=True, text=True, cwd=cwd)


def job_script(folder):
    """The array task: shard $SLURM_ARRAY_TASK_ID of N (N the array's size, or SPECTRAD_SHARDS
    when one task is resubmitted alone)."""
    path = os.path.join(folder, "shard.sh")
    with open(path, "w") as f:
        f.write(textwrap.dedent(f"""\
            #!/bin/bash
            set -euo pipefail
            N=${{SPECTRAD_SHARDS:-$SLURM_ARRAY_TASK_COUNT}}
            exec {BIN} {' '.join(RENDER)} --quiet --shard "$SLURM_ARRAY_TASK_ID/$N" \\
                -o "parts/part-$SLURM_ARRAY_TASK_ID.exr"
            """))
    os.chmod(path, 0o755)
    return path


def merge_job(cluster, folder, after, out):
    return cluster.sbatch([f"--dependency=afterok:{after}", "-o", f"logs/{out}.log", "--wrap",
                           f"{BIN} merge parts/part-*.exr -o {out}.exr --no-png --json --quiet > {out}.json"],
                          cwd=folder)


def same_render(folder, merged, one):
    """The merged render's report and images against the one-process render's."""
    with open(os.path.join(folder, merged + ".json")) as f:
        m = json.load(f)
    with open(os.path.join(folder, one + ".json")) as f:
        o = json.load(f)
    assert m["merge"]["shards"] == SHARDS
    assert m["samples"] == o["samples"] and m["rays"] == o["rays"]
    for k in ("mean", "p95", "max"):
        assert m["delta_e2000"][k] == pytest.approx(o["delta_e2000"][k], rel=1e-9, abs=1e-12)
    assert m["significance"]["significant_pixels"] == o["significance"]["significant_pixels"]
    # the images: spectrad compare of the two EXRs, layer by layer, differs by rounding only
    for layer in ("spectral", "rgb"):
        r = spectrad("compare", merged + ".exr", one + ".exr", "--layer-a", layer, "--layer-b", layer, "--no-png",
                     "--json", "-o", "cmp.exr", "--force", cwd=folder)
        assert r.returncode == 0, r.stderr
        assert json.loads(r.stdout)["delta_e2000"]["max"] < 1e-6  # 0 when every float agrees


def test_slurm_array_then_merge_and_a_task_killed_mid_render(tmp_path):
    folder = str(tmp_path)
    os.mkdir(os.path.join(folder, "parts"))
    os.mkdir(os.path.join(folder, "logs"))
    r = spectrad(*RENDER, "-o", "one.exr", "--json", "--quiet", cwd=folder)
    assert r.returncode == 0, r.stderr
    with open(os.path.join(folder, "one.json"), "w") as f:
        f.write(r.stdout)
    script = job_script(folder)
    with SlurmCluster(cpus=2) as c:
        # 1. the array and its merge: the one-process render
        array = c.sbatch([f"--array=0-{SHARDS - 1}", "--cpus-per-task=1", "-o", "logs/shard-%a.log", script],
                         cwd=folder)
        merged = merge_job(c, folder, array, "merged")
        states = c.wait(array)
        assert set(states.values()) == {"COMPLETED"}, states
        c.wait(merged)
        assert c.states(merged)[merged] == "COMPLETED", c.run(["cat", f"{folder}/logs/merged.log"]).stdout
        same_render(folder, "merged", "one")

        # 2. a task killed mid-render (SIGKILL, as a node dying): no part file
        for name in os.listdir(os.path.join(folder, "parts")):
            os.remove(os.path.join(folder, "parts", name))
        array = c.sbatch([f"--array=0-{SHARDS - 1}", "--cpus-per-task=1", "-o", "logs/again-%a.log", script],
                         cwd=folder)
        merged = merge_job(c, folder, array, "merged2")
        c.wait(array, until=lambda s: s.get("2") == "RUNNING")
        time.sleep(0.3)  # inside the render (a shard takes about a second)
        assert c.run(["scancel", "--signal=KILL", f"{array}_2"]).returncode == 0
        states = c.wait(array)
        assert states["2"] != "COMPLETED", states
        assert {states[k] for k in ("0", "1", "3")} == {"COMPLETED"}, states
        parts = sorted(os.listdir(os.path.join(folder, "parts")))
        assert "part-2.exr" not in parts, parts
        # the merge job waits for a dependency never satisfied; the merge by hand names the gap
        c.run(["scancel", merged])
        r = spectrad("merge", *[f"parts/{p}" for p in parts if p.endswith(".exr") and p.startswith("part-")],
                     "-o", "gap.exr", "--no-png", cwd=folder)
        assert r.returncode == 2
        assert "2 of 4 missing" in r.stderr and "parts" in r.stderr, r.stderr
        assert not os.path.exists(os.path.join(folder, "gap.exr"))

        # 3. the one task resubmitted (N given, the array now has one task), then the merge
        again = c.sbatch(["--array=2", "--cpus-per-task=1", "--export=ALL,SPECTRAD_SHARDS=4", "-o",
                          "logs/resubmit-%a.log", script], cwd=folder)
        merged = merge_job(c, folder, again, "merged3")
        c.wait(merged)
        assert c.states(merged)[merged] == "COMPLETED", c.run(["cat", f"{folder}/logs/merged3.log"]).stdout
        same_render(folder, "merged3", "one")
