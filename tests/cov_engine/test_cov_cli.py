#!/usr/bin/env python3
"""Command-line tests of igi-covariance, the covariance analysis.

Each CTest test runs one case:
    test_cov_cli.py --exe PATH/igi-covariance --work DIR CASE
The scenario is tests/cli/data/short_mission.yaml (60 s, 12 filter cycles, jamming
40-50 s).  The file is read with the standard library alone (json, struct): the
header on line 2, then little-endian binary64 arrays at the header's offsets.
Exit status 0 = pass, 1 = fail, 77 = skipped.
"""

import argparse
import json
import os
import shutil
import struct
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SHORT = os.path.join(ROOT, "tests", "cli", "data", "short_mission.yaml")
MAGIC = b"IGICOV 1\n"
N_STATES = {"A": 17, "B": 16, "C": 16, "D": 20}
PER_DESIGN = ["mean_err", "var_src", "var_total", "filter_var", "nees_pred",
              "mean_err_before", "var_total_before", "filter_var_before", "nees_pred_before"]
# the contributions and the total differ by rounding (test_cov_engine.c)
REL_TOL_SUM = 1e-10


class Failure(Exception):
    """A check of a case did not hold."""


def check(cond, what):
    """Raise Failure(what) unless cond."""
    if not cond:
        raise Failure(what)


def run(exe, args):
    """Run exe with args; return the CompletedProcess (bytes stdout, text stderr)."""
    p = subprocess.run([exe] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       timeout=240)
    p.stderr = p.stderr.decode("utf-8", "replace")
    return p


def cov_args(out, designs="A,B,C", lin="legacy", scenario=SHORT, extra=()):
    """The usual command line."""
    return (["--scenario", scenario, "--linearization", lin, "--designs", designs,
             "--out", out, "--quiet"] + list(extra))


def parse(data):
    """(header, {name: (shape, flat list)}) of the file's bytes, checking the layout:
    magic line, one-line JSON header, arrays packed back to back in header order."""
    check(data.startswith(MAGIC), "line 1 is not %r" % MAGIC)
    end = data.index(b"\n", len(MAGIC))
    header = json.loads(data[len(MAGIC):end].decode("utf-8"))
    base = end + 1
    arrays, expect = {}, 0
    for a in header["arrays"]:
        n = 1
        for s in a["shape"]:
            n *= s
        check(a["offset"] == expect, "array %s at offset %d, expected %d"
              % (a["name"], a["offset"], expect))
        arrays[a["name"]] = (a["shape"], list(struct.unpack_from("<%dd" % n, data,
                                                                 base + a["offset"])))
        expect += 8 * n
    check(base + expect == len(data), "the arrays end at %d, the file at %d"
          % (base + expect, len(data)))
    return header, arrays


def read(path):
    """parse() of a file."""
    with open(path, "rb") as f:
        return parse(f.read())


# --------------------------------------------------------------------------- cases

