#!/usr/bin/env python3
"""Validates scene files against docs/scene.schema.json (JSON Schema 2020-12).

Usage: validate_scene.py SCHEMA [--invalid] SCENE...
Exit 0 when every scene validates (or, with --invalid, when every scene is rejected)."""
import json
import sys

import jsonschema

schema = json.load(open(sys.argv[1]))
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
expect_invalid = sys.argv[2] == "--invalid"
status = 0
for path in sys.argv[3 if expect_invalid else 2:]:
    errors = list(validator.iter_errors(json.load(open(path))))
    if expect_invalid and not errors:
        print(f"{path}: accepted by the schema but should be rejected")
        status = 1
    if not expect_invalid and errors:
        for e in errors[:5]:
            print(f"{path}: {'/'.join(str(p) for p in e.absolute_path)}: {e.message}")
        status = 1
sys.exit(status)
