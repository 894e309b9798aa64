#!/usr/bin/env python3
"""Tests of the campaign orchestrator and statistics (tools/igi/campaign, tools/campaign.py).

Each CTest test runs one case:
    test_campaign.py --exe PATH/igi-campaign-block --work DIR CASE
The orchestration cases fly a fake worker (tests/campaign/fake_worker.py: the worker's
command line and block format, pseudo-random sums); the cases named real_* fly the real
igi-campaign-block (and igi-sim next to it) on the 60-s tests/cli/data/short_mission.yaml
and are skipped (exit 77) when it has not been built.  Needs numpy and PyYAML (and scipy,
Dask distributed for the cases that compare with them; skipped without).  Exit status 0 =
pass, 1 = a failure (printed), 77 = skipped.
"""

import argparse
import json
import math
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))

import numpy as np  # noqa: E402

from igi.campaign import blockfile, definition, dist, plan, runner  # noqa: E402

SHORT = os.path.join(ROOT, "tests", "cli", "data", "short_mission.yaml")
CAMPAIGN_PY = os.path.join(ROOT, "tools", "campaign.py")
SKIP = 77


class Failure(Exception):
    pass


class Skip(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Failure(what)


def close(a, b, rtol, what):
    """a and b (arrays, None = NaN) equal within rtol relative (plus 1e-300 absolute)."""
    a = np.array([np.nan if x is None else x for x in np.ravel(np.array(a, dtype=object))],
                 dtype=float)
    b = np.ravel(np.asarray(b, dtype=float))
    check(a.shape == b.shape, "%s: shapes %s and %s" % (what, a.shape, b.shape))
    same_nan = np.isnan(a) == np.isnan(b)
    check(bool(np.all(same_nan)), "%s: NaN where the other is not" % what)
    ok = np.isnan(a) | (np.abs(a - b) <= rtol * np.abs(b) + 1e-300)
    if not np.all(ok):
        i = int(np.argmax(~ok))
        raise Failure("%s: element %d is %r, expected %r (rtol %g)" % (what, i, a[i], b[i], rtol))


def fake_bin(work):
    """A directory with the fake igi-campaign-block and igi-sim (fake_worker.py)."""
    d = os.path.join(work, "fakebin")
    os.makedirs(d, exist_ok=True)
    fw = os.path.join(HERE, "fake_worker.py")
    for name, extra in (("igi-campaign-block", ""), ("igi-sim", " --as-igi-sim")):
        p = os.path.join(d, name)
        with open(p, "w") as fh:
            fh.write('#!/bin/sh\nexec "%s" "%s"%s "$@"\n' % (sys.executable, fw, extra))
        os.chmod(p, 0o755)
    return os.path.join(d, "igi-campaign-block")


def make_definition(**kw):
    raw = {"scenario": SHORT, "designs": ["A", "B", "C"], "linearizations": ["legacy"],
           "seeds": {"first": 1, "count": 20}, "block_size": 8}
    raw.update(kw)
    d, scen = definition.validate(raw, ROOT, "test")
    return d, scen


def campaign_cli(args, env=None, expect=None):
    e = dict(os.environ)
    e.update(env or {})
    p = subprocess.run([sys.executable, CAMPAIGN_PY] + args, stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True, env=e, timeout=600,
                       cwd=ROOT)
    if expect is not None and p.returncode != expect:
        raise Failure("campaign.py %s: exit %d, expected %d\nstdout:\n%s\nstderr:\n%s"
                      % (" ".join(args), p.returncode, expect, p.stdout, p.stderr))
    return p


def read(path):
    with open(path, "rb") as fh:
        return fh.read()


def real_exe(exe):
    if not (exe and os.path.isfile(exe) and os.access(exe, os.X_OK)):
        raise Skip("igi-campaign-block not built (%s)" % exe)
    return exe


# ------------------------------------------------------------------ synthetic blocks

K_SYN = 30
STATES = {"A": ["s%d" % i for i in range(17)], "B": ["s%d" % i for i in range(16)],
          "C": ["s%d" % i for i in range(16)], "D": ["s%d" % i for i in range(20)]}
ALT = {"A": [15, 16], "B": [15], "C": [15], "D": [15, 16, 17]}
GROUPS = [[0, 1, 2], [3, 4, 5], [6, 7, 8], [9, 10]]
GROUP_NAMES = ("position", "velocity", "attitude", "clock", "altimeter", "accelerometer")
SYN_DESIGNS = "ABCD"


def design_groups(d):
    """[(name, [indices])] of design d in block version 2 (D alone has accelerometer)."""
    out = list(zip(GROUP_NAMES, GROUPS + [ALT[d]], strict=False))
    return out + ([("accelerometer", [18, 19])] if d == "D" else [])
MU, SD = 0.5, 2.0          # the synthetic errors' known mean and standard deviation


def synthetic_runs(seeds, failed):
    """Per-run arrays of known moments: err ~ N(MU, SD^2) per cycle and state, variance
    sigma^2 = SD^2 (so NEES ~ scaled noncentral chi-square), run figures ~ N(...)."""
    rng = np.random.default_rng(1234)
    runs = {}
    for s in seeds:
        r = {}
        for d in SYN_DESIGNS:
            n = len(STATES[d])
            r[d + ".err"] = rng.normal(MU, SD, size=(K_SYN, n))
            r[d + ".var"] = np.full((K_SYN, n), SD * SD) * rng.uniform(0.8, 1.2, size=(K_SYN, n))
            r[d + ".npr"] = rng.integers(3, 9, size=K_SYN).astype(float)
            r[d + ".nis"] = r[d + ".npr"] * rng.uniform(0.5, 1.5, size=K_SYN)
            r[d + ".nbaro"] = np.ones(K_SYN) if d == "D" else np.zeros(K_SYN)
            r[d + ".nisbaro"] = r[d + ".nbaro"] * rng.uniform(0.5, 1.5, size=K_SYN)
        r["none"] = rng.normal(0.0, 5.0, size=(K_SYN, 6))
        r["row"] = rng.normal(100.0, 30.0, size=len(ROW_FIELDS))
        r["row"][0] = s
        r["ok"] = s not in failed
        runs[s] = r
    return runs


ROW_FIELDS = ["seed"] + ["%s.%s" % (d, f) for d in SYN_DESIGNS for f in (
    "jam_peak_abs_dh_ft", "jam_min_dh_ft", "jam_max_dh_ft", "jam_peak_abs_dvz_fps",
    "held_est", "held_true", "prejam_rms_east_ft", "prejam_rms_north_ft", "prejam_rms_dh_ft",
    "prejam_mean_north_ft", "rejected")] + [
    "none.jam_peak_abs_dh_ft", "none.jam_peak_abs_dvz_fps", "onset.alt_ft", "onset.e_po_ft",
    "onset.e_hsf"]


def synthetic_block(spec, runs):
    t = np.arange(K_SYN) * 5.0
    jammed = ((t >= 80.0) & (t <= 110.0)).astype(float)
    arrays = {"cycle_t_s": t, "cycle_jammed": jammed,
              "cycle_ft_per_rad_e": 1.5e7 + 1000.0 * np.arange(K_SYN),
              "cycle_ft_per_rad_n": 2.09e7 + 2000.0 * np.arange(K_SYN)}
    for d in SYN_DESIGNS:
        n = len(STATES[d])
        for x in ("sum_err", "sum_err2", "sum_var", "sum_nees1"):
            arrays["%s.%s" % (d, x)] = np.zeros((K_SYN, n))
        arrays[d + ".sum_nees_group"] = np.zeros((K_SYN, len(design_groups(d))))
        for x in ("sum_nis_pr", "n_pr", "sum_nis_prr", "n_prr", "sum_nis_baro", "n_baro"):
            arrays["%s.%s" % (d, x)] = np.zeros(K_SYN)
    arrays["none.sum_err"] = np.zeros((K_SYN, 6))
    arrays["none.sum_err2"] = np.zeros((K_SYN, 6))
    rows, hruns = [], []
    for s in spec.seeds:
        r = runs[s]
        if not r["ok"]:
            rows.append(np.full(len(ROW_FIELDS), np.nan))
            hruns.append({"seed": s, "status": "failed", "error": "synthetic failure %d" % s})
            continue
        hruns.append({"seed": s, "status": "ok", "error": None})
        rows.append(r["row"])
        for d in SYN_DESIGNS:
            e, v = r[d + ".err"], r[d + ".var"]
            arrays[d + ".sum_err"] += e
            arrays[d + ".sum_err2"] += e * e
            arrays[d + ".sum_var"] += v
            arrays[d + ".sum_nees1"] += e * e / v
            for gi, (_, g) in enumerate(design_groups(d)):
                arrays[d + ".sum_nees_group"][:, gi] += np.sum(e[:, g] ** 2 / v[:, g], axis=1)
            arrays[d + ".sum_nis_baro"] += r[d + ".nisbaro"]
            arrays[d + ".n_baro"] += r[d + ".nbaro"]
            arrays[d + ".sum_nis_pr"] += r[d + ".nis"]
            arrays[d + ".n_pr"] += r[d + ".npr"]
            arrays[d + ".sum_nis_prr"] += 2.0 * r[d + ".nis"]
            arrays[d + ".n_prr"] += r[d + ".npr"]
        arrays["none.sum_err"] += r["none"]
        arrays["none.sum_err2"] += r["none"] ** 2
    arrays["runs"] = np.array(rows)
    header = {"format": "igi-campaign-block", "version": 2, "software_version": "syn",
              "precision": "double", "scenario": SHORT, "sets": list(spec.sets),
              "linearization": spec.linearization, "designs": list(SYN_DESIGNS),
              "seed_first": spec.seed_first, "seed_count": spec.seed_count,
              "n_ok": sum(1 for x in hruns if x["status"] == "ok"), "runs": hruns,
              "n_cycles": K_SYN, "windows": {"pre_jam_start_s": 20.0, "jam": [[80.0, 110.0]]},
              "states": STATES, "groups": {d: dict(design_groups(d)) for d in SYN_DESIGNS},
              "run_fields": ROW_FIELDS}
    return blockfile.write_block(header, arrays)


def case_aggregation_matches_numpy(exe, work):
    """The reduction of three synthetic blocks (8 + 8 + 4 runs, two failed) equals numpy's
    statistics of the 18 ok runs' arrays, and the ensemble mean lies within 4 standard
    errors of the known MU."""
    fake = fake_bin(work)
    d, scen = make_definition(designs=list(SYN_DESIGNS))
    out = os.path.join(work, "camp")
    camp = runner.prepare(d, scen, out, fake)
    failed = {5, 12}
    seeds = list(range(1, 21))
    runs = synthetic_runs(seeds, failed)
    specs = plan.blocks(d)
    check([s.seed_count for s in specs] == [8, 8, 4], "blocks %s" % [s.name for s in specs])
    for spec in specs:
        with open(os.path.join(out, "blocks", spec.name), "wb") as fh:
            fh.write(synthetic_block(spec, runs))
    runner.finish(camp, out, report=False)
    st = json.loads(read(os.path.join(out, "stats.json")))
    ok = [s for s in seeds if s not in failed]
    n = len(ok)
    lin = st["points"][0]["lin"]["legacy"]
    check(lin["runs"] == {"requested": 20, "ok": 18, "failed": 2}, "runs %s" % lin["runs"])
    rt = 1e-8   # stats.json holds 9 significant digits
    t = np.arange(K_SYN) * 5.0
    pre = (t >= 20.0) & (t < 80.0)
    for where in (st, st["points"][0]):   # the true path's feet per radian, per cycle
        close(where["ft_per_rad_e"], 1.5e7 + 1000.0 * np.arange(K_SYN), rt, "ft_per_rad_e")
        close(where["ft_per_rad_n"], 2.09e7 + 2000.0 * np.arange(K_SYN), rt, "ft_per_rad_n")
        check(where["jam_windows_s"] == [[80.0, 110.0]], "jam windows %r" % where["jam_windows_s"])
    for dname in SYN_DESIGNS:
        e = np.stack([runs[s][dname + ".err"] for s in ok])
        v = np.stack([runs[s][dname + ".var"] for s in ok])
        de = lin["designs"][dname]
        check(de["n_runs"] == n, "n_runs %d" % de["n_runs"])
        pc = de["per_cycle"]
        close(pc["mean_err"], e.mean(axis=0), rt, dname + " mean_err")
        close(pc["rms_err"], np.sqrt((e * e).mean(axis=0)), rt, dname + " rms_err")
        close(pc["rms_sigma"], np.sqrt(v.mean(axis=0)), rt, dname + " rms_sigma")
        close(pc["nees"], (e * e / v).mean(axis=0), rt, dname + " nees")
        close(de["nees_band95_state"], [dist.chi2_ppf(0.025, n) / n, dist.chi2_ppf(0.975, n) / n],
              rt, "state band")
        check(sorted(de["groups"]) == sorted(n for n, _ in design_groups(dname)),
              "%s groups %s" % (dname, sorted(de["groups"])))
        for gname, g in design_groups(dname):
            ge = de["groups"][gname]
            an = np.sum(e[:, :, g] ** 2 / v[:, :, g], axis=2).mean(axis=0)
            close(ge["anees"], an, rt, "%s %s anees" % (dname, gname))
            check(ge["dim"] == len(g), "dim")
            band = [dist.chi2_ppf(0.025, n * len(g)) / n, dist.chi2_ppf(0.975, n * len(g)) / n]
            close(ge["band95"], band, rt, "band")
            w = ge["windows"]["pre_jam"]
            close([w["anees"]], [an[pre].mean()], rt, "pre_jam anees")
            inside = np.mean((an[pre] >= band[0]) & (an[pre] <= band[1]))
            close([w["frac_cycles_in_band"]], [inside], rt, "frac in band")
            x = an[pre].mean()
            want = ("overconfident" if x > band[1] else "underconfident" if x < band[0]
                    else "consistent")
            check(w["verdict"] == want, "verdict %s, expected %s" % (w["verdict"], want))
        nis = np.sum([runs[s][dname + ".nis"] for s in ok], axis=0)
        cnt = np.sum([runs[s][dname + ".npr"] for s in ok], axis=0)
        close(de["nis"]["pr"]["per_cycle"], nis / cnt, rt, "nis pr")
        close(de["nis"]["prr"]["per_cycle"], 2.0 * nis / cnt, rt, "nis prr")
        if dname == "D":    # the baro measurement's NIS: D's alone
            nb = np.sum([runs[s]["D.nisbaro"] for s in ok], axis=0)
            close(de["nis"]["baro"]["per_cycle"], nb / n, rt, "nis baro")
            check(de["nis"]["baro"]["windows"]["jam"]["nis"] is not None, "baro NIS in jamming")
        else:
            check("baro" not in de["nis"], "%s has a baro NIS" % dname)
        # The known moments: the grand mean of 18 x 30 x n errors within 4 standard errors.
        m = float(np.mean(pc["mean_err"]))
        se = SD / math.sqrt(e.size)
        check(abs(m - MU) < 4.0 * se, "grand mean %g, known %g (se %g)" % (m, MU, se))
        rms = float(np.sqrt(np.mean(np.square(pc["rms_err"]))))
        check(abs(rms - math.hypot(MU, SD)) < 0.05, "grand rms %g, known %g"
              % (rms, math.hypot(MU, SD)))
        rows = np.stack([runs[s]["row"] for s in ok])
        col = rows[:, ROW_FIELDS.index(dname + ".jam_peak_abs_dh_ft")]
        j = de["jam"]["peak_abs_dh_ft"]
        close([j["mean"], j["median"], j["p90"], j["p99"], j["min"], j["max"]],
              [col.mean(), *np.percentile(col, [50, 90, 99]), col.min(), col.max()], rt,
              "jam distribution")
        check(j["n"] == n, "jam n")
        he = (rows[:, ROW_FIELDS.index(dname + ".held_est")]
              - rows[:, ROW_FIELDS.index(dname + ".held_true")])
        close([de["jam"]["held_err"]["median"]], [np.median(he)], rt, "held_err")
    rows = np.stack([runs[s]["row"] for s in ok])

    def col(name):
        return rows[:, ROW_FIELDS.index(name)]

    h = [col(x + ".jam_peak_abs_dh_ft") for x in "ABC"]
    k = int(np.sum((h[0] < h[1]) & (h[0] < h[2])))
    pr = lin["probabilities"]["A_smallest_peak_abs_dh"]
    check(pr["k"] == k and pr["n"] == n, "probability k %d n %d, expected %d %d"
          % (pr["k"], pr["n"], k, n))
    close(pr["ci95"], dist.clopper_pearson(k, n), rt, "Clopper-Pearson")
    diff = col("C.jam_peak_abs_dh_ft") - col("B.jam_peak_abs_dh_ft")
    half = dist.t_ppf(0.975, n - 1) * np.std(diff, ddof=1) / math.sqrt(n)
    pa = lin["paired"]["C_minus_B_peak_abs_dh_ft"]
    close([pa["mean"], pa["ci95"][0], pa["ci95"][1], pa["median"]],
          [diff.mean(), diff.mean() - half, diff.mean() + half, np.median(diff)], rt, "paired")
    # D against A: the paired differences, the probabilities, the goal ratios
    for what, field in (("dh_ft", "jam_peak_abs_dh_ft"), ("dvz_fps", "jam_peak_abs_dvz_fps")):
        a, dd = col("A." + field), col("D." + field)
        diff = dd - a
        half = dist.t_ppf(0.975, n - 1) * np.std(diff, ddof=1) / math.sqrt(n)
        pa = lin["paired"]["D_minus_A_peak_abs_" + what]
        close([pa["mean"], pa["ci95"][0], pa["ci95"][1], pa["median"]],
              [diff.mean(), diff.mean() - half, diff.mean() + half, np.median(diff)], rt,
              "paired D - A " + what)
        pr = lin["probabilities"]["D_%s_below_A" % what.split("_")[0]]
        k = int(np.sum(dd < a))
        check(pr["k"] == k and pr["n"] == n, "D below A %s: k %d n %d, expected %d %d"
              % (what, pr["k"], pr["n"], k, n))
        ratio = lin["paired"]["D_over_A_peak_abs_" + what]
        close([ratio["median"], ratio["p90"]],
              [np.median(dd) / np.median(a), np.percentile(dd, 90) / np.percentile(a, 90)],
              rt, "D / A " + what)
    try:
        from scipy import stats as ss
    except ImportError:
        ss = None
    if ss is not None:
        close(pr["ci95"], [ss.beta.ppf(0.025, k, n - k + 1), ss.beta.ppf(0.975, k + 1, n - k)],
              rt, "Clopper-Pearson against scipy")
        close([half], [ss.t.ppf(0.975, n - 1) * np.std(diff, ddof=1) / math.sqrt(n)], 1e-10,
              "t interval against scipy")
    close(lin["none"]["per_cycle"]["rms_err"],
          np.sqrt(np.mean([runs[s]["none"] ** 2 for s in ok], axis=0)), rt, "none rms")
    errs = st["points"][0]["errors"]
    check(errs == ["synthetic failure 5", "synthetic failure 12"], "errors %s" % errs)
    camp = runner.load_campaign(out)
    fails = [r["seed"] for r in camp["runs"] if r["status"] == "failed"]
    check(fails == [5, 12], "campaign.json failed runs %s" % fails)


def case_quantiles_match_scipy(exe, work):
    """dist.py's chi-square, beta, t and normal quantiles, the ANEES bands and the
    Clopper-Pearson intervals against scipy.stats, 1e-10 relative (chi-square dof
    0.5 .. 1e7; beta shapes 0.5 .. 5e4; t dof 1 .. 1e6); bad arguments refused."""
    try:
        from scipy import stats as ss
    except ImportError as e:
        raise Skip("scipy not importable: %s" % e) from e
    worst = 0.0
    for dof in (0.5, 1, 2, 3, 5, 10, 17, 30, 51, 100, 300, 1000, 3000, 1e4, 1e5, 1e6, 1e7):
        ps = [0.001, 0.025, 0.3, 0.5, 0.7, 0.975, 0.999]
        if dof <= 1e6:   # scipy's own far tail at dof 1e7 is off by ~1e-7 (checked by hand)
            ps += [1e-10, 1 - 1e-10]
        for p in ps:
            a, b = dist.chi2_ppf(p, float(dof)), ss.chi2.ppf(p, dof)
            worst = max(worst, abs(a - b) / b)
            check(abs(a - b) <= 1e-10 * b, "chi2_ppf(%g, %g) = %r, scipy %r" % (p, dof, a, b))
    for a_, b_ in ((0.5, 0.5), (1, 1), (1, 20), (3, 18), (20, 1), (50, 51), (500, 501),
                   (1, 1000), (1000, 1), (5000, 5001), (0.5, 5e4), (2e4, 3e4), (12, 3)):
        for p in (0.001, 0.025, 0.5, 0.975, 0.999):
            a, b = dist.beta_ppf(p, float(a_), float(b_)), ss.beta.ppf(p, a_, b_)
            check(abs(a - b) <= 1e-10 * b, "beta_ppf(%g, %g, %g) = %r, scipy %r"
                  % (p, a_, b_, a, b))
    for dof in (1, 2, 3, 5, 10, 19, 30, 100, 499, 1000, 1e4, 1e5, 1e6):
        for p in (0.001, 0.025, 0.3, 0.6, 0.975, 0.999):
            a, b = dist.t_ppf(p, float(dof)), ss.t.ppf(p, dof)
            check(abs(a - b) <= 1e-10 * abs(b), "t_ppf(%g, %g) = %r, scipy %r"
                  % (p, dof, a, b))
    for p in (1e-12, 1e-5, 0.025, 0.3, 0.9, 0.975):
        a, b = dist.normal_ppf(p), ss.norm.ppf(p)
        check(abs(a - b) <= 1e-12 * abs(b), "normal_ppf(%g) = %r, scipy %r" % (p, a, b))
    for n_runs, dim in ((1, 1), (20, 3), (20, 2), (500, 3), (1000, 1), (100000, 3)):
        band = dist.chi2_band95(n_runs, dim)
        want = [ss.chi2.ppf(0.025, n_runs * dim) / n_runs,
                ss.chi2.ppf(0.975, n_runs * dim) / n_runs]
        check(all(abs(a - b) <= 1e-10 * b for a, b in zip(band, want, strict=True)),
              "chi2_band95(%d, %d) = %r, scipy %r" % (n_runs, dim, band, want))
    for k, n in ((0, 10), (10, 10), (3, 20), (500, 1000), (1, 100000)):
        lo, hi = dist.clopper_pearson(k, n)
        slo = 0.0 if k == 0 else ss.beta.ppf(0.025, k, n - k + 1)
        shi = 1.0 if k == n else ss.beta.ppf(0.975, k + 1, n - k)
        check(abs(lo - slo) <= 1e-10 * slo and abs(hi - shi) <= 1e-10 * shi,
              "clopper_pearson(%d, %d) = %r, scipy %r" % (k, n, [lo, hi], [slo, shi]))
    for f, args in ((dist.chi2_ppf, (0.0, 3.0)), (dist.chi2_ppf, (0.5, 0.0)),
                    (dist.beta_ppf, (1.0, 2.0, 2.0)), (dist.t_ppf, (0.5, -1.0)),
                    (dist.clopper_pearson, (5, 3))):
        try:
            f(*args)
        except ValueError:
            continue
        raise Failure("%s%r accepted" % (f.__name__, args))
    print("worst chi2 relative difference %.2e" % worst)


def case_block_reader_refuses(exe, work):
    """Bad blocks are refused with a message naming the file and the fault: magic, header
    JSON, version, a missing key, run list, offsets, shapes, size."""
    d, _ = make_definition(seeds={"first": 1, "count": 3}, block_size=3)
    spec = plan.blocks(d)[0]
    good = synthetic_block(spec, synthetic_runs([1, 2, 3], set()))
    blk = blockfile.parse_block(good, "good.blk")
    check(blk["A.sum_err"].shape == (K_SYN, 17) and blk.header["n_ok"] == 3, "good block")
    nl = good.index(b"\n", len(blockfile.MAGIC))
    head = json.loads(good[len(blockfile.MAGIC):nl])
    body = good[nl + 1:]

    def with_header(mod):
        h = json.loads(json.dumps(head))
        mod(h)
        return blockfile.MAGIC + json.dumps(h).encode() + b"\n" + body

    def set_(key, val):
        return lambda h: h.__setitem__(key, val)

    def shift_offset(h):
        h["arrays"][3]["offset"] += 8

    def bad_shape(h):   # the same size, transposed
        a = [x for x in h["arrays"] if x["name"] == "A.sum_err"][0]
        a["shape"] = a["shape"][::-1]

    bad = {
        "magic": (b"IGICAMP 2\n" + good[len(blockfile.MAGIC):], "IGICAMP 1"),
        "json": (blockfile.MAGIC + b"{not json\n" + body, "not JSON"),
        "version": (with_header(set_("version", 1)), "block version 1"),
        "groups_old": (with_header(lambda h: h.__setitem__("groups", {
            "position": [0, 1, 2], "velocity": [3, 4, 5], "attitude": [6, 7, 8],
            "clock": [9, 10], "altimeter": {"A": [15, 16]}})), "groups"),
        "groups_order": (with_header(lambda h: h["groups"].__setitem__("D", dict(
            reversed(list(h["groups"]["D"].items()))))), "groups of design D"),
        "groups_index": (with_header(lambda h: h["groups"]["B"].__setitem__(
            "altimeter", [16])), "groups.B.altimeter"),
        "groups_columns": (with_header(lambda h: h["groups"]["A"].__setitem__(
            "accelerometer", [11, 12])), "A.sum_nees_group has shape"),
        "missing_key": (with_header(lambda h: h.pop("n_cycles")), "n_cycles"),
        "n_ok": (with_header(set_("n_ok", 2)), "n_ok"),
        "designs": (with_header(set_("designs", ["B", "A"])), "designs"),
        "offset": (with_header(shift_offset), "offset"),
        "shape": (with_header(bad_shape), "A.sum_err has shape"),
        "truncated": (good[:-8], "bytes"),
        "longer": (good + b"\0" * 8, "bytes"),
    }
    for name, (data, word) in bad.items():
        try:
            blockfile.parse_block(data, "bad_%s.blk" % name)
        except blockfile.BlockError as e:
            check("bad_%s.blk" % name in str(e) and word in str(e),
                  "%s: message %r lacks %r" % (name, str(e), word))
            continue
        raise Failure("block with a bad %s accepted" % name)


def case_definition_errors_name_the_key(exe, work):
    """A bad campaign file names the file and the key; a bad flag names the flag; exit 2,
    nothing written."""
    fake = fake_bin(work)
    cases = {
        "colour: blue\n": "key 'colour'",
        "seeds: {first: 1, count: 0}\n": "key 'seeds.count'",
        "seeds: {first: 1, count: 1000001}\n": "must be in 1..1000000, got 1000001",
        "seeds: {first: -1, count: 3}\n": "key 'seeds.first'",
        "designs: [A, E]\n": "key 'designs'",
        "linearizations: [legacy, legacy]\n": "key 'linearizations'",
        "block_size: 0\n": "key 'block_size'",
        "grid: {'jamming[0].start_s': []}\n": "key 'grid.jamming[0].start_s'",
        "grid: {'not a key': [1]}\n": "key 'grid'",
        "set: {gps.sigma_pr_ft: [1, 2]}\n": "key 'set.gps.sigma_pr_ft'",
        "set: {a.b: 1}\ngrid: {a.b: [1, 2]}\n": "key 'grid'",
        "keep_runs: 3\n": "key 'keep_runs'",
        "scenario: nowhere.yaml\n": "key 'scenario'",
        "seeds: [1, 2\n": "not valid YAML",
    }
    for i, (text, word) in enumerate(cases.items()):
        path = os.path.join(work, "bad%d.yaml" % i)
        with open(path, "w") as fh:
            if not text.startswith("scenario"):
                fh.write("scenario: %s\n" % SHORT)
            fh.write(text)
        out = os.path.join(work, "out%d" % i)
        p = campaign_cli(["run", path, "--out", out, "--exe", fake, "--no-progress"], expect=2)
        check(path in p.stderr and word in p.stderr,
              "%r: message %r lacks the file and %r" % (text, p.stderr, word))
        check(not os.path.exists(os.path.join(out, "campaign.json")), "%r wrote" % text)
    flags = {("--seeds", "5"): "--seeds '5'", ("--seeds", "1:0"): "--seeds",
             ("--designs", "A,X"): "--designs 'A,X'", ("--block-size", "x"): "--block-size",
             ("--set", "novalue"): "--set 'novalue'", ("--grid", "k=1,,2"): "--grid 'k=1,,2'",
             ("--workers", "0"): "--workers '0'", ("--exe", "/nonexistent"): "--exe",
             ("--linearizations", "exact"): "--linearizations"}
    for (flag, val), word in flags.items():
        args = ["run", "--scenario", SHORT, "--out", os.path.join(work, "outf"), flag, val,
                "--no-progress"]
        if flag != "--exe":
            args += ["--exe", fake]
        p = campaign_cli(args, expect=2)
        check(word in p.stderr, "%s %s: message %r lacks %r" % (flag, val, p.stderr, word))
    p = campaign_cli(["worker", os.path.join(work, "outf"), "--share", "3/3"], expect=2)
    check("--share '3/3'" in p.stderr, "share message %r" % p.stderr)
    p = campaign_cli(["reduce", os.path.join(work, "nothing")], expect=1)
    check("campaign.json" in p.stderr, "reduce message %r" % p.stderr)


def case_campaign_file_points_in_order(exe, work):
    """A campaign file (scenario relative to the file, fixed set, a 2 x 3 grid): the points
    are the grid's product with the first key slowest, each worker gets the fixed sets then
    the point's, numbers as written; the definition in campaign.json and stats.json is the
    file's, with the grid's order; flags override the file."""
    fake = fake_bin(work)
    sub = os.path.join(work, "defs")
    os.makedirs(sub)
    shutil.copy(SHORT, os.path.join(sub, "mission.yaml"))
    path = os.path.join(sub, "camp.yaml")
    with open(path, "w") as fh:
        fh.write("name: order test\nscenario: mission.yaml\ndesigns: [C, A]\n"
                 "linearizations: [best_estimate]\nseeds: {first: 5, count: 3}\n"
                 "block_size: 2\nset: {gps.sigma_pr_ft: 25, filter.design_c.scale_factor: "
                 "random_constant}\ngrid:\n  jamming[0].start_s: [35, 40]\n"
                 "  error_sources.e_po.x0_ft: [1.5e+2, -300, 900]\n")
    out = os.path.join(work, "camp")
    log = os.path.join(work, "calls.txt")
    campaign_cli(["run", path, "--out", out, "--exe", fake, "--workers", "1",
                  "--no-progress"], env={"FAKE_CALL_LOG": log}, expect=0)
    st = json.loads(read(os.path.join(out, "stats.json")))
    grid = [(p["grid"]["jamming[0].start_s"], p["grid"]["error_sources.e_po.x0_ft"])
            for p in st["points"]]
    check(grid == [("35", "150.0"), ("35", "-300"), ("35", "900"), ("40", "150.0"),
                   ("40", "-300"), ("40", "900")], "points %s" % grid)
    dd = st["definition"]
    check(dd["name"] == "order test" and dd["designs"] == ["A", "C"]
          and dd["scenario"] == "mission.yaml"
          and dd["grid_keys"] == ["jamming[0].start_s", "error_sources.e_po.x0_ft"]
          and dd["set"] == {"gps.sigma_pr_ft": "25",
                            "filter.design_c.scale_factor": "random_constant"},
          "definition %s" % dd)
    with open(log) as fh:
        calls = fh.read().split("\n")[:-1]
    check(len(calls) == 12 and calls[0] == (
        "5 best_estimate gps.sigma_pr_ft=25 filter.design_c.scale_factor=random_constant "
        "jamming[0].start_s=35 error_sources.e_po.x0_ft=150.0"), "calls %s" % calls[:2])
    check(sorted(st["points"][0]["lin"]["best_estimate"]["designs"]) == ["A", "C"], "designs")
    out2 = os.path.join(work, "camp2")
    campaign_cli(["run", path, "--out", out2, "--exe", fake, "--seeds", "1:2",
                  "--grid", "jamming[0].start_s=45", "--set", "gps.sigma_pr_ft=30",
                  "--no-progress"], expect=0)
    st = json.loads(read(os.path.join(out2, "stats.json")))
    check(len(st["points"]) == 3 and st["points"][0]["sets"]["gps.sigma_pr_ft"] == "30"
          and st["points"][0]["runs"]["requested"] == 2, "flags over the file: %s"
          % [p["sets"] for p in st["points"]])


def _run_fake(work, name, workers, extra=(), env=None):
    fake = fake_bin(work)
    out = os.path.join(work, name)
    args = ["run", "--scenario", SHORT, "--seeds", "1:30", "--block-size", "7",
            "--designs", "A,B,C", "--linearizations", "legacy,best_estimate",
            "--grid", "error_sources.e_po.x0_ft=100,900", "--out", out, "--exe", fake,
            "--workers", str(workers), "--no-progress"] + list(extra)
    campaign_cli(args, env=env, expect=0)
    return out


def case_identical_stats_1_and_2_workers(exe, work):
    """The same campaign with 1 and with 2 worker processes: byte-identical stats.json."""
    a = _run_fake(work, "w1", 1)
    b = _run_fake(work, "w2", 2)
    check(read(os.path.join(a, "stats.json")) == read(os.path.join(b, "stats.json")),
          "stats.json differs between 1 and 2 workers")
    names = sorted(os.listdir(os.path.join(a, "blocks")))
    check(len(names) == 2 * 2 * 5, "blocks %s" % names)
    st = json.loads(read(os.path.join(a, "stats.json")))
    check([p["grid"] for p in st["points"]] == [{"error_sources.e_po.x0_ft": "100"},
                                                {"error_sources.e_po.x0_ft": "900"}],
          "points' order")
    check(st["points"][0]["lin"]["legacy"]["designs"]["A"]["n_runs"] == 30, "n_runs")


def case_resume_after_kill_identical(exe, work):
    """A campaign killed (SIGKILL) while its second block flies keeps its first block;
    `resume DIR` flies only the rest and gives stats.json byte-identical to an unbroken
    run."""
    ref = _run_fake(work, "ref", 1)
    fake = fake_bin(work)
    out = os.path.join(work, "killed")
    log = os.path.join(work, "calls.txt")
    args = ["run", "--scenario", SHORT, "--seeds", "1:30", "--block-size", "7",
            "--designs", "A,B,C", "--linearizations", "legacy,best_estimate",
            "--grid", "error_sources.e_po.x0_ft=100,900", "--out", out, "--exe", fake,
            "--workers", "1", "--no-progress"]
    p = campaign_cli(args, env={"FAKE_KILL_PARENT_SEED_FIRST": "8", "FAKE_CALL_LOG": log})
    check(p.returncode == -9, "killed campaign: exit %d\n%s" % (p.returncode, p.stderr))
    blocks = sorted(os.listdir(os.path.join(out, "blocks")))
    check(blocks == ["p0_legacy_s1.blk"], "blocks after the kill: %s" % blocks)
    check(not os.path.exists(os.path.join(out, "stats.json")), "stats.json after the kill")
    first = os.stat(os.path.join(out, "blocks", "p0_legacy_s1.blk"))
    os.remove(log)
    debris = os.path.join(out, "blocks", ".p0_legacy_s8.blk.tmp.99999")
    with open(debris, "wb") as fh:   # what a kill while writing a block leaves
        fh.write(b"IGICAMP 1\n{")
    campaign_cli(["resume", out, "--exe", fake, "--workers", "2", "--no-progress"],
                 env={"FAKE_CALL_LOG": log}, expect=0)
    with open(log) as fh:
        calls = sorted(fh.read().split("\n")[:-1])
    check(len(calls) == 19 and "1 legacy error_sources.e_po.x0_ft=100" not in calls,
          "resume flew %s" % calls)
    check(not os.path.exists(debris), "resume left the torn temporary file")
    again = os.stat(os.path.join(out, "blocks", "p0_legacy_s1.blk"))
    check((first.st_ino, first.st_mtime_ns) == (again.st_ino, again.st_mtime_ns),
          "the finished block was rewritten")
    check(read(os.path.join(ref, "stats.json")) == read(os.path.join(out, "stats.json")),
          "stats.json after resume differs from the unbroken run's")
    # A second resume has nothing to fly and rewrites the same stats.
    os.remove(log)
    campaign_cli(["resume", out, "--exe", fake, "--no-progress"], env={"FAKE_CALL_LOG": log},
                 expect=0)
    check(not os.path.exists(log), "a complete campaign flew blocks again")
    check(read(os.path.join(ref, "stats.json")) == read(os.path.join(out, "stats.json")),
          "stats.json after a second resume differs")
    # `run` with the same definition onto the directory is a resume; another is refused.
    campaign_cli(args, expect=0)
    p = campaign_cli(args[:4] + ["1:31"] + args[5:], expect=1)
    check("another campaign" in p.stderr, "another campaign's message %r" % p.stderr)


def case_slurm_shares_then_reduce(exe, work):
    """prepare, then `worker DIR --share I/3` for I = 2, 0, 1 (the tasks of an array job),
    then reduce: the same stats.json as one run."""
    ref = _run_fake(work, "ref", 2)
    fake = fake_bin(work)
    out = os.path.join(work, "shares")
    campaign_cli(["prepare", "--scenario", SHORT, "--seeds", "1:30", "--block-size", "7",
                  "--designs", "A,B,C", "--linearizations", "legacy,best_estimate",
                  "--grid", "error_sources.e_po.x0_ft=100,900", "--out", out, "--exe", fake],
                 expect=0)
    p = campaign_cli(["reduce", out], expect=1)
    check("not there yet" in p.stderr, "reduce before the shares: %r" % p.stderr)
    for i in (2, 0, 1):
        campaign_cli(["worker", out, "--share", "%d/3" % i, "--exe", fake, "--no-progress"],
                     expect=0)
    campaign_cli(["reduce", out], expect=0)
    check(read(os.path.join(ref, "stats.json")) == read(os.path.join(out, "stats.json")),
          "stats.json of the shares differs from one run's")


def case_dask_local_cluster_identical(exe, work):
    """The campaign on a Dask LocalCluster (2 worker processes) through --scheduler: the
    same stats.json bytes as the local process pool, with at most 2 x 2 blocks in flight
    at any time (20 blocks)."""
    try:
        import distributed
    except ImportError as e:
        raise Skip("dask distributed not importable: %s" % e) from e
    ref = _run_fake(work, "ref", 2)
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None, silence_logs=40)
    try:
        fake = fake_bin(work)
        d, scen = definition.from_sources(
            scenario=SHORT, designs="A,B,C", linearizations="legacy,best_estimate",
            seeds="1:30", grids=["error_sources.e_po.x0_ft=100,900"], block_size="7")
        check(d == definition.from_public(
            runner.load_campaign(ref)["definition"]), "definitions differ")
        out = os.path.join(work, "dask")
        # The campaign as its YAML file would spell it (run_campaign validates it).
        raw = {"scenario": os.path.relpath(scen, ROOT), "designs": ["A", "B", "C"],
               "linearizations": ["best_estimate", "legacy"],
               "seeds": {"first": 1, "count": 30}, "block_size": 7,
               "grid": {"error_sources.e_po.x0_ft": [100, 900]}}
        # Count the blocks in flight (submitted, result not yet taken) at every submit.
        counts = {"submitted": 0, "max_in_flight": 0}
        released = set()   # keys (a future may be released more than once)
        submit, release = distributed.Client.submit, distributed.Future.release

        def counting_submit(self, *a, **kw):
            counts["submitted"] += 1
            counts["max_in_flight"] = max(counts["max_in_flight"],
                                          counts["submitted"] - len(released))
            return submit(self, *a, **kw)

        def counting_release(self, *a, **kw):
            released.add(self.key)
            return release(self, *a, **kw)

        distributed.Client.submit = counting_submit
        distributed.Future.release = counting_release
        try:
            runner.run_campaign(raw, out, scheduler=cluster.scheduler_address, exe=fake,
                                progress=False, report=False, base_dir=ROOT)
        finally:
            distributed.Client.submit, distributed.Future.release = submit, release
    finally:
        cluster.close()
    check(counts["submitted"] == 20 and 1 <= counts["max_in_flight"] <= 4,
          "Dask blocks in flight: %s (at most 2 x 2 worker threads)" % counts)
    check(read(os.path.join(ref, "stats.json")) == read(os.path.join(out, "stats.json")),
          "stats.json on Dask differs from the local pool's")
    sess = runner.load_campaign(out)["sessions"][-1]
    check(sess["scheduler"] == cluster.scheduler_address and sess["runs_flown"] == 120,
          "session %s" % sess)


