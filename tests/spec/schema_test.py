#!/usr/bin/env python3
"""The JSON Schemas against an independent validator (python3-jsonschema, Draft 7) and YAML
parser (PyYAML): the committed schemas/ are what `magpend schema` generates now; every shipped
spec validates; specs the reader refuses for their keys, types, bounds or choices violate the
schema too; and every shipped spec with one unknown key added anywhere in it does.

    tests/spec/schema_test.py MAGPEND SOURCE_DIR WORK_DIR
"""
import copy
import filecmp
import glob
import json
import os
import subprocess
import sys

import jsonschema
import yaml

magpend, src, work = sys.argv[1:4]
failures = []

# 1. No drift: the committed schemas are the generated ones.
os.makedirs(work, exist_ok=True)
subprocess.run([magpend, "schema", "--out", work], check=True, stdout=subprocess.DEVNULL)
for name in ("spec.schema.json", "result.schema.json", "manifest.schema.json"):
    if not filecmp.cmp(os.path.join(work, name), os.path.join(src, "schemas", name), shallow=False):
        failures.append(f"schemas/{name} is not what `magpend schema` writes now: run "
                        f"`build/magpend schema --out schemas`")

schema = json.load(open(os.path.join(src, "schemas", "spec.schema.json"), encoding="utf-8"))
jsonschema.Draft7Validator.check_schema(schema)
v = jsonschema.Draft7Validator(schema)

# 2. Every shipped spec validates, and starts with the editors' schema comment.
specs = sorted(glob.glob(os.path.join(src, "experiments", "*.yaml")))
assert len(specs) > 100, specs
for f in specs:
    text = open(f, encoding="utf-8").read()
    if not text.startswith("# yaml-language-server: $schema=../schemas/spec.schema.json\n"):
        failures.append(f"{f}: does not start with the yaml-language-server schema comment")
    for e in v.iter_errors(yaml.safe_load(text)):
        failures.append(f"{f}: {'.'.join(map(str, e.absolute_path))}: {e.message}")

# 3. What the reader refuses for a key, a type, a bound or a choice, the schema refuses.
refused = ["unknown_top_key", "unknown_key_typo", "unknown_analysis_kind", "model_3",
           "range_alpha_too_big", "range_dpi", "range_rtol", "range_frequency_zero",
           "int_count_fraction", "int_runs_negative", "int_supersample_9", "empty_free",
           "empty_tables", "null_drive", "null_analysis", "yaml_list_for_map",
           "yaml_map_for_number", "logs_lvm_unit_bogus", "cost_limit_unknown_key", "id_missing"]
for name in refused:
    f = os.path.join(src, "tests", "corpus", "specs", name + ".yaml")
    if not list(v.iter_errors(yaml.safe_load(open(f, encoding="utf-8")))):
        failures.append(f"{f}: the reader refuses it, the schema accepts it")


# 4. One unknown key added to any mapping of a shipped spec is a violation.
def mappings(node, path=()):
    if isinstance(node, dict):
        yield path, node
        for k, x in node.items():
            yield from mappings(x, path + (k,))
    elif isinstance(node, list):
        for i, x in enumerate(node):
            yield from mappings(x, path + (i,))


checked = 0
for f in specs:
    doc = yaml.safe_load(open(f, encoding="utf-8"))
    for path, _ in list(mappings(doc)):
        bad = copy.deepcopy(doc)
        target = bad
        for p in path:
            target = target[p]
        target["no_such_key"] = 1
        checked += 1
        if not list(v.iter_errors(bad)):
            failures.append(f"{f}: an unknown key at {'.'.join(map(str, path)) or '(top)'} is "
                            f"accepted")
for m in failures:
    print("FAIL:", m)
print(f"{len(specs)} specs valid, {len(refused)} refused specs refused, {checked} specs with an "
      f"unknown key refused" if not failures else f"{len(failures)} failures")
sys.exit(1 if failures else 0)
