"""The version a user sees agrees everywhere with CHANGELOG.md's newest release (issue 27 item 8):
spectrad.__version__, `spectrad --version` and CMake's project(VERSION); and the changelog keeps
the Keep a Changelog layout (an Unreleased section first, then releases newest first)."""
import os
import pathlib
import re
import subprocess

import pytest

import spectrad

ROOT = pathlib.Path(__file__).resolve().parents[2]
RELEASE = re.compile(r"^## \[(\d+\.\d+\.\d+)\] - (\d{4}-\d{2}-\d{2})$", re.M)


def releases():
    return RELEASE.findall((ROOT / "CHANGELOG.md").read_text(encoding="utf-8"))


def test_changelog_layout():
    text = (ROOT / "CHANGELOG.md").read_text(encoding="utf-8")
    sections = re.findall(r"^## \[([^\]]+)\]", text, re.M)
    assert sections[0] == "Unreleased"
    versions = [tuple(map(int, v.split("."))) for v, _ in releases()]
    assert versions and versions == sorted(versions, reverse=True)
    for heading in re.findall(r"^### (.+)$", text, re.M):
        assert heading in ("Added", "Changed", "Deprecated", "Removed", "Fixed", "Security"), heading


def test_python_version_is_the_newest_release():
    assert spectrad.__version__ == releases()[0][0]


def test_cmake_project_version_is_the_newest_release():
    m = re.search(r"project\(spectrad VERSION (\S+)", (ROOT / "CMakeLists.txt").read_text())
    assert m.group(1) == releases()[0][0]


@pytest.mark.skipif(not os.environ.get("SPECTRAD_BIN"), reason="the command line is not built")
def test_command_line_version_is_the_newest_release():
    out = subprocess.run([os.environ["SPECTRAD_BIN"], "--version"], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "spectrad " + releases()[0][0]
