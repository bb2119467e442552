#!/usr/bin/env python3
"""Checks chute's JSON outputs against docs/chute-output.schema.json (docs/json.md).

    check_json_schema.py SCHEMA FILE_OR_FOLDER... [--expect COMMAND...]

Every *.json written by a command (any file whose top level has "command") under the folders,
and every file named, must validate against the schema; besides the schema, every unit a
quantity carries must be an SI symbol of core/units (or one of the few units outside its table
that docs/json.md lists), and no number may be NaN or infinite. With --expect, each named command
must have been seen at least once, so a test cannot pass by finding nothing.
"""
import json
import pathlib
import sys

import jsonschema

SI_UNITS = {"m", "m^2", "kg", "s", "m/s", "m/s^2", "kg/m^3", "Pa", "N", "kg/s", "rad", "-",
            "N/m", "Pa s", "rad/s", "kg/m^2", "J"}
# Units outside core/units' table, kept as given (docs/json.md "Units").
OTHER_UNITS = {"stations", "m^2/s^2", "1/s", "J/m^2", "particles", "count", "Pa/m", "m^3",
               "kg/(m s)"}


def no_constant(token):
    raise ValueError(f"non-finite number {token}")


def units_in(value, path, bad):
    if isinstance(value, dict):
        if "unit" in value and "value" in value and isinstance(value["unit"], str):
            u = value["unit"]
            if u not in SI_UNITS and u not in OTHER_UNITS:
                bad.append(f"{path}: unit '{u}' is not SI")
        for k, v in value.items():
            units_in(v, f"{path}/{k}", bad)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            units_in(v, f"{path}[{i}]", bad)


def self_test(schema_path):
    """The checker must refuse what docs/json.md forbids: prose keys, numbers as text, display
    units, NaN, and a key no schema documents."""
    schema = json.loads(pathlib.Path(schema_path).read_text())
    validator = jsonschema.Draft202012Validator(schema)
    good = {"command": "trajectory", "case_file": "c.yaml", "case_name": "c", "warnings": [],
            "tables": {"summary": {"title": "t", "rows": [
                {"quantity": "exit speed", "value": {"value": 5.9, "unit": "m/s",
                                                      "provenance": "PUB-R"}}]}},
            "discharge": {"centroid_speed": {"value": 4.6, "unit": "m/s", "provenance": "STD",
                                             "symbol": "V_d", "quantity": "centroid speed"}}}
    assert not list(validator.iter_errors(good)), list(validator.iter_errors(good))
    bad_cases = {
        "prose key": lambda d: d["discharge"].update({"discharge speed": d["discharge"][
            "centroid_speed"]}),
        "number as text": lambda d: d["tables"]["summary"]["rows"][0].update({"value": "5.9 m/s"}),
        "undocumented key": lambda d: d.update({"extra": 1}),
        "unknown provenance": lambda d: d["discharge"]["centroid_speed"].update(
            {"provenance": "GUESS"}),
    }
    for name, spoil in bad_cases.items():
        doc = json.loads(json.dumps(good))
        spoil(doc)
        if not list(validator.iter_errors(doc)):
            print(f"FAIL self-test: the schema accepts a document with a {name}")
            return 1
    bad = []
    units_in({"x": {"value": 38.7, "unit": "deg"}}, "", bad)
    if not bad:
        print("FAIL self-test: a quantity in deg passed the SI check")
        return 1
    try:
        json.loads('{"value": NaN}', parse_constant=no_constant)
        print("FAIL self-test: NaN was read")
        return 1
    except ValueError:
        pass
    print(f"self-test: the schema refuses {len(bad_cases)} spoiled documents, deg and NaN")
    return 0


def main(argv):
    args = argv[1:]
    if args and args[0] == "--self-test":
        return self_test(args[1])
    expect = []
    if "--expect" in args:
        i = args.index("--expect")
        expect, args = args[i + 1:], args[:i]
    schema = json.loads(pathlib.Path(args[0]).read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    files = []
    for a in args[1:]:
        p = pathlib.Path(a)
        files += sorted(p.rglob("*.json")) if p.is_dir() else [p]
    seen, failures, checked = {}, [], 0
    for f in files:
        try:
            doc = json.loads(f.read_text(), parse_constant=no_constant)
        except ValueError as e:
            failures.append(f"{f}: not valid JSON ({e})")
            continue
        if not isinstance(doc, dict) or "command" not in doc:
            continue  # not a command's report (a calibrated-materials provenance file, ...)
        checked += 1
        seen[doc["command"]] = seen.get(doc["command"], 0) + 1
        errors = sorted(validator.iter_errors(doc), key=lambda e: list(e.absolute_path))
        for e in errors[:10]:
            where = "/".join(str(p) for p in e.absolute_path) or "(top level)"
            failures.append(f"{f}: {where}: {e.message[:300]}")
        bad = []
        units_in(doc, "", bad)
        failures += [f"{f}: {b}" for b in bad[:10]]
    for c in expect:
        if c not in seen:
            failures.append(f"no output of '{c}' was found under {' '.join(args[1:])}")
    for line in failures:
        print("FAIL", line)
    print(f"checked {checked} report(s): " +
          ", ".join(f"{c} {n}" for c, n in sorted(seen.items())))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
