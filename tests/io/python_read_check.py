#!/usr/bin/python3
# Does Python read what asphalt-dem writes? Run by tests/app/lab_scene_test.cpp on the
# lab outputs (Debian's python3 with python3-h5py, numpy and pandas, from .ci/install-deps):
#   python_read_check.py NAME.h5 NAME.csv [SUMMARY.csv]
# Checks, as a user's script would see them:
#   - NAME.h5: the scene text (root attribute 'scene'), /provenance attributes, /history/<column> 1-D doubles each
#     with a "units" attribute, /snapshots/<step>/balls/position N x 3 with radius N, the contact
#     network (pair C x 2 naming balls, force_n C, force_s C x 3), the walls (names, forces, quads
#     naming their vertices), the broken bonds so far (no more rows than the log), /breakages datasets of equal length;
#   - NAME.csv: header "name [unit]" per column, parsed by the csv module;
#   - the CSV and the HDF5 history are the same numbers (the CSV has 17 significant
#     digits, so float() of its text is the stored double exactly) with the same units;
#   - every dataset of /history, /snapshots and /breakages says what it holds: a "units"
#     and a non-empty "meaning" attribute (paper/output-format.md);
#   - with SUMMARY.csv: the h5py + pandas example of paper/output-format.md (the python
#     block after its "example" marker) runs on NAME.h5 and SUMMARY.csv, exits 0 and prints
#     the Young's modulus of the summary and the breakage counts of NAME.h5.
# Prints one line per problem and exits 1 on any.
import csv
import os
import re
import subprocess
import sys
import tempfile

import h5py
import numpy as np


def documented_example():
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "..", "..", "paper", "output-format.md"), encoding="utf-8") as fh:
        text = fh.read()
    m = re.search(r"<!-- example: [^>]*-->\s*```python\n(.*?)```", text, re.S)
    return m.group(1) if m else None


def check_example(h5_path, summary_path, problems):
    code = documented_example()
    if code is None:
        problems.append("paper/output-format.md: no python example after its example marker")
        return
    with tempfile.TemporaryDirectory() as tmp:
        script = os.path.join(tmp, "example.py")
        with open(script, "w", encoding="utf-8") as fh:
            fh.write(code)
        run = subprocess.run([sys.executable, script, h5_path, summary_path], capture_output=True, text=True)
    if run.returncode != 0:
        problems.append(f"the documented example failed ({run.returncode}): {run.stderr.strip()}")
        return
    with open(summary_path, newline="") as fh:
        rows = [r for r in csv.DictReader(fh) if r["quantity"] == "youngs_modulus"]
    for r in rows:
        shown = f"{r['test']}: E = {float(r['value']) / 1e6:.6g} MPa"
        if shown not in run.stdout:
            problems.append(f"the documented example does not print '{shown}':\n{run.stdout}")
    with h5py.File(h5_path, "r") as f:
        modes = f["breakages/mode"][()]
    if len(modes) == 0 and "breakages: none" not in run.stdout:
        problems.append(f"the documented example does not report an empty breakage log:\n{run.stdout}")
    if "history:" not in run.stdout or "snapshot " not in run.stdout:
        problems.append(f"the documented example printed neither history nor snapshot:\n{run.stdout}")


def check_meanings(f, problems):
    def visit(name, obj):
        if isinstance(obj, h5py.Dataset) and name.split("/")[0] in ("history", "snapshots", "breakages"):
            if "units" not in obj.attrs:
                problems.append(f"/{name}: no units attribute")
            meaning = obj.attrs.get("meaning", "")
            if isinstance(meaning, bytes):
                meaning = meaning.decode()
            if not meaning:
                problems.append(f"/{name}: no meaning attribute")
    f.visititems(visit)


