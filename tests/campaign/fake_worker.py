#!/usr/bin/env python3
"""A stand-in for igi-campaign-block (and, as fake_igi_sim, for igi-sim's scenario check),
for the orchestration tests of test_campaign.py: the worker's command line and block format
(blockfile.py) with pseudo-random sums.

Each run's figures come from numpy's generator seeded by (seed, linearization, sets), so a
run is a pure function of its arguments, as the real worker's: the same campaign gives the
same blocks whatever the block boundaries' timing.  Test hooks (environment):
    FAKE_FAIL_SEEDS=3,17         those runs fail while flying (recorded in the block)
    FAKE_CRASH_SEED_FIRST=26     the block starting at that seed exits 1 without a block
    FAKE_KILL_PARENT_SEED_FIRST=8  the block starting at that seed kills its parent
                                 (the orchestrator) with SIGKILL, then exits
    FAKE_CYCLES=300              cycles per run (default 24)
    FAKE_CALL_LOG=FILE           append "<seed_first> <linearization> <sets>" per block
    FAKE_BUILD=fake-2.0          the software_version of --version and of the headers
                                 (default fake-1.0; precision always double)
Run errors name the scenario as the real worker's do ("FILE:LINE: ..."), and so does the
crash message (FAKE_CRASH_SEED_FIRST).
Called with --as-igi-sim first it is the fake igi-sim: a set whose value is "unflyable"
is refused by the scenario check (exit 2, message naming the key); every other value is
accepted.
"""

import hashlib
import os
import signal
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "tools"))

import numpy as np  # noqa: E402

from igi.campaign import blockfile  # noqa: E402

K = int(os.environ.get("FAKE_CYCLES", "24"))   # cycles (5 s apart)
STATES = {"A": ["dlon", "dlat", "dh", "dve", "dvn", "dvz", "eps_e", "eps_n", "eps_z", "dtu",
                "dtru", "dxf", "dyf", "dzf", "daz", "e_po", "e_hsf"]}
STATES["B"] = STATES["A"][:15] + ["e_bh"]
STATES["C"] = STATES["A"][:15] + ["e_seff"]
STATES["D"] = STATES["A"] + ["c_sp", "ab_x", "ab_y"]
ALT = {"A": [15, 16], "B": [15], "C": [15], "D": [15, 16, 17]}
GROUPS = [[0, 1, 2], [3, 4, 5], [6, 7, 8], [9, 10]]
GROUP_NAMES = ("position", "velocity", "attitude", "clock", "altimeter", "accelerometer")


def design_groups(d):
    """Block version 2's groups of design d ({name: [indices]}, in the format's order)."""
    g = dict(zip(GROUP_NAMES, GROUPS + [ALT[d]], strict=False))
    if d == "D":
        g["accelerometer"] = [18, 19]
    return g


RUN_FIELDS = ["seed"]
for _d in "ABCD":
    RUN_FIELDS += ["%s.%s" % (_d, f) for f in (
        "jam_peak_abs_dh_ft", "jam_min_dh_ft", "jam_max_dh_ft", "jam_peak_abs_dvz_fps",
        "held_est", "held_true", "prejam_rms_east_ft", "prejam_rms_north_ft",
        "prejam_rms_dh_ft", "prejam_mean_north_ft", "rejected")]
RUN_FIELDS += ["none.jam_peak_abs_dh_ft", "none.jam_peak_abs_dvz_fps", "onset.alt_ft",
               "onset.e_po_ft", "onset.e_hsf"]
JAM = (60.0, 90.0) if K < 200 else (685.0, 1110.0)
BUILD = os.environ.get("FAKE_BUILD", "fake-1.0")


def die(msg):
    sys.stderr.write("igi-campaign-block: %s\n" % msg)
    sys.exit(2)


