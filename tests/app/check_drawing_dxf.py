#!/usr/bin/env python3
"""Reads the chute.dxf that `chute design` writes for examples 05 (hood and spoon) and 07 (impact
plate and spoon) with ezdxf (Debian's python3-ezdxf, installed by scripts/setup), an independent
DXF reader, and checks:

- ezdxf's audit finds no error;
- the drawing is in millimetres ($INSUNITS = 4);
- every part has its layer with entities on it (PULLEY, BELT, HOOD or IMPACT_PLATE, SPOON, their
  LINER_ layers, SIDE_WALL, HEAD_BOX, STREAM, DIMENSIONS, TITLE);
- the DIMENSION entities: 5 linear, 3 radius (2 with a plate) and 2 angular, each with its block
  holding lines, arrowheads and the text of its own measurement;
- the measurements ezdxf takes from the definition points equal the design's numbers in
  design.json (hood and spoon radius, lip position, the plate slope or hood lip and spoon lip
  angles) and the case's receiving belt elevation (the drop) within 0.5 mm and 0.05 deg;
- the title block names the drawing and its scale.

usage: check_drawing_dxf.py CHUTE SOURCE_DIR OUT_DIR; exits 77 (skipped) without ezdxf.
"""

import json
import math
import re
import subprocess
import sys
from pathlib import Path

try:
    import ezdxf
except ImportError:
    print("ezdxf is not installed (Debian: python3-ezdxf, see scripts/setup): skipped")
    sys.exit(77)
import yaml

MM_TOL, DEG_TOL = 0.5, 0.05
failures = []


def check(ok, message):
    if not ok:
        failures.append(message)
        print("FAIL:", message)


def design_value(design, names, symbol):
    """A design quantity [SI] from design.json by its key (the machine key or the prose name of
    earlier versions, compared as snake_case) or, failing that, its symbol."""
    norm = lambda s: re.sub(r"[^a-z0-9]+", "_", s.lower()).strip("_")
    wanted = {norm(n) for n in names}
    for key, entry in design.items():
        if not isinstance(entry, dict):
            continue
        if norm(key) in wanted or entry.get("symbol") == symbol:
            return float(entry["value"])
    raise KeyError(f"design.json has none of {names} (symbol {symbol})")


def length_in_m(text):
    value, unit = str(text).split()
    return float(value) * {"m": 1.0, "mm": 1e-3}[unit]


def near(values, target, tol):
    return any(abs(v - target) <= tol for v in values)


