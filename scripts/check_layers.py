#!/usr/bin/env python3
"""Checks the library's layering against docs/architecture.md.

The ```layers block of docs/architecture.md lists the modules of lib/spectrad/, one layer
per line, lowest first. A file of module M may include (as "spectrad/<module>/...") only
M itself and modules of lower layers; "spectrad/error.h" is below every layer; the
umbrella "spectrad/spectrad.h" may be included only from outside lib/. Every directory of
lib/spectrad/ must be listed, and a module listed but absent is an error too (the
document would no longer be true to the code).

It also checks that the library never names a command-line flag: no string literal in
lib/ holds "--<letter>" (the CLI maps the library's field names to its flags).

usage: check_layers.py [--root DIR]      (DIR defaults to the repository root)
       check_layers.py --self-test       (plants each kind of violation in a scratch tree
                                          and fails unless every one is reported)
exit status 0 when clean, 1 with one line per violation on stderr.
"""
import argparse
import pathlib
import re
import sys

INCLUDE = re.compile(r'^[ \t]*#[ \t]*include\s+"spectrad/([^"]+)"', re.M)
STRING = re.compile(r'"(?:[^"\\\n]|\\.)*"')
FLAG = re.compile(r"--[A-Za-z]")


def read_layers(architecture: pathlib.Path):
    text = architecture.read_text(encoding="utf-8")
    m = re.search(r"^```layers\n(.*?)^```", text, re.M | re.S)
    if not m:
        raise SystemExit(f"{architecture}: no ```layers block")
    rank = {}
    for level, line in enumerate(l for l in m.group(1).splitlines() if l.split("#")[0].strip()):
        for module in line.split("#")[0].split():
            if module in rank:
                raise SystemExit(f"{architecture}: module '{module}' listed twice in the layers block")
            rank[module] = level
    return rank


def strip_comments(src: str) -> str:
    """Source with // and /* */ comments blanked (string literals kept intact)."""
    out, i, n = [], 0, len(src)
    while i < n:
        c = src[i]
        if c == '"':
            m = STRING.match(src, i)
            j = m.end() if m else i + 1
            out.append(src[i:j])
            i = j
        elif c == "'":
            j = i + 1
            while j < n and src[j] != "'" and src[j] != "\n":
                j += 2 if src[j] == "\\" else 1
            out.append(src[i : j + 1])
            i = j + 1
        elif src.startswith("//", i):
            j = src.find("\n", i)
            i = n if j < 0 else j
        elif src.startswith("/*", i):
            j = src.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * src.count("\n", i, j))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def check(root: pathlib.Path):
    """The violations found under `root`, one message each."""
    rank = read_layers(root / "docs" / "architecture.md")
    lib = root / "lib" / "spectrad"
    problems = []

    present = {p.name for p in lib.iterdir() if p.is_dir()}
    for module in sorted(present - rank.keys()):
        problems.append(f"lib/spectrad/{module}/: module not in the layers block of docs/architecture.md")
    for module in sorted(rank.keys() - present):
        problems.append(f"docs/architecture.md: layers block lists '{module}', which lib/spectrad/ does not have")

    files = sorted(p for p in lib.rglob("*") if p.suffix in (".h", ".cpp"))
    for path in files:
        rel = path.relative_to(lib)
        module = rel.parts[0] if len(rel.parts) > 1 else None  # None: error.*, spectrad.h
        src = path.read_text(encoding="utf-8")
        code = strip_comments(src)
        for m in INCLUDE.finditer(code):
            target = m.group(1)
            line = code.count("\n", 0, m.start(1)) + 1
            where = f"lib/spectrad/{rel}:{line}"
            if target == "spectrad.h":
                problems.append(f"{where}: the umbrella header spectrad/spectrad.h is for users, not the library")
                continue
            parts = target.split("/")
            if len(parts) == 1:  # error.h
                continue
            dep = parts[0]
            if module is None:
                continue  # the umbrella header and error.cpp sit outside the layers
            if dep not in rank:
                problems.append(f"{where}: includes spectrad/{target}, module '{dep}' is not in the layers block")
            elif dep != module and rank[dep] >= rank[module]:
                relation = "its own layer" if rank[dep] == rank[module] else "a higher layer"
                problems.append(f"{where}: {module}/ (layer {rank[module]}) includes spectrad/{target} "
                                f"from {relation} ({dep}/, layer {rank[dep]})")
        for m in STRING.finditer(code):
            if FLAG.search(m.group(0)):
                line = code.count("\n", 0, m.start()) + 1
                problems.append(f"lib/spectrad/{rel}:{line}: string {m.group(0)} names a command-line flag; "
                                "the library names fields and the CLI maps them to flags")

    return problems, len(files), len(present)


def self_test() -> int:
    """Plants one violation of each kind and checks that each is reported (and only they)."""
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        (root / "docs").mkdir()
        (root / "docs" / "architecture.md").write_text("```layers\nlow\nmid other\nhigh\ngone\n```\n")
        files = {
            "low/a.h": '#include "spectrad/error.h"\n// #include "spectrad/high/c.h" in a comment is fine\n',
            "low/b.cpp": '#include "spectrad/mid/b.h"\n',  # back-edge
            "mid/b.h": '#include "spectrad/low/a.h"\n#include "spectrad/other/d.h"\n',  # same layer
            "other/d.h": 'const char* k = "field";  // "--flag" in a comment is fine\n',
            "high/c.cpp": '#include "spectrad/mid/b.h"\nconst char* m = "use --samples";\n',  # flag
            "extra/e.h": '#include "spectrad/spectrad.h"\n',  # unlisted module, umbrella include
        }
        for name, text in files.items():
            path = root / "lib" / "spectrad" / name
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
        problems, _, _ = check(root)
    expected = [
        "extra/: module not in the layers block",
        "lists 'gone'",
        "low/b.cpp:1: low/ (layer 0) includes spectrad/mid/b.h from a higher layer",
        "mid/b.h:2: mid/ (layer 1) includes spectrad/other/d.h from its own layer",
        "high/c.cpp:2: string \"use --samples\" names a command-line flag",
        "extra/e.h:1: the umbrella header",
    ]
    missing = [e for e in expected if not any(e in p for p in problems)]
    for m in missing:
        print(f"self-test: violation not reported: {m}", file=sys.stderr)
    if len(problems) != len(expected):
        print(f"self-test: {len(problems)} reports for {len(expected)} planted violations:", file=sys.stderr)
        for p in problems:
            print("  " + p, file=sys.stderr)
    ok = not missing and len(problems) == len(expected)
    print(f"self-test: {len(expected)} planted violations, {len(problems)} reported: {'ok' if ok else 'FAILED'}")
    return 0 if ok else 1


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", default=str(pathlib.Path(__file__).resolve().parent.parent))
    ap.add_argument("--self-test", action="store_true")
    args = ap.parse_args()
    if args.self_test:
        return self_test()
    problems, files, modules = check(pathlib.Path(args.root))
    for p in problems:
        print(p, file=sys.stderr)
    if not problems:
        print(f"layers: {files} files of {modules} modules follow docs/architecture.md")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