def run_one(seed, lin, sets, designs):
    """(per-design per-cycle arrays, none arrays, run row) of one run."""
    key = hashlib.sha256(("%d|%s|%s" % (seed, lin, "|".join(sets))).encode()).digest()
    rng = np.random.default_rng(int.from_bytes(key[:8], "little"))
    shift = 0.0
    for s in sets:
        if s.startswith("error_sources.e_po.x0_ft="):
            shift = float(s.split("=", 1)[1]) / 1000.0
    jam = (np.arange(K) * 5.0 >= JAM[0]) & (np.arange(K) * 5.0 <= JAM[1])
    out = {}
    row = {"seed": float(seed)}
    for d in "ABCD":
        if d == "D" and d not in designs:
            continue            # D's draws come after A, B, C's: theirs do not move
        n = len(STATES[d])
        sig = rng.uniform(0.5, 2.0, size=(K, n))
        err = rng.normal(0.1 * shift, 1.0, size=(K, n)) * sig * (1.3 if d == "C" else 1.0)
        if d not in designs:
            continue
        groups = list(design_groups(d).values())
        ng = np.stack([np.sum((err[:, g] / sig[:, g]) ** 2, axis=1) for g in groups], axis=1)
        npr = rng.integers(4, 9, size=K).astype(float) * (~jam)
        nis = np.array([np.sum(rng.chisquare(1.0, size=int(m))) for m in npr])
        nprr = npr.copy()
        nis_rr = np.array([np.sum(rng.chisquare(1.0, size=int(m))) for m in nprr])
        if d == "D":    # the baro measurement: one per cycle, in jamming too
            n_baro = np.ones(K)
            nis_baro = rng.chisquare(1.0, size=K)
        else:
            n_baro = nis_baro = np.zeros(K)
        out[d] = {"err": err, "var": sig ** 2, "nees1": (err / sig) ** 2, "ng": ng,
                  "nis_pr": nis, "n_pr": npr, "nis_prr": nis_rr, "n_prr": nprr,
                  "nis_baro": nis_baro, "n_baro": n_baro}
        dh = err[jam, 2] * 100.0
        row.update({d + ".jam_peak_abs_dh_ft": float(np.max(np.abs(dh))),
                    d + ".jam_min_dh_ft": float(np.min(dh)),
                    d + ".jam_max_dh_ft": float(np.max(dh)),
                    d + ".jam_peak_abs_dvz_fps": float(np.max(np.abs(err[jam, 5]))),
                    d + ".held_est": float(err[-1, 15]), d + ".held_true": 0.0,
                    d + ".prejam_rms_east_ft": float(np.sqrt(np.mean(err[~jam, 0] ** 2))),
                    d + ".prejam_rms_north_ft": float(np.sqrt(np.mean(err[~jam, 1] ** 2))),
                    d + ".prejam_rms_dh_ft": float(np.sqrt(np.mean(err[~jam, 2] ** 2))),
                    d + ".prejam_mean_north_ft": float(np.mean(err[~jam, 1])),
                    d + ".rejected": 0.0})
    none = rng.normal(0.0, 3.0, size=(K, 6))
    row.update({"none.jam_peak_abs_dh_ft": float(np.max(np.abs(none[jam, 2]))) * 100.0,
                "none.jam_peak_abs_dvz_fps": float(np.max(np.abs(none[jam, 5]))),
                "onset.alt_ft": 19000.0 + 1000.0 * shift, "onset.e_po_ft": 500.0 * (1 + shift),
                "onset.e_hsf": 0.03})
    return out, none, [row.get(f, np.nan) for f in RUN_FIELDS]


def main_sim(argv):
    """fake igi-sim: only --scenario FILE [--set K=V]... --dump-scenario-json -."""
    sets = [argv[i + 1] for i, a in enumerate(argv) if a == "--set"]
    scen = argv[argv.index("--scenario") + 1]
    if not os.path.isfile(scen):
        sys.stderr.write("igi-sim: %s: cannot open\n" % scen)
        return 2
    for s in sets:
        k, v = s.split("=", 1)
        if v == "unflyable":
            sys.stderr.write("%s:12: %s: not a value the mission can fly (set by --set %s)\n"
                             % (scen, k, s))
            return 2
    sys.stdout.write("{}\n")
    return 0


