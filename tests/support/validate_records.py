#!/usr/bin/env python3
"""Validates trial records against docs/schema/trial_record.schema.json.

validate_records.py SCHEMA FILE...: a .json file holds one record, a .jsonl
file one record per line. Prints one line per invalid record; exit 1 if any.
"""
import json
import sys

import jsonschema


def records(path):
    with open(path) as f:
        if path.endswith(".jsonl"):
            for number, line in enumerate(f, 1):
                if line.strip():
                    yield f"{path}:{number}", json.loads(line)
        else:
            yield path, json.load(f)


def main():
    schema = json.load(open(sys.argv[1]))
    validator = jsonschema.Draft202012Validator(schema)
    bad = 0
    for path in sys.argv[2:]:
        for where, record in records(path):
            for error in validator.iter_errors(record):
                print(f"{where}: {'/'.join(map(str, error.path))}: {error.message}")
                bad += 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
