"""Parity of the two front ends (issue 27): every job of the library's registry
(spectrad.jobs()), run through the command line (`spectrad <job> --json`) and through Python
(spectrad.run(job, **kwargs)), must give the same report, bit for bit, or the same refusal
(exit 2 and a ValueError with the same reason, naming the same parameter in each front end's
spelling).

The cases come from the registry: each job's examples, the boundary values of each numeric
parameter's range, directions rescaled by 1e-300 and 1e300 (the rule: normalise), and, from
each example and each parameter given in it, the invalid values the parameter's kind and range
imply (NaN, infinities, out of range, not a number, wrong counts, a zero vector, an unknown
choice, a fraction for an integer), each required parameter left out, and an unknown parameter.
Numbers reach the command line as Python's repr (the shortest text that reads back to the same
double). A job that writes files (render) runs in a fresh folder for each front end, so that the
two write the same relative paths; the wall-clock times of its report (timing_s, and the adaptive
stage's pilot_s and main_s) are the one part that differs between two runs and are left out.
"""
import json
import math
import os
import re
import subprocess
import tempfile

import pytest

import spectrad

BIN = os.environ.get("SPECTRAD_BIN", "")
pytestmark = pytest.mark.skipif(not BIN, reason="the command line is not built (SPECTRAD_BIN unset)")

# "spectrad: error: --ior-in: REASON (SOURCE)" and "SOURCE: field 'ior_in': REASON": the same
# reason, the same source (the job, or the library module that refused), the parameter named in
# each front end's spelling.
FUNCTION = {j["name"]: j["function"] for j in spectrad.jobs()}

CLI_ERROR = re.compile(r"^spectrad: error: (--[A-Za-z0-9-]+|[a-z_]+): (.*?)(?: \(([^()]*)\))?$", re.S)
PY_ERROR = re.compile(r"^(.*?): field '([A-Za-z0-9_]+)': (.*)$", re.S)


def text_of(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, (list, tuple)):
        return ",".join(text_of(float(x)) if not isinstance(x, str) else x for x in v)
    return str(v)


POSITIONAL = {(j["name"], p["name"]) for j in spectrad.jobs() for p in j["params"] if p["positional"]}


ORDER = {j["name"]: [p["name"] for p in j["params"]] for j in spectrad.jobs()}
REPEATABLE = {(j["name"], p["name"]) for j in spectrad.jobs() for p in j["params"] if p["repeatable"]}


def run_cli(job, kwargs, cwd=None):
    argv, positional = [BIN, *job.split()], {}
    for k, v in kwargs.items():
        if (job, k) in POSITIONAL:  # names without a flag, last, after "--" so that none reads as an option
            positional[k] = v if isinstance(v, list) else [v]
            continue
        flag = "--" + k.replace("_", "-")
        if isinstance(v, bool):
            if v:
                argv.append(flag)
            continue
        if isinstance(v, list) and v and isinstance(v[0], list):  # points: the option once per group
            argv += [f"{flag}={text_of(g)}" for g in v]
            continue
        if (job, k) in REPEATABLE and isinstance(v, list):  # the option once per value
            argv += [f"{flag}={x}" for x in v]
            continue
        argv.append(f"{flag}={text_of(v)}")  # '=' so that "-inf" is a value, not an option
    rest = [x for name in ORDER[job] if name in positional for x in positional[name]]  # in the parameters' order
    p = subprocess.run(argv + ["--json"] + (["--", *rest] if rest else []), capture_output=True, text=True, timeout=60,
                       cwd=cwd)
    return p.returncode, p.stdout, p.stderr.strip()


def run_python(job, kwargs):
    try:
        return spectrad.run(job, **kwargs), None
    except ValueError as e:
        return None, str(e)


WALL_CLOCK = ("timing_s", "pilot_s", "main_s")


def without_wall_clock(report):
    if isinstance(report, dict):
        return {k: without_wall_clock(v) for k, v in report.items() if k not in WALL_CLOCK}
    if isinstance(report, list):
        return [without_wall_clock(v) for v in report]
    return report


def compare_inputs():
    """compare's examples read a.exr and a2.exr: two renders of the default scene (other seeds)."""
    spectrad.run("render", size="16x12", spp=16, seed=1, output="a.exr", no_png=True)
    spectrad.run("render", size="16x12", spp=16, seed=2, output="a2.exr", no_png=True)


def merge_inputs():
    """merge's examples read p0.exr and p1.exr: the two shards of a small render."""
    for k in (0, 1):
        spectrad.run("render", size="8x6", spp=16, shard=f"{k}/2", output=f"p{k}.exr")


def shade_inputs():
    """shade's examples read v.csv: four vertices of a unit sphere, [x,y,z,nx,ny,nz]."""
    rows = [(0, 0, 1), (0.6, 0, 0.8), (0, -0.6, 0.8), (0.48, 0.36, 0.8)]
    with open("v.csv", "w") as f:
        f.write("x,y,z,nx,ny,nz\n" + "".join(f"{x},{y},{z},{x},{y},{z}\n" for x, y, z in rows))


