#!/usr/bin/env python3
"""Smoke test of bench/filter (bench_filter, dump_raw) and tools/dynamic_range.py.

    check_bench_smoke.py --bench EXE --dump-raw EXE --precision double|float --work DIR

Runs each tool on a tiny input and checks its output is complete and consistent; never
checks a time (timings are reported, not judged).  Checks:
  - bench_filter on a 3-cycle synthetic mission and on tests/golden/filter_stream_synth.txt
    (its cycles, and those with 8 measurements, counted here from the file): every key
    present, timings finite and > 0, the
    number of cycles timed, and the flop counts equal to the formulas of bench_filter.c
    recomputed here (n = 17, 16, 16 states; p = states with process noise: 14, 13, 13);
  - bench_filter and dump_raw reject bad arguments (exit 2) and a missing stream (exit 1);
  - dump_raw on the 3-cycle mission: rows (init, then per cycle 1 tu + 8 measurement
    updates), columns (7 + 3n + n(n-1)/2), D > 0 throughout, and the init row is the
    filter's documented initialization (x = 0, U = I, D = (sigma0 * scale)^2, checked
    for the states whose sigma0 is in Table 3-1, relative 1e-6: the float build's
    rounding of sigma0 * scale squared is ~2e-7);
  - tools/dynamic_range.py on those CSVs: JSON for A, B, C; for every element the
    integer bits I satisfy 2^(I-1) <= max < 2^I and F = 31 - I.
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SYNTH_STREAM = os.path.join(REPO, "tests", "golden", "filter_stream_synth.txt")

# Table 3-1 sigma0 (report units) and the internal scales of filter.h, for the init check.
SIGMA0_SCALE = {
    "dlon": (3.94e-4, 20925646.325459316), "dlat": (2.905e-4, 20925646.325459316),
    "dh": (1500.0, 1.0), "dve": (5.0, 1.0), "dvn": (5.0, 1.0), "dvz": (1.0, 1.0),
    "eps_z": (5.0e-4, 206264.80624709636), "dtu": (1000.0, 1.0), "dtru": (10.0, 1.0),
}
N_STATES = {"A": 17, "B": 16, "C": 16}
NOISE_INPUTS = {"A": 14, "B": 13, "C": 13}

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run(cmd, expect_rc=0):
    p = subprocess.run(cmd, capture_output=True, text=True)
    check(p.returncode == expect_rc,
          f"{' '.join(cmd)}: exit {p.returncode}, expected {expect_rc}\n{p.stdout}{p.stderr}")
    return p


def flops_cycle(n, p):
    m = n + p
    tu = 2 * n * n + n * n * (n - 1) + 6 * m * n + n * (n - 1) * (4 * m + 1) // 2
    meas = (n * (n - 1) + 3 * n + 3) + (3 * n * (n - 1) + 9 * n + 1) + n
    return tu + 8 * meas


def check_bench_json(path, prec, cycles_per_pass, min_cycles):
    with open(path) as fp:
        doc = json.load(fp)
    for d in "ABC":
        for key in ("cycle_ns", "cycle_p90_ns", "tu_ns", "meas_ns", "geom_ns",
                    "accum_ns_per_5s", "ins_sample_ns"):
            k = f"{key}_{d}_{prec}"
            v = doc.get(k)
            check(isinstance(v, (int, float)) and math.isfinite(v) and v > 0,
                  f"{path}: {k} = {v!r}, expected a positive number")
        k = f"cycles_timed_{d}_{prec}"
        passes = -(-min_cycles // cycles_per_pass)
        check(doc.get(k) == passes * cycles_per_pass,
              f"{path}: {k} = {doc.get(k)!r}, expected {passes * cycles_per_pass}")
        check(doc.get(f"n_states_{d}") == N_STATES[d], f"{path}: n_states_{d}")
        check(doc.get(f"noise_inputs_{d}") == NOISE_INPUTS[d], f"{path}: noise_inputs_{d}")
        want = flops_cycle(N_STATES[d], NOISE_INPUTS[d])
        check(doc.get(f"flops_cycle_{d}") == want,
              f"{path}: flops_cycle_{d} = {doc.get(f'flops_cycle_{d}')!r}, expected {want}")
    return doc


def stream_cycles(path):
    """(cycles, cycles with exactly 8 pr/prr records after their tu) of a stream file."""
    counts = []
    with open(path) as fp:
        for line in fp:
            w = line.split("#", 1)[0].split()
            if not w:
                continue
            if w[0] == "tu":
                counts.append(0)
            elif w[0] in ("pr", "prr") and counts:
                counts[-1] += 1
    return len(counts), sum(1 for c in counts if c == 8)


def read_csv(path):
    with open(path) as fp:
        lines = [ln for ln in fp if not ln.startswith("#")]
    rows = list(csv.reader(lines))
    return rows[0], rows[1:]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bench", required=True)
    ap.add_argument("--dump-raw", required=True)
    ap.add_argument("--precision", required=True, choices=("double", "float"))
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    prec = a.precision

    # bench_filter: synthetic, then the golden synthetic stream
    j1 = os.path.join(a.work, "bench_syn.json")
    run([a.bench, j1, "--cycles", "3", "--min-cycles", "30"])
    if os.path.exists(j1):
        doc = check_bench_json(j1, prec, 3, 30)
        check(doc.get(f"source_{prec}") == "synthetic", "synthetic source recorded")
    j2 = os.path.join(a.work, "bench_stream.json")
    n_cyc, n_full = stream_cycles(SYNTH_STREAM)
    check(n_cyc > 0 and n_full > 0, f"{SYNTH_STREAM}: {n_cyc} cycles, {n_full} with 8 updates")
    run([a.bench, "--out", j2, "--stream", SYNTH_STREAM, "--min-cycles", "20"])
    if os.path.exists(j2) and n_full > 0:
        doc = check_bench_json(j2, prec, n_full, 20)
        check(doc.get(f"mission_cycles_{prec}") == n_cyc, f"stream: {n_cyc} cycles")
    run([a.bench, j1, "--cycles", "0"], expect_rc=2)
    run([a.bench, j1, "--stream", os.path.join(a.work, "no_such_stream.txt")], expect_rc=1)

    # dump_raw
    out = os.path.join(a.work, "raw.csv")
    run([a.dump_raw, "--synthetic", "3", "--out", out])
    run([a.dump_raw, "--out", out], expect_rc=2)
    run([a.dump_raw, "--synthetic", "3", "--out", out, "--design", "E"], expect_rc=2)
    files = []
    for d in "ABC":
        path = os.path.join(a.work, f"raw_{d}.csv")
        files.append(path)
        if not os.path.exists(path):
            check(False, f"{path} not written")
            continue
        head, rows = read_csv(path)
        n = N_STATES[d]
        check(len(head) == 7 + 3 * n + n * (n - 1) // 2, f"{path}: {len(head)} columns")
        check(len(rows) == 1 + 3 * 9, f"{path}: {len(rows)} rows, expected 28")
        col = {h: i for i, h in enumerate(head)}
        phases = [r[col["phase"]] for r in rows]
        check(phases[:11] == ["init", "tu"] + ["meas"] * 8 + ["tu"], f"{path}: phase order")
        dcols = [i for h, i in col.items() if h.startswith("d_")]
        check(all(float(r[i]) > 0.0 for r in rows for i in dcols), f"{path}: D > 0")
        init = rows[0]
        check(all(float(init[i]) == 0.0 for h, i in col.items()
                  if h.startswith("x_") or h.startswith("u_")), f"{path}: init x = 0, U = I")
        for name, (s0, sc) in SIGMA0_SCALE.items():
            want = (s0 * sc) ** 2
            got = float(init[col["d_" + name]])
            check(abs(got - want) <= 1e-6 * want, f"{path}: init d_{name} = {got}, want {want}")

    # dynamic_range.py
    dj = os.path.join(a.work, "dynamic_range.json")
    dm = os.path.join(a.work, "dynamic_range.md")
    run([sys.executable, os.path.join(REPO, "tools", "dynamic_range.py"), *files,
         "--json", dj, "--md", dm])
    if os.path.exists(dj):
        with open(dj) as fp:
            doc = json.load(fp)
        check(sorted(doc["designs"]) == ["A", "B", "C"], "dynamic_range: designs A, B, C")
        for d, res in doc["designs"].items():
            check(len(res["elements"]) == 3 * N_STATES[d] + N_STATES[d] * (N_STATES[d] - 1) // 2,
                  f"dynamic_range {d}: element count")
            for h, e in res["elements"].items():
                if e["int_bits"] is None:
                    check(e["max"] == 0.0, f"dynamic_range {d} {h}: no bits but max != 0")
                    continue
                i_b = e["int_bits"]
                check(2.0 ** (i_b - 1) <= e["max"] < 2.0 ** i_b,
                      f"dynamic_range {d} {h}: max {e['max']} not in [2^{i_b - 1}, 2^{i_b})")
                check(e["frac_bits"] == 31 - i_b, f"dynamic_range {d} {h}: F != 31 - I")
                check(0.0 < e["min_nonzero"] <= e["max"], f"dynamic_range {d} {h}: min")
            check(res["elements"]["d_dlon"]["int_bits"] == 27,
                  f"dynamic_range {d}: d_dlon needs 27 integer bits at init "
                  "((3.94e-4 * 20925646)^2 = 6.8e7)")
    check(os.path.exists(dm), "dynamic_range: markdown written")

    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("bench_filter smoke: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