def case_header_and_arrays_are_consistent(exe, work):
    out = os.path.join(work, "c.bin")
    p = run(exe, cov_args(out, designs="A,B,C,D"))
    check(p.returncode == 0, "exit %d: %s" % (p.returncode, p.stderr))
    check(not os.path.exists(out + ".tmp"), "the temporary is left behind")
    h, a = read(out)
    check(h["format"] == "igi-covariance" and h["version"] == 2, "format/version %r %r"
          % (h["format"], h["version"]))
    check(h["designs"] == ["A", "B", "C", "D"] and h["linearization"] == "legacy",
          "designs/lin")
    check(list(h["groups"]["D"]) == ["position", "velocity", "attitude", "clock", "altimeter",
                                     "accelerometer"] and h["groups"]["D"]["accelerometer"]
          == [18, 19] and h["groups"]["D"]["altimeter"] == [15, 16, 17]
          and h["states"]["D"][17] == "c_sp"
          and "accelerometer" not in h["groups"]["A"], "groups %r" % h["groups"])
    k, s = h["n_cycles"], len(h["sources"])
    check(k == 12, "n_cycles %d, expected 12 (60 s / 5 s)" % k)
    check(h["windows"]["jam"] == [[40, 50]], "jam windows %r" % h["windows"]["jam"])
    for src in h["sources"]:
        check(set(src) == {"name", "group", "kind"}, "source keys %r" % sorted(src))
        check(src["kind"] in ("initial", "noise", "measurement"), "kind %r" % src["kind"])
    check([x["name"] for x in h["sources"]][-3:] == ["pr noise", "rr noise", "baro noise"],
          "the measurement noises come last")
    check(a["cycle_t_s"][1][:3] == [5.0, 10.0, 15.0], "cycle times %r" % a["cycle_t_s"][1][:3])
    jam = a["cycle_jammed"][1]
    check(jam == [1.0 if 40 <= 5 * (i + 1) < 50 else 0.0 for i in range(k)],
          "jammed cycles %r" % jam)
    for d, n in N_STATES.items():
        check(len(h["states"][d]) == n, "states of %s" % d)
        for name in PER_DESIGN:
            shape = a[d + "." + name][0]
            want = ([k, s, n] if name == "var_src" else
                    [k, len(h["groups"][d])] if name.startswith("nees") else [k, n])
            check(shape == want, "%s.%s shape %r, expected %r" % (d, name, shape, want))
        src, tot = a[d + ".var_src"][1], a[d + ".var_total"][1]
        for c in range(k):
            for i in range(n):
                total = sum(src[(c * s + j) * n + i] for j in range(s))
                check(abs(total - tot[c * n + i]) <= REL_TOL_SUM * tot[c * n + i],
                      "%s cycle %d state %d: sum %r, total %r" % (d, c, i, total,
                                                                  tot[c * n + i]))
        # jamming: no GPS update, the error variance grows from the before row; D's baro
        # measurement (every cycle, jamming too) changes it
        vb, va = a[d + ".var_total_before"][1], a[d + ".var_total"][1]
        c = 8   # t = 45 s, jammed
        if d == "D":
            check(va[c * n + 2] != vb[c * n + 2], "D: the baro update left dh as it was")
        else:
            check(vb[c * n + 2] == va[c * n + 2], "%s: jammed cycle changed dh" % d)
        check(va[(c - 1) * n + 2] < vb[c * n + 2], "%s: dh variance did not grow" % d)
    # the baro noise reaches D alone
    ib = len(h["sources"]) - 1
    for d, n in N_STATES.items():
        src = a[d + ".var_src"][1]
        v = [src[(c * s + ib) * n + 2] for c in range(k)]
        check(all(x > 0.0 for x in v) if d == "D" else all(x == 0.0 for x in v),
              "%s: baro noise share of dh %r" % (d, v[:3]))
    check(a["none.var_src"][0] == [k, s, 6], "none.var_src shape")


def case_stdout_equals_file(exe, work):
    out = os.path.join(work, "c.bin")
    p = run(exe, cov_args(out, designs="A"))
    check(p.returncode == 0, "exit %d: %s" % (p.returncode, p.stderr))
    q = run(exe, cov_args("-", designs="A"))
    check(q.returncode == 0, "exit %d: %s" % (q.returncode, q.stderr))
    with open(out, "rb") as f:
        check(f.read() == q.stdout, "--out - differs from --out FILE")


def case_design_subset_gives_the_same_values(exe, work):
    all3, only_b = os.path.join(work, "abc.bin"), os.path.join(work, "b.bin")
    for out, designs in ((all3, "A,B,C"), (only_b, "B")):
        p = run(exe, cov_args(out, designs=designs, lin="best_estimate"))
        check(p.returncode == 0, "exit %d: %s" % (p.returncode, p.stderr))
    h1, a1 = read(all3)
    h2, a2 = read(only_b)
    check(h2["designs"] == ["B"] and "A.mean_err" not in a2, "designs of the subset")
    for name in PER_DESIGN:
        check(a1["B." + name] == a2["B." + name], "B.%s differs with A and C on" % name)
    check(a1["none.var_src"] == a2["none.var_src"], "none.var_src differs")