def convert_inputs():
    """convert's examples read s.pbrt: a small pbrt-v4 scene."""
    with open("s.pbrt", "w") as f:
        f.write('LookAt 0 -4 1 0 0 0.5 0 0 1\nCamera "perspective" "float fov" [40]\nWorldBegin\n'
                'LightSource "point" "point3 from" [1 -2 3]\nShape "sphere" "float radius" [0.5]\n')


# The files a job's examples read, made in each fresh folder before the job runs there.
INPUTS = {"compare": compare_inputs, "shade": shade_inputs, "merge": merge_inputs, "convert": convert_inputs}


def in_fresh_folder(fn, job=None):
    """fn() run with a new working folder holding only the job's inputs (the files a job writes
    stay apart)."""
    here = os.getcwd()
    with tempfile.TemporaryDirectory() as d:
        os.chdir(d)
        try:
            if job in INPUTS:
                INPUTS[job]()
            return fn()
        finally:
            os.chdir(here)


def cli_reason(text):
    """The command line writes a parameter named inside a reason as its flag (--spp), Python as `spp`."""
    return re.sub(r"--([a-z0-9-]+)", lambda m: "`" + m.group(1).replace("-", "_") + "`", text)


def spec_range(p):
    """(lo, lo_open, hi, hi_open) from the registry's text ('> 0', '>= 0, <= 90', '')."""
    lo, lo_open, hi, hi_open = -math.inf, False, math.inf, False
    for part in filter(None, (s.strip() for s in p["range"].split(","))):
        op, num = part.split(" ")
        if op in (">", ">="):
            lo, lo_open = float(num), op == ">"
        else:
            hi, hi_open = float(num), op == "<"
    return lo, lo_open, hi, hi_open


def valid_variants(job, example):
    """The example, and the example with one parameter at an edge its spec allows."""
    yield "example", example
    params = {p["name"]: p for p in job["params"]}
    for name, value in example.items():
        p = params[name]
        if p["kind"] == "number":
            lo, lo_open, hi, hi_open = spec_range(p)
            if math.isfinite(lo) and not lo_open:
                yield f"{name} at its lower bound", {**example, name: lo}
            if math.isfinite(hi) and not hi_open and not p["budget"]:  # a budget's bound is valid but slow
                yield f"{name} at its upper bound", {**example, name: hi}
        if p["kind"] == "3-vector":
            for scale in (1e-300, 1e300):
                yield f"{name} scaled by {scale:g}", {**example, name: [x * scale for x in value]}


def invalid_variants(job, example):
    params = {p["name"]: p for p in job["params"]}
    for name, value in example.items():
        p = params[name]
        bad = []
        if p["kind"] == "number":
            lo, lo_open, hi, hi_open = spec_range(p)
            bad += [math.nan, math.inf, -math.inf, "abc"]
            if math.isfinite(lo):
                bad.append(lo if lo_open else lo - 1.0)
            if math.isfinite(hi):
                bad.append(hi if hi_open else hi + 1.0)
            if p["integer"]:
                bad.append(2.5)
        elif p["kind"] == "points":
            n = p["count"]
            bad += [[[math.nan] * n], [[1.0] * (n + 1)], [[-1.0] * n]] + ([[[0.5] * n]] if p["integer"] else [])
        elif p["kind"] == "3-vector":
            bad += [[0.0, 0.0, 0.0], [math.nan, 0.0, 1.0], [0.0, math.inf, 1.0], [1.0, 2.0], [1.0, 2.0, 3.0, 4.0]]
        elif p["kind"] == "numbers":
            bad.append([math.nan] * (p["count"] or 1))
            if p["count"]:
                bad.append([1.0] * (p["count"] + 1))
            lo, lo_open, hi, hi_open = spec_range(p)
            if math.isfinite(lo):
                bad.append([lo - 1.0] * (p["count"] or 1))
        elif p["kind"] == "choice":
            bad.append("unobtainium")
        elif p["kind"] == "text":
            bad.append("no-such-spectrum-name")
        elif p["kind"] == "names":
            bad += [["no-such-spectrum-name"], ["D65", "no-such-spectrum-name"]]
        elif p["kind"] == "spectrum":
            bad += [math.nan, math.inf, -math.inf, "no-such-spectrum-name"]
        for b in bad:
            yield f"{name}={b!r}", {**example, name: b}
    positionals = [p["name"] for p in job["params"] if p["positional"]]
    for p in job["params"]:
        # Without the first of two positional values the command line reads the second as the first.
        if p["positional"] and p["name"] != positionals[-1]:
            continue
        if p["required"] and p["name"] in example:
            yield f"without {p['name']}", {k: v for k, v in example.items() if k != p["name"]}
    yield "an unknown parameter", {**example, "frobnicate": 1.0}


