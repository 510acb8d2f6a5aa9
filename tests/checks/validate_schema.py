#!/usr/bin/env python3
"""Every mechanism file shipped (mechanisms/*, tests/data/*) validates against the
JSON Schema; and the schema is not vacuous: files of mechanisms/invalid/ whose
fault is structural must fail it."""
import json
import pathlib
import sys

import jsonschema
import yaml

schema = json.loads(pathlib.Path(sys.argv[1]).read_text())
root = pathlib.Path(sys.argv[2])
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)


def load(path):
    text = path.read_text()
    return json.loads(text) if path.suffix == ".json" else yaml.safe_load(text)


failures = 0
good = sorted(p for d in ("mechanisms", "tests/data") for p in (root / d).glob("*")
              if p.suffix in (".yaml", ".yml", ".json"))
for path in good:
    errors = list(validator.iter_errors(load(path)))
    for e in errors:
        print(f"{path.relative_to(root)}: {'/'.join(map(str, e.path))}: {e.message}")
    failures += bool(errors)
structural = ["unknown_key", "missing_version", "wrong_version", "wrong_units", "wrong_type",
              "too_few_struts", "active_compound", "unknown_joint_type", "invalid_name",
              "both_hexapod_and_chains", "unknown_task", "json_unknown_key", "wrong_vector",
              "reliability_negative_rate", "reliability_torque_on_passive", "reliability_mission_time_zero"]
for name in structural:
    path = next(p for p in (root / "mechanisms/invalid").glob(name + ".*") if p.suffix in (".yaml", ".json"))
    if validator.is_valid(load(path)):
        print(f"{path.relative_to(root)}: expected to fail the schema, but it validates")
        failures += 1
print(f"{len(good)} valid files checked, {len(structural)} invalid ones rejected, {failures} failure(s)")
sys.exit(1 if failures else 0)
