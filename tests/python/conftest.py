"""Shared fixtures of the Python suite: the module under test (from the build tree: ctest sets
PYTHONPATH) and the published reference tables of tests/validation/data, the same files the
C++ tests read."""
import csv
import pathlib

import pytest

DATA = pathlib.Path(__file__).resolve().parents[1] / "validation" / "data"


def reference(name):
    """Rows of a spectrad-validation CSV ('#' header lines give its source) as dicts of str."""
    lines = [l for l in (DATA / name).read_text().splitlines() if l and not l.startswith("#")]
    return list(csv.DictReader(lines))


@pytest.fixture(scope="session")
def sd():
    import spectrad
    return spectrad