def cases():
    out = []
    for job in spectrad.jobs():
        for i, ex in enumerate(job["examples"]):
            for what, kw in valid_variants(job, ex):
                out.append(pytest.param(job["name"], kw, True, id=f"{job['name']}#{i} {what}"))
            for what, kw in invalid_variants(job, ex):
                out.append(pytest.param(job["name"], kw, False, id=f"{job['name']}#{i} {what}"))
    return out


def test_every_job_has_examples_and_the_registry_is_complete():
    names = [j["name"] for j in spectrad.jobs()]
    assert {"optics reflect", "optics refract", "optics fresnel", "radiometry photons"} <= set(names)
    for j in spectrad.jobs():
        assert j["examples"], j["name"]
        assert callable(getattr(spectrad, j["function"])), j["function"]
        for p in j["params"]:
            assert p["help"] and p["kind"] in ("number", "3-vector", "numbers", "text", "spectrum", "names", "choice",
                                           "flag", "points"), p


@pytest.mark.parametrize("job,kwargs,valid", cases())
def test_cli_and_python_agree(job, kwargs, valid):
    rc, out, err = in_fresh_folder(lambda: run_cli(job, kwargs, cwd=os.getcwd()), job)
    report, message = in_fresh_folder(lambda: run_python(job, kwargs), job)
    if report is not None:
        assert rc == 0, f"Python accepted, the command line refused ({rc}): {err}"
        # the same keys, the same doubles
        assert without_wall_clock(json.loads(out)) == without_wall_clock(report)
        # and through the job's own function; spectrad.render returns the images too, and the
        # report, and writes files only when given `output`
        again = in_fresh_folder(lambda: getattr(spectrad, FUNCTION[job])(**kwargs), job)
        if "report" in again:
            again, report = again["report"], {k: v for k, v in report.items() if k != "outputs"}
        assert without_wall_clock(again) == without_wall_clock(report)
        assert valid, "an invalid request was accepted by both"
        return
    assert rc == 2, f"Python refused ({message}); the command line exited {rc}: {out[:200]} {err}"
    assert out == "", "a refusal wrote to stdout"
    assert not valid, f"a valid request was refused: {message}"
    if "frobnicate" in kwargs:  # CLI11 refuses an unknown option itself
        assert "frobnicate" in err and "frobnicate" in message
        return
    m_cli, m_py = CLI_ERROR.match(err), PY_ERROR.match(message)
    assert m_py, f"Python's message does not name its parameter: {message}"
    assert m_cli, f"the command line's message does not name its option: {err}"
    named = m_py.group(2) if (job, m_py.group(2)) in POSITIONAL else "--" + m_py.group(2).replace("_", "-")
    assert m_cli.group(1) == named, (err, message)
    assert cli_reason(m_cli.group(2)) == m_py.group(3), (err, message)
    assert m_cli.group(3) == m_py.group(1), (err, message)


def test_the_vocabularies_are_listed_alike():
    """`spectrad list --json` and spectrad.vocabularies() are one listing (api/vocabularies.h)."""
    p = subprocess.run([BIN, "list", "--json"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert json.loads(p.stdout) == spectrad.vocabularies()
    light = spectrad.vocabularies("light")
    assert [t["name"] for t in light["terms"]] == ["point", "spot", "directional", "environment"]
    with pytest.raises(ValueError, match="no such vocabulary"):
        spectrad.vocabularies("nope")


def test_sweep_is_one_in_both_front_ends():
    """`spectrad sweep ... --json -- JOB ARGS` and spectrad.sweep(JOB, axes, **kwargs) are the
    library's one sweep (api/sweep.h): the same rows, bit for bit, and the same refusal."""
    p = subprocess.run([BIN, "sweep", "angle-deg=0:80:5", "ior=1.33,2.4", "--json", "--", "optics", "fresnel"],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    cli = json.loads(p.stdout)
    py = spectrad.sweep("optics fresnel", {"angle-deg": "0:80:5", "ior": [1.33, 2.4]})
    assert cli["rows"] == py["rows"] and cli["fields"] == py["fields"] and len(py["rows"]) == 10
    p = subprocess.run([BIN, "sweep", "d=0.5,2", "--json", "--", "radiometry", "irradiance", "--source", "point",
                        "--position", "0,0,{d}", "--intensity", "3"], capture_output=True, text=True, timeout=60)
    py = spectrad.sweep("radiometry irradiance", {"d": [0.5, 2]}, source="point", position="0,0,{d}", intensity=3)
    assert json.loads(p.stdout)["rows"] == py["rows"]
    p = subprocess.run([BIN, "sweep", "angle-deg=0:120:3", "--", "optics", "fresnel"], capture_output=True,
                       text=True, timeout=60)
    with pytest.raises(ValueError) as e:
        spectrad.sweep("optics fresnel", {"angle-deg": "0:120:3"})
    assert p.returncode == 2 and p.stderr.strip() == "spectrad: error: " + str(e.value)