def check_example(chute, source, out, example, plate):
    case = source / "examples" / example / "case.yaml"
    folder = out / example
    run = subprocess.run([chute, "design", str(case), "-o", str(folder)], capture_output=True,
                         text=True)
    check(run.returncode == 0, f"{example}: chute design exit {run.returncode}: {run.stderr}")
    if run.returncode != 0:
        return
    design = json.loads((folder / "design.json").read_text())["design"]
    belt_y = length_in_m(yaml.safe_load(case.read_text())["receiving_belt"]["elevation"])

    doc = ezdxf.readfile(folder / "chute.dxf")
    auditor = doc.audit()
    for e in auditor.errors:
        print(" audit error:", e)
    check(not auditor.has_errors, f"{example}: ezdxf audit found {len(auditor.errors)} errors")
    check(doc.header.get("$INSUNITS") == 4 and doc.units == 4,
          f"{example}: $INSUNITS is {doc.header.get('$INSUNITS')}, not 4 (mm)")

    msp = doc.modelspace()
    deflector = "IMPACT_PLATE" if plate else "HOOD"
    layers = ["PULLEY", "BELT", deflector, "SPOON", "LINER_" + deflector, "LINER_SPOON",
              "SIDE_WALL", "HEAD_BOX", "STREAM", "DIMENSIONS", "TITLE"]
    for layer in layers:
        check(doc.layers.has_entry(layer), f"{example}: no layer {layer}")
        check(len(msp.query(f'*[layer=="{layer}"]')) > 0, f"{example}: nothing on layer {layer}")
    check(not doc.layers.has_entry("IMPACT_PLATE" if not plate else "HOOD"),
          f"{example}: the other deflector's layer is present")

    dims = msp.query("DIMENSION")
    kinds = {}
    measured = {}
    for d in dims:
        kind = d.dimtype
        kinds[kind] = kinds.get(kind, 0) + 1
        m = d.get_measurement()
        measured.setdefault(kind, []).append(m)
        block = doc.blocks.get(d.dxf.geometry)
        check(block is not None, f"{example}: dimension block {d.dxf.geometry} is missing")
        if block is None:
            continue
        types = [e.dxftype() for e in block]
        check("LINE" in types and "SOLID" in types and "TEXT" in types,
              f"{example}: block {d.dxf.geometry} lacks lines, arrowheads or text: {types}")
        texts = [e.dxf.text for e in block if e.dxftype() == "TEXT"]
        shown = float(re.search(r"[0-9.]+", texts[0]).group()) if texts else math.nan
        tol = 0.05 if kind == 5 else 0.5
        check(abs(shown - m) <= tol,
              f"{example}: dimension {d.dxf.geometry} writes {texts} but measures {m:.3f}")
    # ezdxf's dimtype: 0 linear, 4 radius, 5 angular from 3 points.
    expected = {0: 5, 4: 2 if plate else 3, 5: 2}
    check(kinds == expected, f"{example}: DIMENSION kinds {kinds}, expected {expected}")

    linear, radii, angles = measured.get(0, []), measured.get(4, []), measured.get(5, [])
    spoon_r = design_value(design, ["spoon radius"], "R_2")
    check(near(radii, 1e3 * spoon_r, MM_TOL), f"{example}: no radius {1e3 * spoon_r:.1f} in {radii}")
    if not plate:
        hood_r = design_value(design, ["hood radius"], "R_1")
        check(near(radii, 1e3 * hood_r, MM_TOL),
              f"{example}: no hood radius {1e3 * hood_r:.1f} in {radii}")
    check(near(linear, -1e3 * belt_y, MM_TOL),
          f"{example}: no drop {-1e3 * belt_y:.1f} mm in {linear}")
    x_lip = design_value(design, ["spoon_lip_x", "spoon lip, ahead of the pulley centre"], "x_lip")
    y_lip = design_value(design, ["spoon_lip_y", "spoon lip height below the pulley centre"], "y_lip")
    check(near(linear, 1e3 * x_lip, MM_TOL), f"{example}: no x_lip {1e3 * x_lip:.1f} in {linear}")
    check(near(linear, 1e3 * abs(y_lip), MM_TOL),
          f"{example}: no y_lip {1e3 * abs(y_lip):.1f} in {linear}")
    beta = math.degrees(design_value(design, ["spoon lip slope"], "beta_exit"))
    check(near(angles, beta, DEG_TOL), f"{example}: no spoon lip angle {beta:.2f} in {angles}")
    upper = math.degrees(design_value(design, ["impact_plate_slope", "impact plate slope"], "psi_p") if plate else
                         design_value(design, ["hood_lip_slope", "hood lip slope"], "psi_2"))
    check(near(angles, upper, DEG_TOL), f"{example}: no {deflector} angle {upper:.2f} in {angles}")

    title = [e.dxf.text for e in msp.query('TEXT[layer=="TITLE"]')]
    check("HEAD CHUTE: SIDE ELEVATION" in title, f"{example}: no drawing title in {title}")
    check(any(re.fullmatch(r"1:\d+", t) for t in title), f"{example}: no scale in {title}")
    print(f"{example}: audit clean, mm, {len(dims)} dimensions {kinds}, radii {radii}")


def main():
    chute, source, out = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    out.mkdir(parents=True, exist_ok=True)
    check_example(chute, source, out, "05_head_chute_design", plate=False)
    check_example(chute, source, out, "07_impact_plate_head_chute", plate=True)
    if failures:
        print(f"{len(failures)} failures")
        sys.exit(1)


if __name__ == "__main__":
    main()
