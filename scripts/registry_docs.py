#!/usr/bin/env python3
"""The docs' BRDF tables and the scene schema's material definitions, from the registry.

The BRDF registry (lib/spectrad/brdf/registry.h) is the one place a model's parameters are
declared; `spectrad brdf list --format ...` prints it. This script writes (or, with --check,
compares) the parts of docs/ that come from it:
  docs/scene-format.md   the materials table   (between <!-- registry:materials --> markers)
  docs/cli.md            the parameter table   (between <!-- registry:parameters --> markers)
  docs/scene.schema.json $defs.material and $defs.fresnel

Usage: registry_docs.py SPECTRAD_BINARY DOCS_DIR [--check]
Exit 1 with a diff summary when --check finds a difference (make docs-registry rewrites)."""
import json
import subprocess
import sys


def compact(value, indent=0, prefix=0, width=120):
    """JSON with short values on one line and long ones expanded (the schema's hand style)."""
    flat = json.dumps(value, ensure_ascii=False, separators=(", ", ": "))
    if indent + prefix + len(flat) <= width or not isinstance(value, (dict, list)) or not value:
        return flat
    pad, inner = " " * indent, " " * (indent + 2)
    if isinstance(value, dict):
        items = [f"{inner}{json.dumps(k)}: {compact(v, indent + 2, len(json.dumps(k)) + 2, width)}" for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    items = [inner + compact(v, indent + 2, 0, width) for v in value]
    return "[\n" + ",\n".join(items) + "\n" + pad + "]"


def run(binary, fmt):
    return subprocess.run([binary, "brdf", "list", "--format", fmt], check=True, capture_output=True,
                          text=True).stdout


def replace_between(text, marker, body, path):
    start, end = f"<!-- registry:{marker} -->", f"<!-- /registry:{marker} -->"
    if start not in text or end not in text:
        sys.exit(f"{path}: markers {start} ... {end} missing")
    a = text.index(start) + len(start)
    b = text.index(end)
    return text[:a] + "\n" + body + text[b:]


def main():
    binary, docs = sys.argv[1], sys.argv[2]
    check = "--check" in sys.argv[3:]
    changed = []
    for name, marker, fmt in (("scene-format.md", "materials", "markdown"), ("cli.md", "parameters", "markdown-params")):
        path = f"{docs}/{name}"
        old = open(path, encoding="utf-8").read()
        new = replace_between(old, marker, run(binary, fmt), path)
        if new != old:
            changed.append(path)
            if not check:
                open(path, "w", encoding="utf-8").write(new)
    path = f"{docs}/scene.schema.json"
    schema = json.load(open(path, encoding="utf-8"))
    generated = json.loads(run(binary, "schema"))
    if any(schema["$defs"].get(k) != v for k, v in generated.items()):
        changed.append(path)
        if not check:
            schema["$defs"].update(generated)
            open(path, "w", encoding="utf-8").write(compact(schema) + "\n")
    if changed and check:
        print("out of date with the BRDF registry (run `make docs-registry`):", ", ".join(changed))
        return 1
    if changed:
        print("rewrote", ", ".join(changed))
    return 0


if __name__ == "__main__":
    sys.exit(main())