FAIL_ENV = {"FAKE_FAIL_SEEDS": "3,4", "FAKE_CRASH_SEED_FIRST": "11"}


def _fail_args(out, fake):
    return ["run", "--scenario", SHORT, "--seeds", "1:20", "--block-size", "5",
            "--designs", "A,C", "--linearizations", "legacy",
            "--grid", "jamming[0].start_s=30,unflyable", "--out", out, "--exe", fake,
            "--no-progress"]


def case_dask_failures_identical(exe, work):
    """Runs that fail in flight (their messages name the scenario file), a worker that
    crashes (its message too) and a refused grid point, on a Dask LocalCluster: the task's
    temporary scenario path is put back, so stats.json is byte-identical to the local
    pool's and campaign.json's per-run status (with the messages) is the same."""
    try:
        import distributed
    except ImportError as e:
        raise Skip("dask distributed not importable: %s" % e) from e
    fake = fake_bin(work)
    ref = os.path.join(work, "local")
    campaign_cli(_fail_args(ref, fake) + ["--workers", "2"], env=FAIL_ENV, expect=0)
    os.environ.update(FAIL_ENV)   # the cluster's processes (and their workers) inherit it
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None, silence_logs=40)
    try:
        out = os.path.join(work, "dask")
        campaign_cli(_fail_args(out, fake) + ["--scheduler", cluster.scheduler_address],
                     expect=0)
    finally:
        cluster.close()
        for k in FAIL_ENV:
            del os.environ[k]
    st = json.loads(read(os.path.join(out, "stats.json")))
    check(st["points"][0]["errors"][0].startswith(SHORT + ":3: seed 3:"),
          "Dask run errors %s" % st["points"][0]["errors"])
    check(SHORT + ": seed 11: out of memory" in st["points"][0]["errors"][2],
          "Dask crash message %s" % st["points"][0]["errors"])
    check(read(os.path.join(ref, "stats.json")) == read(os.path.join(out, "stats.json")),
          "stats.json on Dask differs from the local pool's")
    runs_l = runner.load_campaign(ref)["runs"]
    runs_d = runner.load_campaign(out)["runs"]
    check(runs_l == runs_d and len(runs_d) == 40, "campaign.json runs differ")
    hdr = blockfile.read_block(os.path.join(out, "blocks", "p0_legacy_s1.blk")).header
    check(hdr["scenario"] == SHORT, "the Dask block's scenario %r" % hdr["scenario"])


