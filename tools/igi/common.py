"""Helpers shared by the tools: the repository root, igi-sim's CSV and JSON outputs, and
running igi-sim.  Standard library only, but for read_csv (numpy)."""

import csv
import json
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
"""The repository root (tools/igi/common.py is three levels below it)."""


def load_json(path):
    with open(path) as fh:
        return json.load(fh)


def read_csv(path):
    """A CSV with '#' comment lines (igi-sim's, bench's) as a dict of numpy columns."""
    import numpy as np  # here: the scenario reader and run_sim need only the standard library

    with open(path, newline="") as fh:
        rows = list(csv.reader(line for line in fh if not line.startswith("#")))
    header, data = rows[0], [r for r in rows[1:] if r]
    arr = np.array(data, dtype=float) if data else np.zeros((0, len(header)))
    return {name: arr[:, i] for i, name in enumerate(header)}


def default_exe():
    """build/host-double/igi-sim when it has been built, else None."""
    q = os.path.join(ROOT, "build", "host-double", "igi-sim")
    return q if os.path.exists(q) else None


def run_sim(exe, scenario, out, extra, echo=False):
    """Fly scenario with designs A, B, C into out (igi-sim --quiet plus extra options);
    return its summary.json.  echo prints the command first."""
    cmd = [exe, "--scenario", scenario, "--out", out, "--design", "all", "--quiet"] + extra
    if echo:
        print("+", " ".join(cmd))
    subprocess.run(cmd, check=True)
    return load_json(os.path.join(out, "summary.json"))
