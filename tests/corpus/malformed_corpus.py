#!/usr/bin/env python3
"""The malformed-input corpus (issue 17): mutations of the shipped examples, each run through the
subcommand that reads it, judged as a user would judge the answer.

Every numeric value of a case file (and of the library files it includes) is negated, zeroed, set
to NaN, inf, 1e300 and 1e-300, given an unknown unit, a unit of the wrong dimension or none; every
key is deleted and misspelt; every file is truncated, emptied and replaced by binary bytes. An
imported STL mesh is forged (coordinates NaN, inf or huge, facets cut short, a binary file whose
triangle count disagrees with its size), and a DEM checkpoint given to `--restart` is truncated,
emptied, has a byte flipped, or is forged with a valid checksum (forge_checkpoint.py: an
impossible radius, mass, position, species, count, duplicate id or time). Each
mutated case runs in a scratch copy of the examples with `-o` into a fresh folder and a time limit,
and is classed:

  crash             killed by a signal (exit >= 128) or a sanitizer report on stderr
  hang              still running at the time limit
  wrongly accepted  exit 0 (or 3, "no solution") for a mutation no valid case contains (NaN, inf,
                    an unknown unit, a wrong dimension, no unit, a misspelt key, an empty or binary
                    file, a huge value, a negative magnitude)
  partial output    refused, but files were left in the -o folder
  unclear           exit 1 (internal error), or exit 2 without exactly one `error:` line naming the
                    file and the key: the message's key path is the key, a mapping holding it (two
                    levels deep at least, through the same list items), a key inside it or a
                    sibling (names_key)
  clear             exit 2 with that one line
  accepted          exit 0 or 3 for a mutation a valid case may contain (zero, 1e-300, a deleted
                    optional key, a truncation that still parses, a negative coordinate)

The suite samples the corpus (seeded) to stay within about a minute; `--all` runs every case.
Exit status 0 when there are no crashes, hangs, wrongly accepted cases or partial outputs and at
least 99 % of the refusals are clear (the goal of issue 17); 1 otherwise; 77 when PyYAML is
missing (ctest skips).

Usage: malformed_corpus.py CHUTE REPO_ROOT SCRATCH [--cases N] [--seed S] [--all] [--jobs J]
                           [--timeout SECONDS] [--report FILE]
"""

import argparse
import concurrent.futures
import json
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cases", "dem"))
from forge_checkpoint import forge  # noqa: E402  (the forged-checkpoint test's own forger)

try:
    import yaml
except ImportError:  # python3-yaml (scripts/setup) is not installed
    print("skipped: PyYAML is not installed (Debian package python3-yaml)")
    sys.exit(77)

# The examples and the subcommand each one is read by: (name, command, case file, weight). The
# weight is the share of the sampled cases a target gets (the slow ones fewer). "{tree}" in a
# command stands for the scratch copy the case runs in. Every command checks every section of the
# case, also those it does not use (chute liner-angle the design and receiving belt).
RESTART_CASE = "tests/cases/dem/restart/longer.yaml"
RESTART_FILE = "tests/cases/dem/restart/checkpoint.bin"
TARGETS = [
    ("01", ["material"], "examples/01_ucid_characterisation/case.yaml", 1.0),
    ("02", ["material"], "examples/02_lcid_characterisation/case.yaml", 0.7),
    ("03", ["material"], "examples/03_three_ores/case.yaml", 0.7),
    ("04", ["liner-angle"], "examples/04_critical_liner_angle/case.yaml", 1.0),
    ("05", ["design"], "examples/05_head_chute_design/case.yaml", 1.0),
    ("05t", ["trajectory"], "examples/05_head_chute_design/case.yaml", 0.6),
    ("06", ["export", "liggghts"], "examples/06_dem_sticky_liner/case.yaml", 1.0),
    ("07", ["design"], "examples/07_impact_plate_head_chute/case.yaml", 0.6),
    ("08", ["liner-angle"], "examples/08_design_under_uncertainty/case.yaml", 0.4),
    # The dem corpus's base case (20 spheres for 10 ms): `chute simulate` itself, in a second.
    ("dem", ["simulate"], "tests/cases/dem/malformed_dem_base.yaml", 1.0),
    # The designed chute meshed coarse, a mesh imported from an STL file (the STL forged too), the
    # quick verification, and a restart from a (forged) checkpoint of the dem case.
    ("mesh", ["mesh"], "tests/cases/mesh/head_chute_coarse.yaml", 0.4),
    ("import", ["mesh"], "tests/cases/mesh/import_plate.yaml", 0.5),
    ("verify", ["verify", "--quick"], "examples/05_head_chute_design/case.yaml", 0.25),
    ("restart", ["simulate", "--restart", "{tree}/" + RESTART_FILE], RESTART_CASE, 0.5),
]
# Binary or non-YAML files a target reads, mutated by their own rules (stl_mutations,
# checkpoint_mutations) instead of as case files.
EXTRA_FILES = {"import": [("tests/cases/mesh/plate.stl", "stl")],
               "restart": [(RESTART_FILE, "checkpoint")]}