def main(h5_path, csv_path, summary_path=None):
    problems = []
    with h5py.File(h5_path, "r") as f:
        check_meanings(f, problems)
        if not isinstance(f.attrs.get("scene"), str) or not f.attrs["scene"]:
            problems.append(f"{h5_path}: no scene text (root attribute 'scene')")
        for key in ("history", "snapshots", "breakages", "provenance"):
            if key not in f:
                problems.append(f"{h5_path}: no /{key}")
        hist = {}
        units = {}
        for name, d in f["history"].items():
            if d.ndim != 1 or d.dtype != np.float64:
                problems.append(f"/history/{name}: shape {d.shape} type {d.dtype}, expected 1-D float64")
            if "units" not in d.attrs:
                problems.append(f"/history/{name}: no units attribute")
            hist[name] = d[()]
            units[name] = d.attrs.get("units", b"")
            if isinstance(units[name], bytes):
                units[name] = units[name].decode()
        snaps = f["snapshots"]
        if len(snaps) == 0:
            problems.append("/snapshots is empty")
        lengths = {name: d.shape[0] for name, d in f["breakages"].items()}
        if len(set(lengths.values())) > 1:
            problems.append(f"/breakages: columns of different lengths {lengths}")
        for step, g in snaps.items():
            pos, rad = g["balls/position"], g["balls/radius"]
            n = pos.shape[0]
            if pos.ndim != 2 or pos.shape[1] != 3 or rad.shape != (n,):
                problems.append(f"/snapshots/{step}: position {pos.shape}, radius {rad.shape}")
            pair, fn, fs = g["contacts/pair"], g["contacts/force_n"], g["contacts/force_s"]
            c = pair.shape[0]
            if pair.shape != (c, 2) or fn.shape != (c,) or fs.shape != (c, 3) or (c and not (0 <= pair[()].min() and pair[()].max() < n)):
                problems.append(f"/snapshots/{step}/contacts: pair {pair.shape}, force_n {fn.shape}, force_s {fs.shape}")
            quads, vertices = g["walls/quads"], g["walls/vertices"]
            names = g["walls/name"].asstr()[()] if len(g["walls/name"]) else []
            if quads.shape[0] and (quads.shape[1] != 4 or quads[()].min() < 0 or quads[()].max() >= vertices.shape[0]):
                problems.append(f"/snapshots/{step}/walls: quads {quads.shape} for {vertices.shape[0]} vertices")
            if len(names) != g["walls/force"].shape[0]:
                problems.append(f"/snapshots/{step}/walls: {len(names)} names, {g['walls/force'].shape[0]} forces")
            broken = g["broken/mode"].shape[0]
            if broken > max(lengths.values(), default=0) or g["broken/point"].shape != (broken, 3):
                problems.append(f"/snapshots/{step}/broken: {broken} rows, point {g['broken/point'].shape}, "
                                f"of {max(lengths.values(), default=0)} breakages")

    with open(csv_path, newline="") as fh:
        rows = list(csv.reader(row for row in fh if not row.startswith("#")))
    header, body = rows[0], rows[1:]
    for j, cell in enumerate(header):
        name, _, unit = cell.partition(" [")
        unit = unit.rstrip("]")
        if name not in hist:
            problems.append(f"{csv_path}: column {name} is not in /history")
            continue
        if unit != units[name]:
            problems.append(f"{name}: unit '{unit}' in the CSV, '{units[name]}' in HDF5")
        values = np.array([float(r[j]) for r in body])
        if values.shape != hist[name].shape or not np.array_equal(values, hist[name]):
            problems.append(f"{name}: CSV and HDF5 values differ")
    if len(header) != len(hist):
        problems.append(f"{len(header)} CSV columns, {len(hist)} HDF5 history columns")

    if summary_path:
        check_example(h5_path, summary_path, problems)

    for p in problems:
        print(p)
    if not problems:
        print(f"python reads {h5_path} and {csv_path}: {len(hist)} columns x {len(body)} rows, "
              f"{len(lengths) and max(lengths.values())} breakage records")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