def main(argv):
    if argv and argv[0] == "--as-igi-sim":
        return main_sim(argv[1:])
    if argv == ["--version"]:
        sys.stdout.write("igi-campaign-block %s double\n" % BUILD)
        return 0
    opts = {"--set": []}
    i = 0
    while i < len(argv):
        a = argv[i]
        if a == "--quiet":
            i += 1
            continue
        if i + 1 >= len(argv):
            die("option %s needs a value" % a)
        if a == "--set":
            opts["--set"].append(argv[i + 1])
        elif a in ("--scenario", "--linearization", "--designs", "--seeds", "--out",
                   "--run-dir"):
            opts[a] = argv[i + 1]
        else:
            die("unknown option '%s'" % a)
        i += 2
    for need in ("--scenario", "--linearization", "--designs", "--seeds", "--out"):
        if need not in opts:
            die("%s is required" % need)
    if not os.path.isfile(opts["--scenario"]):
        die("%s: cannot open" % opts["--scenario"])
    first, count = (int(x) for x in opts["--seeds"].split(":"))
    designs = opts["--designs"].split(",")
    lin = opts["--linearization"]
    sets = opts["--set"]
    if os.environ.get("FAKE_CALL_LOG"):
        with open(os.environ["FAKE_CALL_LOG"], "a") as fh:
            fh.write("%d %s %s\n" % (first, lin, " ".join(sets)))
    if str(first) == os.environ.get("FAKE_KILL_PARENT_SEED_FIRST"):
        os.kill(os.getppid(), signal.SIGKILL)
        return 1
    if str(first) == os.environ.get("FAKE_CRASH_SEED_FIRST"):
        sys.stderr.write("igi-campaign-block: %s: seed %d: out of memory (simulated)\n"
                         % (opts["--scenario"], first))
        return 1
    fail = {int(x) for x in os.environ.get("FAKE_FAIL_SEEDS", "").split(",") if x}
    sums = {}
    for d in designs:
        n = len(STATES[d])
        for s in ("sum_err", "sum_err2", "sum_var", "sum_nees1"):
            sums["%s.%s" % (d, s)] = np.zeros((K, n))
        sums[d + ".sum_nees_group"] = np.zeros((K, len(design_groups(d))))
        for s in ("sum_nis_pr", "n_pr", "sum_nis_prr", "n_prr", "sum_nis_baro", "n_baro"):
            sums["%s.%s" % (d, s)] = np.zeros(K)
    sums["none.sum_err"] = np.zeros((K, 6))
    sums["none.sum_err2"] = np.zeros((K, 6))
    rows, runs = [], []
    for seed in range(first, first + count):
        if seed in fail:
            runs.append({"seed": seed, "status": "failed",
                         "error": "%s:3: seed %d: the filter refused a measurement "
                                  "(simulated)" % (opts["--scenario"], seed)})
            rows.append([np.nan] * len(RUN_FIELDS))
            continue
        per, none, row = run_one(seed, lin, sets, designs)
        for d in designs:
            p = per[d]
            sums[d + ".sum_err"] += p["err"]
            sums[d + ".sum_err2"] += p["err"] ** 2
            sums[d + ".sum_var"] += p["var"]
            sums[d + ".sum_nees1"] += p["nees1"]
            sums[d + ".sum_nees_group"] += p["ng"]
            sums[d + ".sum_nis_pr"] += p["nis_pr"]
            sums[d + ".n_pr"] += p["n_pr"]
            sums[d + ".sum_nis_prr"] += p["nis_prr"]
            sums[d + ".n_prr"] += p["n_prr"]
            sums[d + ".sum_nis_baro"] += p["nis_baro"]
            sums[d + ".n_baro"] += p["n_baro"]
        sums["none.sum_err"] += none
        sums["none.sum_err2"] += none ** 2
        rows.append(row)
        runs.append({"seed": seed, "status": "ok", "error": None})
    t = np.arange(K) * 5.0
    sums["cycle_t_s"] = t
    sums["cycle_jammed"] = ((t >= JAM[0]) & (t <= JAM[1])).astype(float)
    sums["cycle_ft_per_rad_e"] = np.full(K, 1.5e7)
    sums["cycle_ft_per_rad_n"] = np.full(K, 2.09e7)
    sums["runs"] = np.array(rows, dtype=float).reshape(count, len(RUN_FIELDS))
    header = {"format": "igi-campaign-block", "version": 2, "software_version": BUILD,
              "precision": "double", "scenario": opts["--scenario"], "sets": sets,
              "linearization": lin, "designs": designs, "seed_first": first,
              "seed_count": count, "n_ok": sum(1 for r in runs if r["status"] == "ok"),
              "runs": runs, "n_cycles": K,
              "windows": {"pre_jam_start_s": 20.0, "jam": [list(JAM)]},
              "states": {d: STATES[d] for d in designs},
              "groups": {d: design_groups(d) for d in designs},
              "run_fields": RUN_FIELDS}
    data = blockfile.write_block(header, sums)
    if opts["--out"] == "-":
        sys.stdout.buffer.write(data)
    else:
        with open(opts["--out"] + ".tmp", "wb") as fh:
            fh.write(data)
        os.replace(opts["--out"] + ".tmp", opts["--out"])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