# Only these targets' case files are mutated as YAML (restart's case is the dem target's own).
YAML_MUTATED = {name for name, _, _, _ in TARGETS} - {"restart"}

# Keys whose values may be negative in a valid case: coordinates, directions, signed velocities and
# angles, elevations. A negated value of any other key is a negative magnitude and must be refused.
SIGNED_KEYS = {
    "min", "max", "centre", "point", "normal", "gravity", "velocity", "half_u", "half_v", "axis",
    "axis_point", "angular_velocity", "belt_velocity", "elevation", "inclination", "loading_zone",
    "offset", "position", "origin", "x", "y", "z",
}
# Keys without an upper bound by nature: a huge value is still a valid case. An output interval
# longer than the run means "once" (the t = 0 row or snapshot) or "never" (progress lines), as
# leaving a checkpoint interval out does; the LIGGGHTS export clamps them the same way.
UNBOUNDED_KEYS = {"end_time@streams", "series_interval@output", "vtk_interval@output",
                  "progress_interval@output", "checkpoint_interval@output"}

NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)(\s+(\S.*))?$")
SANITIZER = re.compile(r"AddressSanitizer|UndefinedBehaviorSanitizer|LeakSanitizer|runtime error:")


def path_text(path):
    out = ""
    for p in path:
        if isinstance(p, int):
            out += f"[{p}]"
        else:
            out += ("." if out else "") + p
    return out


def leaf_key(path):
    for p in reversed(path):
        if not isinstance(p, int):
            return p
    return ""


class Mutation:
    def __init__(self, target, file_rel, kind, path, new_text, must_refuse, detail=""):
        self.target = target
        self.file_rel = file_rel
        self.kind = kind
        self.path = path
        self.new_text = new_text
        self.must_refuse = must_refuse
        self.detail = detail

    def label(self):
        where = path_text(self.path) if self.path is not None else "(file)"
        return f"{self.target} {self.file_rel} {where} {self.kind}{self.detail}"


def walk(node, path, out, include_values):
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            if k.value == "include":
                include_values.append((v.value, path))
                continue
            p = path + [k.value]
            out.append(("key", k, v, p, node.flow_style))
            walk(v, p, out, include_values)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            walk(item, path + [i], out, include_values)
    elif isinstance(node, yaml.ScalarNode):
        out.append(("scalar", node, None, path, None))


def wrong_dimension(unit):
    """A unit of another dimension: a length for a mass, a mass otherwise."""
    return "m" if unit in ("mg", "g", "kg", "t") else "kg"


def misspelt(key, rng):
    if len(key) < 3:
        return key + "x"
    k = rng.randrange(1, len(key) - 1)
    swapped = key[:k] + key[k + 1] + key[k] + key[k + 2:]
    return swapped if swapped != key else key[:k] + key[k + 1:]