def case_keep_runs_with_scheduler_refused(exe, work):
    """--keep-runs with --scheduler is refused before anything is made (exit 2): the
    workers would write the runs' outputs to a path of the client."""
    fake = fake_bin(work)
    out = os.path.join(work, "kr")
    p = campaign_cli(["run", "--scenario", SHORT, "--seeds", "1:4", "--keep-runs",
                      "--scheduler", "tcp://127.0.0.1:9", "--out", out, "--exe", fake,
                      "--no-progress"], expect=2)
    check("keep_runs" in p.stderr and "--scheduler" in p.stderr, "message %r" % p.stderr)
    check(not os.path.exists(out), "the campaign directory was made")


def case_other_worker_build_refused(exe, work):
    """campaign.json records the worker's build (software_version, precision) at prepare;
    a resume or a share with another build is refused leaving the blocks alone, and a
    block of another build in the directory is not one of the campaign's: it is flown
    again."""
    fake = fake_bin(work)
    out = os.path.join(work, "build")
    args = ["prepare", "--scenario", SHORT, "--seeds", "1:12", "--block-size", "6",
            "--designs", "A,B,C", "--linearizations", "legacy", "--out", out, "--exe", fake]
    campaign_cli(args, expect=0)
    camp = runner.load_campaign(out)
    check((camp["software_version"], camp["precision"]) == ("fake-1.0", "double"),
          "campaign.json build %r %r" % (camp["software_version"], camp["precision"]))
    campaign_cli(["worker", out, "--share", "0/2", "--exe", fake, "--no-progress"], expect=0)
    blocks = sorted(os.listdir(os.path.join(out, "blocks")))
    check(blocks == ["p0_legacy_s1.blk"], "blocks %s" % blocks)
    before = read(os.path.join(out, "blocks", "p0_legacy_s1.blk"))
    for cmd in (["resume", out], ["worker", out, "--share", "1/2"]):
        p = campaign_cli(cmd + ["--exe", fake, "--no-progress"],
                         env={"FAKE_BUILD": "fake-2.0"}, expect=1)
        check("fake-2.0 double" in p.stderr and "fake-1.0 double" in p.stderr,
              "%s message %r" % (cmd[0], p.stderr))
    check(sorted(os.listdir(os.path.join(out, "blocks"))) == blocks and
          read(os.path.join(out, "blocks", "p0_legacy_s1.blk")) == before,
          "a refused build touched the blocks")
    # a block of another build put in the directory is flown again
    other = subprocess.run([fake, "--scenario", SHORT, "--linearization", "legacy",
                            "--designs", "A,B,C", "--seeds", "7:6", "--out", "-"],
                           stdout=subprocess.PIPE, env=dict(os.environ, FAKE_BUILD="fake-2.0"),
                           check=True).stdout
    with open(os.path.join(out, "blocks", "p0_legacy_s7.blk"), "wb") as fh:
        fh.write(other)
    log = os.path.join(work, "calls.txt")
    campaign_cli(["resume", out, "--exe", fake, "--no-progress"], env={"FAKE_CALL_LOG": log},
                 expect=0)
    with open(log) as fh:
        check(fh.read() == "7 legacy \n", "resume did not fly the foreign block again")
    hdr = blockfile.read_block(os.path.join(out, "blocks", "p0_legacy_s7.blk")).header
    check(hdr["software_version"] == "fake-1.0", "block s7 %r" % hdr["software_version"])