def case_sets_reach_the_run(exe, work):
    out = os.path.join(work, "c.bin")
    p = run(exe, cov_args(out, designs="C", extra=["--set", "duration_s=30",
                                                  "--set", "jamming[0].start_s=10",
                                                  "--set", "jamming[0].end_s=20"]))
    check(p.returncode == 0, "exit %d: %s" % (p.returncode, p.stderr))
    h, _ = read(out)
    check(h["n_cycles"] == 6, "n_cycles %d, expected 6" % h["n_cycles"])
    check(h["sets"] == ["duration_s=30", "jamming[0].start_s=10", "jamming[0].end_s=20"],
          "sets %r" % h["sets"])


def case_usage_errors_exit_2_naming_the_option(exe, work):
    out = os.path.join(work, "c.bin")
    base = cov_args(out)
    cases = [
        (["--bogus"], "--bogus"),
        ([a for a in base if a != "--quiet"][:-2], "--out"),
        (base[2:], "--scenario"),
        (base + ["--designs", "A"], "--designs"),
        (["--scenario", SHORT, "--linearization", "curved", "--designs", "A", "--out", out],
         "--linearization"),
        (["--scenario", SHORT, "--linearization", "legacy", "--designs", "B,A", "--out", out],
         "--designs"),
        (["--scenario", SHORT, "--linearization", "legacy", "--designs", "A", "--out", work],
         "--out"),
        (["--scenario", SHORT, "--linearization", "legacy", "--designs", "A", "--out", SHORT],
         "--out"),
        (base + ["--set", "novalue"], "--set"),
        (["--scenario", "--out", "x"], "--scenario"),
    ]
    for args, opt in cases:
        p = run(exe, args)
        check(p.returncode == 2, "%r: exit %d, expected 2" % (args, p.returncode))
        check(opt in p.stderr, "%r: stderr does not name %s: %s" % (args, opt, p.stderr))
        check(not os.path.exists(out), "%r: wrote %s" % (args, out))
    p = run(exe, ["--help"])
    check(p.returncode == 0 and b"usage: igi-covariance" in p.stdout, "--help")


def case_scenario_errors_exit_2_writing_nothing(exe, work):
    out = os.path.join(work, "c.bin")
    missing = os.path.join(work, "missing.yaml")
    p = run(exe, cov_args(out, scenario=missing))
    check(p.returncode == 2, "missing scenario: exit %d" % p.returncode)
    check("missing.yaml" in p.stderr, "the message does not name the file: %s" % p.stderr)
    p = run(exe, cov_args(out, extra=["--set", "gps.elevation_mask_deg=85"]))
    check(p.returncode == 2, "unflyable scenario: exit %d: %s" % (p.returncode, p.stderr))
    check("short_mission.yaml:" in p.stderr, "no FILE:LINE: %s" % p.stderr)
    p = run(exe, cov_args(out, extra=["--set", "gps.sigma_pr_ft=-1"]))
    check(p.returncode == 2, "bad set: exit %d" % p.returncode)
    check(not os.path.exists(out) and not os.path.exists(out + ".tmp"), "wrote something")


def case_unwritable_output_exits_1_leaving_nothing(exe, work):
    out = os.path.join(work, "no_such_dir", "c.bin")
    p = run(exe, cov_args(out, designs="A"))
    check(p.returncode == 1, "exit %d, expected 1: %s" % (p.returncode, p.stderr))
    check("--out" in p.stderr, "the message does not name --out: %s" % p.stderr)
    check(not os.path.exists(os.path.dirname(out)), "made the directory")


CASES = {name[len("case_"):]: fn for name, fn in globals().items() if name.startswith("case_")}


def main():
    """Run one case; exit 0 pass, 1 fail, 77 skipped."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--exe", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("case", choices=sorted(CASES))
    a = ap.parse_args()
    work = os.path.join(a.work, a.case)
    if os.path.exists(work):
        shutil.rmtree(work)
    os.makedirs(work)
    try:
        CASES[a.case](a.exe, work)
    except Failure as e:
        print("FAIL %s: %s" % (a.case, e))
        return 1
    print("PASS %s" % a.case)
    return 0


if __name__ == "__main__":
    sys.exit(main())