def delete_span(text, key_node, value_node, flow):
    """The text without the key and its value (and a comma or the line it stood on)."""
    start, end = key_node.start_mark.index, value_node.end_mark.index
    # A block collection ends where the next token starts (the next key's line): back to the
    # value's last character.
    end = len(text[:end].rstrip())
    if flow:
        after = re.match(r"\s*,\s*", text[end:])
        if after:
            return text[:start] + text[end + after.end():]
        before = re.search(r",\s*$", text[:start])
        if before:
            return text[: before.start()] + text[end:]
        return text[:start] + text[end:]
    line_start = text.rfind("\n", 0, start) + 1
    line_end = text.find("\n", end)
    line_end = len(text) if line_end < 0 else line_end + 1
    prefix = text[line_start:start]
    if prefix.strip().startswith("-"):
        # The first key of a list item: keep the dash, so the item's other keys stay its own.
        return text[:start] + "\n" + text[line_end:] if text[line_end:] else text[:start]
    return text[:line_start] + text[line_end:]


def file_mutations(target, file_rel, text, rng):
    muts = []
    raw = text.encode()
    cut = rng.randrange(1, max(2, len(raw) - 1))
    muts.append(Mutation(target, file_rel, "truncated", None, raw[:cut], False, f"@{cut}"))
    muts.append(Mutation(target, file_rel, "truncated_half", None, raw[: len(raw) // 2], False))
    muts.append(Mutation(target, file_rel, "empty", None, b"", True))
    binary = bytes(rng.randrange(256) for _ in range(512))
    muts.append(Mutation(target, file_rel, "binary", None, b"\x89PNG\r\n\x1a\n\x00" + binary, True))
    return muts


def stl_mutations(target, file_rel, text, rng):
    """Forged STL files: each vertex coordinate NaN, inf or 1e300 in turn (a sample), a facet cut
    short, the end missing, and binary files with a triangle count that disagrees with the size or
    NaN coordinates."""
    muts = []
    lines = text.splitlines(keepends=True)
    vertex_lines = [k for k, line in enumerate(lines) if line.strip().startswith("vertex")]
    for value in ("nan", "inf", "-inf", "1e300"):
        k = rng.choice(vertex_lines)
        parts = lines[k].split()
        parts[1 + rng.randrange(3)] = value
        forged = lines[:k] + [" ".join(parts) + "\n"] + lines[k + 1:]
        muts.append(Mutation(target, file_rel, "stl_coordinate", None, "".join(forged).encode(),
                             True, f" ({value} at line {k + 1})"))
    k = vertex_lines[len(vertex_lines) // 2]
    muts.append(Mutation(target, file_rel, "stl_facet_cut", None,
                         "".join(lines[:k] + lines[k + 1:]).encode(), True))
    muts.append(Mutation(target, file_rel, "stl_no_end", None,
                         "".join(line for line in lines if not line.startswith("endsolid")).encode(),
                         True))
    triangles = []
    for k in range(0, len(vertex_lines) - 2, 3):
        triangles.append([[float(x) for x in lines[vertex_lines[k + j]].split()[1:4]]
                          for j in range(3)])

    def binary(tris, count):
        out = b"binary STL forged by the malformed corpus".ljust(80, b" ")
        out += struct.pack("<I", count)
        for t in tris:
            out += struct.pack("<3f", 0.0, 0.0, 1.0)
            for v in t:
                out += struct.pack("<3f", *v)
            out += struct.pack("<H", 0)
        return out

    muts.append(Mutation(target, file_rel, "stl_binary_count", None,
                         binary(triangles, len(triangles) + 5), True, " (count too high)"))
    muts.append(Mutation(target, file_rel, "stl_binary_count", None,
                         binary(triangles, 0xFFFFFFFF), True, " (count 2^32 - 1)"))
    nan_tris = [list(map(list, t)) for t in triangles]
    nan_tris[0][1][2] = float("nan")
    muts.append(Mutation(target, file_rel, "stl_binary_nan", None,
                         binary(nan_tris, len(nan_tris)), True))
    muts.append(Mutation(target, file_rel, "empty", None, b"", True))
    return muts


def checkpoint_mutations(target, file_rel, data, rng):
    """A checkpoint truncated, emptied, with a byte flipped (the frame's checksum refuses those),
    and forged with a valid checksum (forge_checkpoint.py: only the validation of the restored
    state can refuse those)."""
    muts = []
    cut = rng.randrange(1, len(data) - 1)
    muts.append(Mutation(target, file_rel, "truncated", None, data[:cut], True, f"@{cut}"))
    muts.append(Mutation(target, file_rel, "empty", None, b"", True))
    for _ in range(3):
        at = rng.randrange(len(data))
        flipped = bytearray(data)
        flipped[at] ^= 1 << rng.randrange(8)
        muts.append(Mutation(target, file_rel, "byte_flipped", None, bytes(flipped), True,
                             f"@{at}"))
    for field, value in [("radius", "1.0"), ("radius", "nan"), ("radius", "-0.005"),
                         ("radius", "0"), ("mass", "0"), ("mass", "inf"), ("position", "nan"),
                         ("position", "1e300"), ("species", "99"), ("duplicate_id", "0"),
                         ("count", "1000000000000000000"), ("time", "0.00997")]:
        muts.append(Mutation(target, file_rel, "forged", None, forge(data, field, value), True,
                             f" ({field} = {value})"))
    return muts


def case_mutations(target, file_rel, text, rng, root_path):
    """Every mutation of one YAML file whose root stands at `root_path` of the case (an included
    file's at its include), and the files it includes (relative to it) with their paths."""
    root = yaml.compose(text)
    nodes, includes = [], []
    walk(root, list(root_path), nodes, includes)
    muts = []
    for kind, a, b, path, flow in nodes:
        if kind == "scalar":
            node = a
            if node.style is not None:  # quoted text
                continue
            m = NUMBER.match(node.value)
            if not m:
                continue
            number, unit = m.group(1), m.group(3) or ""
            leaf = leaf_key(path)
            parent = next((p for p in reversed(path[:-1]) if isinstance(p, str)), "")
            signed = leaf in SIGNED_KEYS or parent in SIGNED_KEYS
            unbounded = f"{leaf}@{parent}" in UNBOUNDED_KEYS
            s, e = node.start_mark.index, node.end_mark.index

            def put(value, kind_, must):
                muts.append(Mutation(target, file_rel, kind_, path, (text[:s] + value + text[e:]).encode(),
                                     must, f" ({value!r})"))

            u = (" " + unit) if unit else ""
            negated = number[1:] if number.startswith("-") else "-" + number.lstrip("+")
            put(negated + u, "negated", not signed and float(number) != 0.0)
            put("0" + u, "zero", False)
            put("nan" + u, "nan", True)
            put("inf" + u, "inf", True)
            put("1e300" + u, "huge", not unbounded)
            put("1e-300" + u, "tiny", False)
            put(number + " furlongs", "unknown_unit", True)
            put(number + " " + wrong_dimension(unit), "wrong_dimension", True)
            if unit:
                put(number, "no_unit", True)
        else:
            key_node, value_node = a, b
            s, e = key_node.start_mark.index, key_node.end_mark.index
            muts.append(Mutation(target, file_rel, "misspelt", path,
                                 (text[:s] + misspelt(key_node.value, rng) + text[e:]).encode(), True))
            muts.append(Mutation(target, file_rel, "deleted", path,
                                 delete_span(text, key_node, value_node, flow).encode(), False))
    muts += file_mutations(target, file_rel, text, rng)
    return muts, includes


def corpus(repo, rng, seeds):
    """{target: [mutations]}, each target's files read from the repository."""
    by_target = {}
    for name, command, case_rel, weight in TARGETS:
        muts = []
        for rel, kind in EXTRA_FILES.get(name, []):
            with open(os.path.join(seeds if kind == "checkpoint" else repo, rel), "rb") as f:
                data = f.read()
            muts += (stl_mutations(name, rel, data.decode(), rng) if kind == "stl"
                     else checkpoint_mutations(name, rel, data, rng))
        todo, seen = ([(case_rel, [])] if name in YAML_MUTATED else []), set()
        while todo:
            rel, root_path = todo.pop()
            rel = os.path.normpath(rel)
            if rel in seen:  # an included file is mutated once, at its first include
                continue
            seen.add(rel)
            with open(os.path.join(repo, rel), encoding="utf-8") as f:
                text = f.read()
            m, includes = case_mutations(name, rel, text, rng, root_path)
            muts += m
            todo += [(os.path.join(os.path.dirname(rel), inc), at) for inc, at in includes]
        by_target[name] = muts
    return by_target


def sample(by_target, total, rng):
    """About `total` cases over the targets by weight: every file-level case, then a random share of
    each kind of mutation (so that every kind is tried on every target)."""
    weights = {name: w for name, _, _, w in TARGETS}
    norm = sum(weights.values())
    chosen = []
    for name, muts in by_target.items():
        share = max(8, int(round(total * weights[name] / norm)))
        files = [m for m in muts if m.path is None]
        rest = [m for m in muts if m.path is not None]
        kinds = sorted({m.kind for m in rest})
        pick = list(files)
        per_kind = max(1, (share - len(files)) // max(1, len(kinds)))
        for kind in kinds:
            of_kind = [m for m in rest if m.kind == kind]
            pick += rng.sample(of_kind, min(per_kind, len(of_kind)))
        chosen += pick
    return chosen


def list_files(folder):
    found = []
    for dirpath, _, names in os.walk(folder):
        found += [os.path.join(dirpath, n) for n in names]
    return found


def judge(mut, rc, err, out_dir, timed_out):
    """(class, reason) of one run."""
    if timed_out:
        return "hang", "still running at the time limit"
    if rc < 0 or rc >= 128 or SANITIZER.search(err):
        return "crash", f"exit {rc}" + (" with a sanitizer report" if SANITIZER.search(err) else "")
    left = list_files(out_dir) if os.path.isdir(out_dir) else []
    parts = [f for f in left if f.endswith(".part")]
    if rc in (0, 3):
        if parts:
            return "partial output", f"exit {rc} left {parts[0]}"
        if mut.must_refuse:
            return "wrongly accepted", f"exit {rc}"
        return "accepted", f"exit {rc}"
    if rc != 2:
        return "unclear", f"exit {rc}: {err.strip()[:200]}"
    if left:
        return "partial output", f"refused but left {len(left)} file(s), e.g. {left[0]}"
    errors = [line for line in err.splitlines() if line.startswith("error:")]
    if len(errors) != 1:
        return "unclear", f"{len(errors)} error lines: {err.strip()[:300]}"
    line = errors[0]
    if "internal error" in line:
        return "unclear", line[:300]
    if mut.kind == "deleted" and mut.path:
        # Data deleted from an included file can be missed where the case refers to it (design.liner
        # = 'ceramic': ore 'LCID' has no wall data on it): clear when the message has a location
        # and names the deleted key or its name.
        located = re.match(r"^error: \S+?:\d+: ", line) is not None
        named = names_key(line, mut.path) or re.search(
            r"\b" + re.escape(leaf_key(mut.path)) + r"\b", line) is not None
        if located and named:
            return "clear", line[:200]
    if os.path.basename(mut.file_rel) not in line:
        return "unclear", f"does not name {os.path.basename(mut.file_rel)}: {line[:300]}"
    if mut.path is not None and mut.path and not names_key(line, mut.path):
        return "unclear", f"does not name {path_text(mut.path)}: {line[:300]}"
    return "clear", line[:200]


MESSAGE_KEY = re.compile(r"^error: (?:\S+?:(?:\d+:)? )?([A-Za-z_][\w.\-]*(?:\[[^\]]*\][\w.\-]*)*)")


class Named:
    """A list item named by its name instead of its index (`dem.species[ore]`,
    `dem.interactions[ore,steel]`): it stands for whichever item it names."""

    def __eq__(self, other):
        return isinstance(other, (int, Named))

    def __hash__(self):
        return 0


def parse_path(text):
    out = []
    for part in re.findall(r"\[[^\]]*\]|[^.\[\]]+", text):
        if part.startswith("["):
            inner = part[1:-1]
            out.append(int(inner) if inner.isdigit() else Named())
        else:
            out.append(part)
    return out


def same(a, b):
    return a == b if not isinstance(b, Named) else b == a


def names_key(line, path):
    """Whether the error's key path points at the mutated key: the key itself, a mapping that
    holds it (at least two levels deep, on the same list items), something inside it (a deleted
    key's missing child), or a sibling (a misspelt key's "did you mean", a check between two
    keys of one item); or the message names the key."""
    m = MESSAGE_KEY.match(line)
    if m is None:
        return False
    said = parse_path(m.group(1))
    key = list(path)
    while key and isinstance(key[-1], int):  # a vector's component: the vector's key
        key.pop()
    if not key:
        return False
    def prefix(a, b):  # a is a prefix of b
        return len(a) <= len(b) and all(same(x, y) for x, y in zip(a, b))

    if prefix(key, said):
        return True  # the key, or inside it
    if len(said) >= min(2, len(key)) and prefix(said, key):
        return True  # a mapping holding it
    if len(said) >= len(key) and prefix(key[:-1], said):
        return True  # a sibling, or inside one
    # The key's name in the text, the message's key on the same list items ("did you mean").
    for a, b in zip(said, key):
        if not same(a, b):
            if isinstance(a, (int, Named)) or isinstance(b, (int, Named)):
                return False
            break
    return re.search(r"\b" + re.escape(key[-1]) + r"\b", line) is not None and said[:1] == key[:1]


def run_case(mut, chute, command, case_rel, tree, n, timeout):
    target_file = os.path.join(tree, mut.file_rel)
    with open(target_file, "rb") as f:
        original = f.read()
    out_dir = os.path.join(tree, "_out", f"case_{n}")
    shutil.rmtree(out_dir, ignore_errors=True)
    try:
        with open(target_file, "wb") as f:
            f.write(mut.new_text)
        args = ([chute] + [c.replace("{tree}", tree) for c in command] +
                [os.path.join(tree, case_rel), "-o", out_dir])
        started = time.monotonic()
        timed_out = False
        try:
            proc = subprocess.run(args, capture_output=True, timeout=timeout,
                                  env=dict(os.environ, LC_ALL="C"))
            rc, err = proc.returncode, proc.stderr.decode("utf-8", "replace")
        except subprocess.TimeoutExpired as e:
            timed_out, rc = True, -1
            err = (e.stderr or b"").decode("utf-8", "replace")
        seconds = time.monotonic() - started
        verdict, reason = judge(mut, rc, err, out_dir, timed_out)
    finally:
        with open(target_file, "wb") as f:
            f.write(original)
        shutil.rmtree(out_dir, ignore_errors=True)
    return verdict, reason, seconds


def make_tree(repo, scratch, k, seeds):
    tree = os.path.join(scratch, f"tree_{k}")
    shutil.rmtree(tree, ignore_errors=True)
    shutil.copytree(os.path.join(repo, "examples"), os.path.join(tree, "examples"))
    os.makedirs(os.path.join(tree, "tests", "cases", "dem"))
    shutil.copy(os.path.join(repo, "tests/cases/dem/malformed_dem_base.yaml"),
                os.path.join(tree, "tests/cases/dem"))
    shutil.copytree(os.path.join(repo, "tests/cases/mesh"), os.path.join(tree, "tests/cases/mesh"))
    shutil.copytree(os.path.join(seeds, "tests/cases/dem/restart"),
                    os.path.join(tree, "tests/cases/dem/restart"))
    return tree


def make_seeds(chute, repo, scratch):
    """The restart target's case and checkpoint: the dem base case run with a checkpoint at its
    end (5 ms interval), and the same case ending later, which the restart extends it to."""
    seeds = os.path.join(scratch, "seeds")
    folder = os.path.join(seeds, "tests/cases/dem/restart")
    shutil.rmtree(seeds, ignore_errors=True)
    os.makedirs(folder)
    with open(os.path.join(repo, "tests/cases/dem/malformed_dem_base.yaml"), encoding="utf-8") as f:
        base = "".join(line for line in f if not line.startswith("#"))
    base += "  output: {checkpoint_interval: 5 ms}\n"
    with open(os.path.join(folder, "case.yaml"), "w", encoding="utf-8") as f:
        f.write(base)
    with open(os.path.join(seeds, RESTART_CASE), "w", encoding="utf-8") as f:
        f.write(base.replace("end_time: 0.01 s", "end_time: 0.02 s"))
    run = os.path.join(seeds, "run")
    subprocess.run([chute, "simulate", os.path.join(folder, "case.yaml"), "-o", run], check=True,
                   capture_output=True, timeout=120)
    shutil.copy(os.path.join(run, "checkpoint.bin"), os.path.join(seeds, RESTART_FILE))
    return seeds


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("chute")
    ap.add_argument("repo")
    ap.add_argument("scratch")
    ap.add_argument("--cases", type=int, default=700, help="cases to sample (default 700)")
    ap.add_argument("--seed", type=int, default=17)
    ap.add_argument("--all", action="store_true", help="every case of the corpus")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=20.0, help="seconds per case")
    ap.add_argument("--report", help="write every case's verdict here (JSON)")
    ap.add_argument("--only", help="targets to run, comma-separated (default all)")
    ap.add_argument("--skip", help="targets not to run, comma-separated")
    a = ap.parse_args()

    rng = random.Random(a.seed)
    os.makedirs(a.scratch, exist_ok=True)
    seeds = make_seeds(a.chute, a.repo, a.scratch)
    by_target = corpus(a.repo, rng, seeds)
    if a.only:
        keep = set(a.only.split(","))
        by_target = {k: v for k, v in by_target.items() if k in keep}
    if a.skip:
        drop = set(a.skip.split(","))
        by_target = {k: v for k, v in by_target.items() if k not in drop}
    total = sum(len(v) for v in by_target.values())
    cases = [m for v in by_target.values() for m in v] if a.all else sample(by_target, a.cases, rng)
    commands = {name: (command, case_rel) for name, command, case_rel, _ in TARGETS}

    os.makedirs(a.scratch, exist_ok=True)
    trees = [make_tree(a.repo, a.scratch, k, seeds) for k in range(a.jobs)]
    started = time.monotonic()
    results = [None] * len(cases)

    def work(k):
        tree = trees[k % a.jobs]
        for n in range(k, len(cases), a.jobs):
            mut = cases[n]
            command, case_rel = commands[mut.target]
            results[n] = run_case(mut, a.chute, command, case_rel, tree, n, a.timeout)

    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for f in [pool.submit(work, k) for k in range(a.jobs)]:
            f.result()
    elapsed = time.monotonic() - started

    classes = ["crash", "hang", "wrongly accepted", "partial output", "unclear", "clear", "accepted"]
    counts = {c: 0 for c in classes}
    faults = []
    for mut, (verdict, reason, seconds) in zip(cases, results):
        counts[verdict] += 1
        if verdict not in ("clear", "accepted"):
            faults.append(f"  {verdict}: {mut.label()}: {reason}")
    refused = counts["clear"] + counts["unclear"] + counts["partial output"]
    clear_share = 100.0 * counts["clear"] / refused if refused else 100.0
    slowest = max(((r[2], m.label()) for m, r in zip(cases, results)), default=(0.0, ""))
    print(f"malformed corpus: {len(cases)} of {total} cases (seed {a.seed}) in {elapsed:.1f} s; "
          f"slowest {slowest[0]:.1f} s ({slowest[1]})")
    print("  " + ", ".join(f"{c} {counts[c]}" for c in classes))
    print(f"  clear: {clear_share:.1f} % of {refused} refusals")
    for line in faults[:200]:
        print(line)
    if len(faults) > 200:
        print(f"  ... and {len(faults) - 200} more")
    if a.report:
        with open(a.report, "w", encoding="utf-8") as f:
            json.dump([{"case": m.label(), "verdict": r[0], "reason": r[1], "seconds": round(r[2], 3)}
                       for m, r in zip(cases, results)], f, indent=1)
    bad = counts["crash"] + counts["hang"] + counts["wrongly accepted"] + counts["partial output"]
    ok = bad == 0 and clear_share >= 99.0
    print("ok" if ok else "FAIL: see the cases above")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
