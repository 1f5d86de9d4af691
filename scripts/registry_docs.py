#!/usr/bin/env python3
"""The docs' BRDF tables and the scene schema's material definitions, from the registry.

The BRDF registry (lib/spectrad/brdf/registry.h) is the one place a model's parameters are
declared; `spectrad brdf list --format ...` prints it. This script writes (or, with --check,
compares) the parts of docs/ that come from it:
  docs/scene-format.md   the materials table   (between <!-- registry:materials --> markers)
  docs/cli.md            the parameter table   (between <!-- registry:parameters --> markers)
  docs/scene.schema.json $defs.material and $defs.fresnel
the scene schema's light definition from the light types' registry (scene/light_types.h,
`spectrad light list --schema`):
  docs/scene.schema.json $defs.light (its keys, their ranges, the keys each type needs)
and the parts that come from the vocabularies (lib/spectrad/api/vocabularies.h, `spectrad list`):
  docs/vocabularies.md   every vocabulary's table (between <!-- registry:vocabularies --> markers)
  docs/scene.schema.json the enums of the light and shape types, the observer, the RGB space,
                         the extrapolation and the upsampling method (each name, then its aliases)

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


def run_list(binary, *args):
    return subprocess.run([binary, "list", *args], check=True, capture_output=True, text=True).stdout


# Where the scene schema enumerates a vocabulary: (JSON path, vocabulary).
SCHEMA_ENUMS = (
    (("properties", "color", "properties", "space"), "rgb-space"),
    (("properties", "color", "properties", "observer"), "observer"),
    (("properties", "color", "properties", "extrapolate"), "extrapolation"),
    (("$defs", "upsampling"), "upsample-method"),
    (("$defs", "light", "properties", "type"), "light"),
    (("$defs", "texture", "properties", "wrap"), "texture-wrap"),
    (("$defs", "texture", "properties", "filter"), "texture-filter"),
    (("$defs", "texture", "properties", "out_of_range"), "texture-out-of-range"),
    (("$defs", "texture", "properties", "rgb"), "spectral-texture-rgb"),
    (("$defs", "number_texture", "properties", "filter"), "texture-filter"),
)


def vocabulary_enums(binary):
    listing = {v["name"]: v for v in json.loads(run_list(binary, "--json"))}
    out = {}
    for path, name in SCHEMA_ENUMS:
        out[path] = [s for t in listing[name]["terms"] for s in [t["name"], *t["aliases"]]]
    return out


def set_enums(schema, enums):
    """Sets each path's enum; True when one changed."""
    changed = False
    for path, values in enums.items():
        node = schema
        for key in path:
            node = node[key]
        if node.get("enum") != values:
            node["enum"] = values
            changed = True
    return changed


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
    sections = (("scene-format.md", "materials", lambda: run(binary, "markdown")),
                ("cli.md", "parameters", lambda: run(binary, "markdown-params")),
                ("vocabularies.md", "vocabularies", lambda: run_list(binary, "--markdown")))
    for name, marker, generate in sections:
        path = f"{docs}/{name}"
        old = open(path, encoding="utf-8").read()
        new = replace_between(old, marker, generate(), path)
        if new != old:
            changed.append(path)
            if not check:
                open(path, "w", encoding="utf-8").write(new)
    path = f"{docs}/scene.schema.json"
    schema = json.load(open(path, encoding="utf-8"))
    generated = json.loads(run(binary, "schema"))
    # The light definition from the light types' registry (keys, ranges, what each type needs).
    generated["light"] = json.loads(subprocess.run([binary, "light", "list", "--schema"], check=True,
                                                   capture_output=True, text=True).stdout)
    stale = any(schema["$defs"].get(k) != v for k, v in generated.items())
    schema["$defs"].update(generated)
    stale = set_enums(schema, vocabulary_enums(binary)) or stale
    if stale:
        changed.append(path)
        if not check:
            open(path, "w", encoding="utf-8").write(compact(schema) + "\n")
    if changed and check:
        print("out of date with the BRDF registry or the vocabularies (run `make docs-registry`):", ", ".join(changed))
        return 1
    if changed:
        print("rewrote", ", ".join(changed))
    return 0


if __name__ == "__main__":
    sys.exit(main())