def case_failures_recorded_not_fatal(exe, work):
    """A grid point the scenario reader refuses, runs that fail in flight and a worker
    process that crashes are recorded with their messages; the campaign completes, and a
    resume retries only the crashed block."""
    fake = fake_bin(work)
    out = os.path.join(work, "fail")
    args = ["run", "--scenario", SHORT, "--seeds", "1:20", "--block-size", "5",
            "--designs", "A,C", "--linearizations", "legacy",
            "--grid", "jamming[0].start_s=30,unflyable", "--out", out, "--exe", fake,
            "--workers", "2", "--no-progress"]
    campaign_cli(args, env={"FAKE_FAIL_SEEDS": "3,4", "FAKE_CRASH_SEED_FIRST": "11"}, expect=0)
    st = json.loads(read(os.path.join(out, "stats.json")))
    p0, p1 = st["points"]
    check(p0["runs"] == {"requested": 20, "ok": 13, "failed": 7}, "point 0 runs %s" % p0["runs"])
    check(p0["errors"][0].startswith(SHORT + ":3: seed 3: the filter refused") and
          "out of memory" in p0["errors"][2], "point 0 errors %s" % p0["errors"])
    check(p1["runs"] == {"requested": 20, "ok": 0, "failed": 20} and p1["lin"] == {},
          "point 1 %s" % p1["runs"])
    check("scenario refused" in p1["errors"][0] and "jamming[0].start_s" in p1["errors"][0],
          "point 1 errors %s" % p1["errors"])
    check(p0["lin"]["legacy"]["designs"]["A"]["n_runs"] == 13, "n_runs")
    check(p0["lin"]["legacy"]["probabilities"]["A_smallest_peak_abs_dh"] is None
          and p0["lin"]["legacy"]["probabilities"]["C_dvz_above_ins"]["n"] == 13,
          "probabilities with designs A, C")
    camp = runner.load_campaign(out)
    check(camp["points"][1]["check"] == "refused", "campaign.json points %s" % camp["points"])
    failed = {(r["point"], r["seed"]): r["error"] for r in camp["runs"]
              if r["status"] == "failed"}
    check(len(failed) == 27 and "exit 1" in failed[(0, 12)], "failed runs %s" % failed)
    blocks = sorted(os.listdir(os.path.join(out, "blocks")))
    check("p0_legacy_s11.blk.failed" in blocks and not any(b.startswith("p1") for b in blocks),
          "blocks %s" % blocks)
    log = os.path.join(work, "calls.txt")
    campaign_cli(["resume", out, "--exe", fake, "--no-progress"],
                 env={"FAKE_FAIL_SEEDS": "3,4", "FAKE_CALL_LOG": log}, expect=0)
    with open(log) as fh:
        calls = fh.read()
        check(calls == "11 legacy jamming[0].start_s=30\n",
              "resume did not retry only the crashed block: %r" % calls)
    st = json.loads(read(os.path.join(out, "stats.json")))
    check(st["points"][0]["runs"]["ok"] == 18, "after the retry %s" % st["points"][0]["runs"])


