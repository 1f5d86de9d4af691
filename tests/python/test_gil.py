"""The batch paths release the GIL: another Python thread keeps running during a long call."""
import threading
import time

import numpy as np


def longest_stall(fn):
    """Runs fn in a thread; returns (fn's duration, the longest gap between the main thread's
    iterations while it ran). Holding the GIL would stall the main thread for the whole call."""
    done = threading.Event()
    span = {}

    def work():
        t = time.perf_counter()
        fn()
        span["t"] = time.perf_counter() - t
        done.set()

    th = threading.Thread(target=work)
    last, worst = time.perf_counter(), 0.0
    th.start()
    while not done.is_set():
        now = time.perf_counter()
        worst = max(worst, now - last)
        last = now
        time.sleep(0.001)
    th.join()
    return span["t"], worst


def test_xyz_releases_the_gil(sd):
    nm = np.arange(360.0, 831.0, 1.0)
    V = np.random.default_rng(1).random((400000, nm.size))
    duration, stall = longest_stall(lambda: sd.xyz(V, nm, illuminant="D65", threads=1))
    assert duration > 0.05  # long enough for the test to mean something
    assert stall < 0.5 * duration, (duration, stall)


def test_delta_e_releases_the_gil(sd):
    rng = np.random.default_rng(2)
    a = rng.random((4000000, 3)) * 100
    b = a + rng.normal(size=a.shape)
    duration, stall = longest_stall(lambda: sd.delta_e(a, b, threads=1))
    assert duration > 0.05
    assert stall < 0.5 * duration, (duration, stall)
