"""The Python path on Dask (issue 29, items 4 and 5): a render's shards run as futures on a
LocalCluster of worker processes and merge to the one-process render; the batch functions
(xyz, delta_e, a BRDF's eval) run on the chunks of a Dask array (map_blocks) and give the numpy
call's numbers exactly (each row is computed alone, so chunking cannot change it).
"""
import json
import os

import numpy as np
import pytest

dask = pytest.importorskip("dask")  # Debian's python3-dask and python3-distributed (make deps)
import dask.array as da  # noqa: E402
from dask.distributed import Client, LocalCluster  # noqa: E402

import spectrad  # noqa: E402

RENDER = dict(size="40x30", spp=64)


def shard(k, n, folder):
    """One worker's shard: its part file's path."""
    path = os.path.join(folder, f"part-{k}.exr")
    spectrad.run("render", shard=f"{k}/{n}", output=path, threads=1, **RENDER)
    return path


@pytest.fixture(scope="module")
def client():
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def test_dask_futures_render_shards_that_merge_to_the_one_process_render(client, tmp_path):
    folder = str(tmp_path)
    futures = [client.submit(shard, k, 4, folder, pure=False) for k in range(4)]
    parts = client.gather(futures)
    pids = set(client.run(os.getpid).values())
    assert len(pids) == 2 and os.getpid() not in pids  # two worker processes
    merged = spectrad.merge(parts=parts, output=os.path.join(folder, "merged.exr"), no_png=True)
    one = spectrad.run("render", output=os.path.join(folder, "one.exr"), no_png=True, **RENDER)
    assert merged["merge"]["shards"] == 4
    assert merged["samples"] == one["samples"]
    for k in ("mean", "p95", "max"):
        assert merged["delta_e2000"][k] == pytest.approx(one["delta_e2000"][k], rel=1e-9, abs=1e-12)
    for a, b in zip(merged["per_material"], one["per_material"]):
        assert a["material"] == b["material"]
        assert a["delta_e2000_of_mean"] == pytest.approx(b["delta_e2000_of_mean"], rel=1e-9, abs=1e-12)
    with open(os.path.join(folder, "merged-summary.json")) as f:
        assert json.load(f)["merge"]["parts"] == sorted(parts)


def test_dask_map_blocks_batch_functions_equal_the_numpy_call(client):
    rng = np.random.default_rng(7)
    nm = np.arange(380.0, 781.0, 5.0)
    R = rng.uniform(0.0, 1.0, (1000, nm.size))
    # xyz: chunks of rows (the wavelengths whole), on the worker processes
    xyz = da.from_array(R, chunks=(128, nm.size)).map_blocks(
        lambda b: spectrad.xyz(b, nm, illuminant="D65"), chunks=((128,) * 7 + (104,), (3,)), dtype=float)
    got = xyz.compute()
    want = spectrad.xyz(R, nm, illuminant="D65")
    assert np.array_equal(got, want)
    # delta_e of every row's Lab against the first
    lab = spectrad.Lab(want, spectrad.white_point("D65"))
    dE = da.from_array(lab, chunks=(250, 3)).map_blocks(lambda b: spectrad.delta_e(b, lab[0]), drop_axis=1,
                                                        dtype=float).compute()
    assert np.array_equal(dE, spectrad.delta_e(lab, lab[0]))
    # a BRDF evaluated over chunks of incident directions (the object made on each worker)
    t = rng.uniform(0.0, 1.4, 600)
    p = rng.uniform(0.0, 2 * np.pi, 600)
    wi = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], axis=-1)
    wo = np.array([0.3, 0.0, np.sqrt(1 - 0.09)])

    def f(b):
        return spectrad.brdf("ggx", alpha=0.3).eval(b, wo, 550.0)

    got = da.from_array(wi, chunks=(100, 3)).map_blocks(f, chunks=(100, 1), dtype=float).compute()
    assert np.array_equal(got, f(wi))


AXES = {"angle_deg": "0:85:18", "outside_ior": [1.0, 1.33]}


def sweep_shard(k, n):
    """One worker's share of the grid (spectrad's functions are compiled: a Python one travels)."""
    return spectrad.sweep("optics fresnel", AXES, sweep_shard=f"{k}/{n}", ior=[1.5])


def test_dask_sweep_shards_merge_in_grid_order(client):
    whole = spectrad.sweep("optics fresnel", AXES, ior=[1.5])
    futures = [client.submit(sweep_shard, k, 5, pure=False) for k in range(5)]
    parts = client.gather(futures)
    assert spectrad.merge_sweeps(parts[::-1]) == whole
    with pytest.raises(ValueError, match="missing"):
        spectrad.merge_sweeps(parts[1:])