# ------------------------------------------------------------------ the real worker

def case_real_small_campaign(exe, work):
    """20 seeds of the 60-s mission, designs A, B, C, legacy, with the real worker (and
    --keep-runs): sane statistics (n_runs 20, finite ANEES and bands), every run's igi-sim
    outputs kept, and the per-run figures of one seed equal to igi-sim's summary.json."""
    exe = real_exe(exe)
    sim = os.path.join(os.path.dirname(exe), "igi-sim")
    out = os.path.join(work, "real")
    campaign_cli(["run", "--scenario", SHORT, "--seeds", "1:20", "--block-size", "10",
                  "--designs", "A,B,C", "--linearizations", "legacy", "--out", out,
                  "--exe", exe, "--workers", "2", "--no-progress", "--keep-runs"], expect=0)
    runs_dir = os.path.join(out, "runs", "p0_legacy")
    kept = sorted(os.listdir(runs_dir))
    check(kept == sorted("seed_%d" % k for k in range(1, 21)), "kept runs %s" % kept)
    check(os.path.isfile(os.path.join(runs_dir, "seed_7", "summary.json")), "kept summary")
    st = json.loads(read(os.path.join(out, "stats.json")))
    lin = st["points"][0]["lin"]["legacy"]
    for dname in "ABC":
        de = lin["designs"][dname]
        check(de["n_runs"] == 20, "%s n_runs %d" % (dname, de["n_runs"]))
        for gname, g in de["groups"].items():
            check(all(x is not None and math.isfinite(x) and x >= 0 for x in g["anees"]),
                  "%s %s anees not finite" % (dname, gname))
            check(0 < g["band95"][0] < g["dim"] < g["band95"][1], "%s band" % gname)
        check(all(x is not None and x > 0 for x in np.ravel(de["per_cycle"]["rms_sigma"])),
              "rms_sigma")
    seed = 7
    p = subprocess.run([sim, "--scenario", SHORT, "--seed", str(seed), "--linearization",
                        "legacy", "--design", "all", "--quiet", "--out",
                        os.path.join(work, "sim")], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True, check=False)
    check(p.returncode == 0, "igi-sim: %s" % p.stderr)
    with open(os.path.join(work, "sim", "summary.json")) as fh:
        summ = json.load(fh)
    blk = blockfile.read_block(os.path.join(out, "blocks", "p0_legacy_s1.blk"))
    row = blk["runs"][seed - 1]
    fields = blk.header["run_fields"]
    pairs = [("seed", float(seed))]
    for dname in "ABC":
        for f in ("jam_peak_abs_dh_ft", "jam_min_dh_ft", "jam_max_dh_ft",
                  "jam_peak_abs_dvz_fps", "prejam_rms_east_ft", "prejam_rms_north_ft",
                  "prejam_rms_dh_ft", "prejam_mean_north_ft"):
            pairs.append(("%s.%s" % (dname, f), summ[dname][f]))
        pairs.append((dname + ".rejected", summ[dname]["rejected_measurements"]))
    pairs.append(("B.held_est", summ["B"]["held_e_bh_ft"]))
    pairs.append(("C.held_est", summ["C"]["held_e_seff"]))
    pairs.append(("A.held_est", summ["A"]["held_e_hsf"]))
    pairs.append(("none.jam_peak_abs_dh_ft", summ["none"]["jam_peak_abs_dh_ft"]))
    pairs.append(("none.jam_peak_abs_dvz_fps", summ["none"]["jam_peak_abs_dvz_fps"]))
    compared = 0
    for name, want in pairs:
        got = float(row[fields.index(name)])
        if want is None:   # summary.json's null (e.g. an empty pre-jamming window)
            check(math.isnan(got), "seed %d %s: block %r, summary.json null" % (seed, name, got))
            continue
        # summary.json prints about 9 significant digits
        check(abs(got - want) <= 1e-8 * abs(want) + 1e-12,
              "seed %d %s: block %r, summary.json %r" % (seed, name, got, want))
        compared += 1
    check(compared >= 20, "only %d figures compared" % compared)


