#!/usr/bin/python3
"""Validates JSON documents against a JSON Schema (Debian's python3-jsonschema).
usage: check_schema.py [--expect-invalid] SCHEMA FILE...
With --expect-invalid it succeeds only if every file has schema violations."""
import json
import sys

import jsonschema

args = sys.argv[1:]
expect_invalid = args[:1] == ["--expect-invalid"]
if expect_invalid:
    args = args[1:]
schema = json.load(open(args[0]))
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
failed = 0
for path in args[1:]:
    errors = sorted(validator.iter_errors(json.load(open(path))), key=lambda e: list(e.path))
    for e in errors:
        print(f"{path}: {'/'.join(map(str, e.path)) or '(root)'}: {e.message}")
    failed += bool(errors)
    if not errors:
        print(f"{path}: valid")
if expect_invalid:
    sys.exit(0 if failed == len(args) - 1 else 1)
sys.exit(1 if failed else 0)
