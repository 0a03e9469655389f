#!/usr/bin/python3
"""Checks docs/scene.schema.json (docs/design.md §11, §13) against the scene loader.

Every shipped scene (examples/scenes/*.json) and every file in tests/schema/good must be valid;
every file in tests/schema/bad must be invalid. With --tool LANECAST, the loader must reject each
bad file too: `lanecast render --scene BAD -o OUT` exits with status 2, one line on stderr, and
writes no OUT. Run with Debian's /usr/bin/python3 (python3-jsonschema).
Usage: check_scene_schema.py ROOT [--tool PATH]
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile

import jsonschema


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("root", help="the lanecast source directory")
    parser.add_argument("--tool", help="the built lanecast binary")
    args = parser.parse_args()
    with open(os.path.join(args.root, "docs", "scene.schema.json")) as f:
        schema = json.load(f)
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    problems = []

    def files(*parts):
        found = sorted(glob.glob(os.path.join(args.root, *parts)))
        if not found:
            problems.append(f"no files match {os.path.join(*parts)}")
        return found

    def errors(path):
        with open(path) as f:
            return list(validator.iter_errors(json.load(f)))

    good = files("examples", "scenes", "*.json") + files("tests", "schema", "good", "*.json")
    for path in good:
        for e in errors(path):
            problems.append(f"{path}: should be valid: {'/'.join(map(str, e.absolute_path))}: {e.message}")
    bad = files("tests", "schema", "bad", "*.json")
    for path in bad:
        if not errors(path):
            problems.append(f"{path}: the schema accepts it, the loader rejects it")
        if args.tool:
            with tempfile.TemporaryDirectory() as work:
                out = os.path.join(work, "out.png")
                run = subprocess.run([args.tool, "render", "--scene", path, "-o", out],
                                     capture_output=True, text=True, timeout=60)
                if run.returncode != 2 or run.stderr.count("\n") != 1 or os.path.exists(out):
                    problems.append(f"{path}: lanecast should reject it with status 2 and one line, "
                                    f"got status {run.returncode}: {run.stderr.strip()!r}")
    for p in problems:
        print(p, file=sys.stderr)
    print(f"scene schema: {len(good)} valid files, {len(bad)} invalid files checked"
          + (" (and rejected by the loader)" if args.tool else "") + (", FAILED" if problems else ""))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