def case_real_identical_1_and_2_workers(exe, work):
    """The real worker: 24 seeds of the 60-s mission in blocks of 5, both linearizations,
    with 1 and with 2 worker processes: byte-identical stats.json."""
    exe = real_exe(exe)
    outs = []
    for w in (1, 2):
        out = os.path.join(work, "w%d" % w)
        campaign_cli(["run", "--scenario", SHORT, "--seeds", "1:24", "--block-size", "5",
                      "--out", out, "--exe", exe, "--workers", str(w), "--no-progress"],
                     expect=0)
        outs.append(read(os.path.join(out, "stats.json")))
    check(outs[0] == outs[1], "stats.json differs between 1 and 2 workers")


def case_real_refused_point(exe, work):
    """With the real worker and igi-sim: a grid point whose jamming window ends after the
    mission is refused by the scenario reader and recorded; the other point flies."""
    exe = real_exe(exe)
    sim = os.path.join(os.path.dirname(exe), "igi-sim")
    h = subprocess.run([sim, "--help"], stdout=subprocess.PIPE, universal_newlines=True,
                       check=False)
    if "--set" not in h.stdout:
        raise Skip("igi-sim has no --set yet")
    out = os.path.join(work, "refused")
    campaign_cli(["run", "--scenario", SHORT, "--seeds", "1:4", "--designs", "B,C",
                  "--linearizations", "legacy", "--grid", "jamming[0].end_s=55,90",
                  "--out", out, "--exe", exe, "--workers", "2", "--no-progress"], expect=0)
    st = json.loads(read(os.path.join(out, "stats.json")))
    p0, p1 = st["points"]
    check(p0["runs"]["ok"] == 4, "point 0 %s %s" % (p0["runs"], p0["errors"]))
    check(p1["runs"]["failed"] == 4 and "jamming[0].end_s" in p1["errors"][0],
          "point 1 %s %s" % (p1["runs"], p1["errors"]))


CASES = {
    "aggregation_matches_numpy": case_aggregation_matches_numpy,
    "quantiles_match_scipy": case_quantiles_match_scipy,
    "block_reader_refuses": case_block_reader_refuses,
    "definition_errors_name_the_key": case_definition_errors_name_the_key,
    "campaign_file_points_in_order": case_campaign_file_points_in_order,
    "identical_stats_1_and_2_workers": case_identical_stats_1_and_2_workers,
    "resume_after_kill_identical": case_resume_after_kill_identical,
    "slurm_shares_then_reduce": case_slurm_shares_then_reduce,
    "dask_local_cluster_identical": case_dask_local_cluster_identical,
    "failures_recorded_not_fatal": case_failures_recorded_not_fatal,
    "dask_failures_identical": case_dask_failures_identical,
    "keep_runs_with_scheduler_refused": case_keep_runs_with_scheduler_refused,
    "other_worker_build_refused": case_other_worker_build_refused,
    "real_small_campaign": case_real_small_campaign,
    "real_identical_1_and_2_workers": case_real_identical_1_and_2_workers,
    "real_refused_point": case_real_refused_point,
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--exe", default="", help="igi-campaign-block (real_* cases)")
    ap.add_argument("--work", required=True)
    ap.add_argument("case", choices=sorted(CASES) + ["list"])
    a = ap.parse_args()
    if a.case == "list":
        print(";".join(sorted(CASES)))
        return 0
    work = os.path.join(os.path.abspath(a.work), a.case)
    if os.path.exists(work):
        shutil.rmtree(work)
    os.makedirs(work)
    try:
        CASES[a.case](a.exe, work)
    except Skip as e:
        print("SKIP %s: %s" % (a.case, e))
        return SKIP
    except Failure as e:
        print("FAIL %s: %s" % (a.case, e))
        return 1
    print("PASS %s" % a.case)
    return 0


if __name__ == "__main__":
    sys.exit(main())
