#!/usr/bin/env python3
"""Tests of the covariance analysis's tools (tools/igi/covariance, tools/covariance.py).

Each CTest test runs one case:
    test_covariance.py --cov-exe P --campaign-exe P --sim-exe P --work DIR CASE
The synthetic cases use files from tools/igi/covariance/synthetic.py (known contributions,
means and filter variances) and campaign statistics drawn from them;
real_analysis_vs_campaign runs igi-covariance and a small campaign of the 60-s
tests/covariance/data/short_random.yaml (every source drawn) and is skipped (exit 77) when
either executable has not been built; cruise_6h_loads needs igi-sim.  Exit status 0 =
pass, 1 = a failure (printed), 77 = skipped.
"""

import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))

import numpy as np  # noqa: E402

from igi.campaign import stats as cstats  # noqa: E402
from igi.covariance import budget, covfile, crosscheck, report, synthetic  # noqa: E402

SHORT_RANDOM = os.path.join(HERE, "data", "short_random.yaml")
SCENARIOS = os.path.join(ROOT, "tools", "scenarios")
COV_PY = os.path.join(ROOT, "tools", "covariance.py")
SKIP = 77


class Failure(Exception):
    pass


class Skip(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Failure(what)


def near(a, b, rtol, what):
    check(abs(a - b) <= rtol * abs(b), "%s: %r, expected %r (rtol %g)" % (what, a, b, rtol))


def syn_bytes(**kw):
    h, a = synthetic.synthetic(**kw)
    return covfile.write_cov(h, a), h, a


def expect_error(data, word, what):
    try:
        covfile.parse_cov(data, "bad.blk")
    except covfile.CovError as e:
        msg = str(e)
        check(msg.startswith("bad.blk: "), "%s: message does not name the file: %s"
              % (what, msg))
        check(word in msg, "%s: message %r lacks %r" % (what, msg, word))
        return
    raise Failure("%s: accepted" % what)


def cli(args, expect):
    p = subprocess.run([sys.executable, COV_PY] + args, stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True, check=False)
    check(p.returncode == expect, "covariance.py %s: exit %d, expected %d; stderr: %s"
          % (" ".join(args), p.returncode, expect, p.stderr))
    return p


# ---------------------------------------------------------------- cases

def case_reader_reads_synthetic(a, work):
    """A synthetic file reads back with its header and every array bit for bit, the
    optional before-update rows and none.var_total included."""
    h, arr = synthetic.synthetic(k=20)
    arr["A.mean_err_before"] = arr["A.mean_err"] * 1.5
    arr["none.var_total"] = np.sum(arr["none.var_src"], axis=1)
    f = covfile.parse_cov(covfile.write_cov(h, arr), "syn.blk")
    check(f.designs == ["A", "B", "C"], "designs %s" % f.designs)
    check(f.states("A") == synthetic.STATES["A"], "states A")
    check(len(f.sources) == len(synthetic.SOURCES), "sources")
    for name, v in arr.items():
        check(np.array_equal(f[name], np.asarray(v, dtype=float)), "array %s differs" % name)
    check(f["A.var_src"].shape == (20, len(synthetic.SOURCES), 17), "var_src shape")
    check(f.group_indices("A")[4] == ("altimeter", [15, 16]), "A's altimeter group")
    check(f.group_indices("B")[4] == ("altimeter", [15]), "B's altimeter group")
    path = os.path.join(work, "syn.blk")
    with open(path, "wb") as fh:
        fh.write(covfile.write_cov(h, arr))
    check(covfile.read_cov(path)["B.filter_var"].shape == (20, 16), "read_cov")


def case_reader_refuses_corrupt(a, work):
    """Corrupted files are refused with a message naming the file and the fault: magic,
    header JSON, version, a missing key, a design, a source's group, a duplicate source,
    a shape, truncated and longer bodies, an unknown array; an unreadable path too."""
    good, h, arr = syn_bytes(k=10)
    nl = good.index(b"\n", len(covfile.MAGIC))
    head = json.loads(good[len(covfile.MAGIC):nl])
    body = good[nl + 1:]

    def with_header(mod):
        x = json.loads(json.dumps(head))
        mod(x)
        return covfile.MAGIC + json.dumps(x).encode() + b"\n" + body

    def bad_shape(x):
        e = [y for y in x["arrays"] if y["name"] == "A.var_total"][0]
        e["shape"] = e["shape"][::-1]

    def rename_array(x):
        x["arrays"][-1]["name"] = "bogus"

    bad = {
        "magic": (b"IGICOV 2\n" + good[len(covfile.MAGIC):], "IGICOV 1"),
        "campaign magic": (b"IGICAMP 1\n" + good[len(covfile.MAGIC):], "IGICOV 1"),
        "json": (covfile.MAGIC + b"{nope\n" + body, "not JSON"),
        "version": (with_header(lambda x: x.__setitem__("version", 1)), "file version 1"),
        "groups v1": (with_header(lambda x: x.__setitem__("groups", {
            "position": [0, 1, 2], "velocity": [3, 4, 5], "attitude": [6, 7, 8],
            "clock": [9, 10], "altimeter": {"A": [15, 16], "B": [15], "C": [15]}})),
            "groups"),
        "missing key": (with_header(lambda x: x.pop("sources")), "sources"),
        "designs": (with_header(lambda x: x.__setitem__("designs", ["C", "A"])), "designs"),
        "group": (with_header(lambda x: x["sources"][0].__setitem__("group", "gyros")),
                  "unknown group"),
        "duplicate": (with_header(lambda x: x["sources"][1].__setitem__(
            "name", x["sources"][0]["name"])), "twice"),
        "shape": (with_header(bad_shape), "A.var_total has shape"),
        "unknown array": (with_header(rename_array), "missing"),
        "truncated": (good[:-8], "bytes"),
        "longer": (good + b"\0" * 8, "bytes"),
    }
    for what, (data, word) in bad.items():
        expect_error(data, word, what)
    try:
        covfile.read_cov(os.path.join(work, "no_such.blk"))
        raise Failure("a missing file was read")
    except covfile.CovError as e:
        check("no_such.blk: cannot read" in str(e), "missing file message: %s" % e)


def case_sum_check_fails_loudly(a, work):
    """Contributions that do not add up to var_total, a negative contribution and a NaN
    are refused with the array, the indices and the size of the difference; a difference
    of 1e-12 relative (the engine adding in another order) is accepted."""
    h, arr = synthetic.synthetic(k=10)
    ok = dict(arr)
    ok["B.var_total"] = arr["B.var_total"] * (1.0 + 1e-12)
    covfile.parse_cov(covfile.write_cov(h, ok), "ok.blk")
    off = dict(arr)
    vt = arr["B.var_total"].copy()
    vt[4, 2] *= 1.0 + 1e-6
    off["B.var_total"] = vt
    expect_error(covfile.write_cov(h, off), "B.var_src[4][.][2]", "sum 1e-6 off")
    neg = dict(arr)
    vs = arr["C.var_src"].copy()
    vs[3, 5, 2] = -vs[3, 5, 2]
    neg["C.var_src"] = vs
    neg["C.var_total"] = np.sum(vs, axis=1)
    expect_error(covfile.write_cov(h, neg), "negative", "negative contribution")
    nan = dict(arr)
    vs = arr["A.var_src"].copy()
    vs[0, 0, 0] = np.nan
    nan["A.var_src"] = vs
    data = covfile.write_cov(h, nan)
    expect_error(data, "NaN", "NaN contribution")
    ins = dict(arr)
    ins["none.var_total"] = np.sum(arr["none.var_src"], axis=1) * 1.01
    expect_error(covfile.write_cov(h, ins), "none.var_src", "INS sum")


def case_top_contributors_known_answer(a, work):
    """On the synthetic file (source shares AMP / sum(AMP) in every state; the variance
    ramps up through the jamming window [100, 200) s): the peak jamming |dh| is at 195 s with
    RMS sqrt(1.09 x 1600 x 9.55) ft, its top five are e_po (initial), e_po (noise), e_hsf, DXf,
    tu with shares 8, 4, 3, 2, 1.5 / 21.59375; the groups' shares sum to 1; the pre-jamming
    horizontal RMS is sqrt(1.09 x 50) ft; the predicted NEES 3 x 1.09 / 0.5 for position."""
    h, arr = synthetic.synthetic()
    b = budget.analyze(covfile.parse_cov(covfile.write_cov(h, arr), "syn.blk"))
    amp_sum = float(np.sum(synthetic.AMP))
    near(amp_sum, 21.59375, 1e-15, "sum of AMP")
    for d in ("A", "B", "C"):
        tab = b["designs"][d]["tables"]["jam"][0]["dh"]
        check(tab["t_s"] == 195.0, "%s peak dh at %r" % (d, tab["t_s"]))
        near(tab["rms"], math.sqrt(1.09 * 1600.0 * 9.55), 1e-12, "%s peak dh RMS" % d)
        names = [e["source"] for e in tab["top"]]
        check(names == ["e_po (initial)", "e_po (noise)", "e_hsf", "DXf", "tu"],
              "%s top five %s" % (d, names))
        for e, w in zip(tab["top"], (8.0, 4.0, 3.0, 2.0, 1.5), strict=True):
            near(e["share"], w / amp_sum, 1e-12, "%s share of %s" % (d, e["source"]))
            near(e["rms"], math.sqrt(w / amp_sum * 1600.0 * 9.55), 1e-12, "%s rms" % d)
        check(tab["groups"][0]["group"] == "altimeter e_po", "%s first group" % d)
        near(tab["groups"][0]["share"], 12.0 / amp_sum, 1e-12, "%s e_po group share" % d)
        near(sum(g["share"] for g in tab["groups"]), 1.0, 1e-12, "%s group shares" % d)
        near(tab["filter_sigma"], math.sqrt(0.5 * 1600.0 * 9.55), 1e-12, "%s filter sigma" % d)
        tv = b["designs"][d]["tables"]["jam"][0]["dvz"]
        near(tv["rms"], math.sqrt(1.09 * 0.25 * 9.55), 1e-12, "%s peak dvz RMS" % d)
        hz = b["designs"][d]["tables"]["pre_jam_horizontal"]
        check(hz["n_cycles"] == 16 and hz["window_s"] == [20.0, 100.0],
              "%s pre-jam window %s %s" % (d, hz["n_cycles"], hz["window_s"]))
        near(hz["rms"], math.sqrt(1.09 * 50.0), 1e-9, "%s pre-jam horizontal" % d)
        nees = b["designs"][d]["nees_pred"]["position"]["windows"]["pre_jam"]
        near(nees, 3.0 * 1.09 / 0.5, 1e-12, "%s predicted NEES" % d)
        out = b["designs"][d]["outputs"]["dh"]
        tot = np.sum([out["var_group"][g] for g in out["var_group"]], axis=0)
        check(np.allclose(tot, out["var_total"], rtol=1e-13, atol=0), "%s groups add" % d)
    # a tie keeps the sources' order
    tab = budget.top_table(covfile.parse_cov(covfile.write_cov(h, arr), "x"),
                           np.ones(len(synthetic.SOURCES)), 0.0, n=3)
    check([e["source"] for e in tab["top"]] == [s["name"] for s in synthetic.SOURCES[:3]],
          "ties in source order")


def case_band_formula(a, work):
    """The RMS band: rho = 1/sqrt(2) for a zero mean (the issue's +-2/sqrt(2N) at z = 2),
    rho <= 1/sqrt(2) for any mean, rho -> 0 for a pure mean; and 20000 simulated campaigns
    of N = 50 runs (numpy, fixed seed) have a spread of their RMS within 5 % of rho r /
    sqrt(N) for three (mean, variance) pairs.  The NEES band nu (1 +- z sqrt(2/N))."""
    near(float(crosscheck.rms_rho(0.0, 4.0)), 1.0 / math.sqrt(2.0), 1e-15, "rho(0, v)")
    lo, hi = crosscheck.rms_band(0.0, 4.0, 50, 2.0)
    near(float(lo), 2.0 * (1.0 - 2.0 / math.sqrt(100.0)), 1e-14, "band lo")
    near(float(hi), 2.0 * (1.0 + 2.0 / math.sqrt(100.0)), 1e-14, "band hi")
    m = np.linspace(0.0, 10.0, 101)
    rho = crosscheck.rms_rho(m, 1.0)
    check(bool(np.all(rho <= 1.0 / math.sqrt(2.0) + 1e-15)), "rho bounded")
    check(float(crosscheck.rms_rho(1.0, 0.0)) == 0.0, "rho of a pure mean")
    check(bool(np.isnan(crosscheck.rms_rho(0.0, 0.0))), "rho undefined at 0")
    rng = np.random.default_rng(13)
    n = 50
    for mean, var in ((0.0, 1.0), (1.0, 2.0), (3.0, 1.0)):
        e = mean + math.sqrt(var) * rng.standard_normal((20000, n))
        r_hat = np.sqrt(np.mean(e * e, axis=1))
        r = math.sqrt(mean * mean + var)
        pred = float(crosscheck.rms_rho(mean, var)) * r / math.sqrt(n)
        near(float(np.std(r_hat)), pred, 0.05, "spread of r_hat for m=%g v=%g" % (mean, var))
        near(float(np.mean(r_hat)), r, 0.01, "mean of r_hat for m=%g v=%g" % (mean, var))
    lo, hi = crosscheck.nees_band(3.0, 50, 3.0)
    near(float(hi), 3.0 * (1.0 + 3.0 * math.sqrt(2.0 / 50.0)), 1e-14, "nees band hi")
    near(float(lo), 3.0 * (1.0 - 3.0 * math.sqrt(2.0 / 50.0)), 1e-14, "nees band lo")
    check(float(crosscheck.nees_band(3.0, 4, 3.0)[0]) == 0.0, "nees band lo clipped at 0")


def case_budget_json_deterministic(a, work):
    """budget.json: the same bytes from two analyses of one file and from the file written
    and read again; keys sorted at every level; every number in "%.9g" form; NaN as null."""
    data, h, arr = syn_bytes(k=30)
    t1 = budget.dumps(budget.analyze(covfile.parse_cov(data, "a")))
    t2 = budget.dumps(budget.analyze(covfile.parse_cov(bytes(data), "b")))
    check(t1 == t2, "two analyses differ")
    p = os.path.join(work, "again.blk")
    with open(p, "wb") as fh:
        fh.write(data)
    check(budget.dumps(budget.analyze(covfile.read_cov(p))) == t1, "re-read differs")
    obj = json.loads(t1)

    def sorted_keys(o):
        if isinstance(o, dict):
            check(list(o) == sorted(o), "keys not sorted: %s" % list(o)[:5])
            for v in o.values():
                sorted_keys(v)
        elif isinstance(o, list):
            for v in o:
                sorted_keys(v)
    sorted_keys(obj)
    for tok in re.findall(r"(?<![\"\w.])-?\d[\d.e+-]*(?![\"\w])", t1)[:5000]:
        check(tok == "%.9g" % float(tok) or tok == str(int(float(tok))),
              "number %s is not in %%.9g form" % tok)
    check(budget.dumps({"x": [float("nan"), 1.0 / 3.0]}) == '{\n "x": [null, 0.333333333]\n}\n',
          "NaN and 9 digits")


def case_crosscheck_flags_differences(a, work):
    """A campaign drawn from the analysis's own means and variances (N = 400, fixed seed)
    agrees: >= 99 % of the cycles of every design in the z = 3 band, every NEES window
    inside; the same campaign with dh's RMS 30 % larger after 150 s is flagged as one
    stretch 150-300 s of +30 %, and a NEES doubled is outside its band."""
    h, arr = synthetic.synthetic()
    cov = covfile.parse_cov(covfile.write_cov(h, arr), "syn.blk")
    st = synthetic.sample_stats(h, arr, 400, seed=5)
    chk = crosscheck.compare(cov, st, 3.0)
    for d, de in chk["designs"].items():
        frac = np.mean([e["frac_in_band"] for e in de["states"].values()])
        check(frac >= 0.99, "%s: %.4f of cycles in band" % (d, frac))
        for g, ge in de["nees"].items():
            for w, we in ge["windows"].items():
                check(we["inside"], "%s %s %s NEES outside: %s" % (d, g, w, we))
    t = arr["cycle_t_s"]
    de = st["points"][0]["lin"]["legacy"]["designs"]["B"]
    rms = de["per_cycle"]["rms_err"].copy()
    i = synthetic.STATES["B"].index("dh")
    r = np.sqrt(arr["B.mean_err"][:, i] ** 2 + arr["B.var_total"][:, i])
    rms[:, i] = np.where(t >= 150.0, 1.3 * r, r)
    de["per_cycle"]["rms_err"] = rms
    de["groups"]["velocity"]["anees"] = 2.0 * arr["B.nees_pred"][:, 1]
    chk = crosscheck.compare(cov, st, 3.0)
    out = chk["designs"]["B"]["states"]["dh"]["outside"]
    check(len(out) == 1 and out[0]["t0_s"] == 150.0 and out[0]["t1_s"] == 300.0,
          "dh stretches %s" % out)
    near(out[0]["max_rel_diff"], 0.3, 1e-12, "dh difference")
    check(not chk["designs"]["B"]["nees"]["velocity"]["windows"]["jam"]["inside"],
          "doubled NEES inside its band")
    rows = crosscheck.summary_rows(chk)
    check(("B", "dh") in [(r0, r1) for r0, r1, *_ in rows], "summary rows")
    bad = json.loads(json.dumps(cstats.dumps(st)))
    check(isinstance(bad, str), "stats dumps")
    try:
        crosscheck.compare(cov, {"t_s": [1.5, 2.5], "points": st["points"]})
        raise Failure("no common cycles accepted")
    except crosscheck.CrossCheckError as e:
        check("no time in common" in str(e), "message %s" % e)
    try:
        crosscheck.compare(cov, {"t_s": t, "points": [{"lin": {}}]})
        raise Failure("a campaign without the linearization accepted")
    except crosscheck.CrossCheckError as e:
        check("legacy" in str(e), "message %s" % e)


def case_design_d_synthetic(a, work):
    """A file with design D (20 states): its nees_pred has six group columns, the budget's
    predicted NEES of D's altimeter group (e_po, e_hsf, c_sp) is 3 x 1.09 / 0.5 and of its
    accelerometer group (ab_x, ab_y) 2 x 1.09 / 0.5, the baro noise
    is a measurement-noise source, the tilt table is there, the summary and the cross-check
    name D as igi's design, and a campaign drawn from the file agrees, accelerometer
    group included."""
    h, arr = synthetic.synthetic(designs=("A", "D"))
    check(arr["D.nees_pred"].shape == (60, 6) and arr["A.nees_pred"].shape == (60, 5),
          "nees_pred shapes")
    cov = covfile.parse_cov(covfile.write_cov(h, arr), "syn_d.blk")
    check([g for g, _ in cov.group_indices("D")] == list(covfile.GROUP_NAMES),
          "D groups %s" % cov.group_indices("D"))
    b = budget.analyze(cov)
    acc = b["designs"]["D"]["nees_pred"]["accelerometer"]
    check(acc["dim"] == 2 and acc["states"] == ["ab_x", "ab_y"], "accelerometer group")
    alt = b["designs"]["D"]["nees_pred"]["altimeter"]
    check(alt["dim"] == 3 and alt["states"] == ["e_po", "e_hsf", "c_sp"], "altimeter group")
    near(alt["windows"]["pre_jam"], 3.0 * 1.09 / 0.5, 1e-12, "D altimeter NEES")
    near(acc["windows"]["pre_jam"], 2.0 * 1.09 / 0.5, 1e-12, "D accelerometer NEES")
    check("accelerometer" not in b["designs"]["A"]["nees_pred"], "A has no accelerometer")
    check(b["state_groups"]["D"][-1] == "accelerometer", "state_groups")
    check([s["group"] for s in b["sources"] if s["name"] == "baro noise"]
          == ["measurement noise"], "baro noise source")
    tilt = b["designs"]["D"]["tables"]["pre_jam_tilt"]
    near(tilt["rms"], math.sqrt(1.09 * 2.0 * (2e-5 * budget.ARCSEC_PER_RAD) ** 2), 1e-9,
         "pre-jam tilt")
    md = report.summary_md(b)
    check("## Design D (igi's design, not the report's)" in md.splitlines(), "D heading")
    check("Tilt (eps_e, eps_n root-sum-square)" in md, "tilt table")
    chk = crosscheck.compare(cov, synthetic.sample_stats(h, arr, 400, seed=7), 3.0)
    ge = chk["designs"]["D"]["nees"]["accelerometer"]
    check(ge["dim"] == 2 and all(w["inside"] for w in ge["windows"].values()),
          "D accelerometer cross-check %s" % ge)
    check("## Design D (igi's design, not the report's) (N = 400)"
          in report.check_md(b, chk).splitlines(), "cross-check heading")


def case_cli_run_and_check_synthetic(a, work):
    """tools/covariance.py synthetic writes synthetic()'s bytes; run --cov FILE writes
    covariance.blk (the same bytes), budget.json (= budget.dumps of the file), summary.md
    with the top-five table, and the figures; check --campaign DIR (a stats.json drawn
    from the file) writes covariance.md (with the chance count), crosscheck.json and
    check_<D>.png; report DIR writes budget.json again, identical."""
    data, h, arr = syn_bytes()
    src = os.path.join(work, "in.blk")
    cli(["synthetic", "--out", src], 0)
    with open(src, "rb") as fh:
        check(fh.read() == data, "covariance.py synthetic differs from synthetic()")
    out = os.path.join(work, "run")
    shutil.rmtree(out, ignore_errors=True)
    cli(["run", "--cov", src, "--out", out], 0)
    with open(os.path.join(out, "covariance.blk"), "rb") as fh:
        check(fh.read() == data, "covariance.blk differs from the input")
    with open(os.path.join(out, "budget.json"), encoding="ascii") as fh:
        bj = fh.read()
    check(bj == budget.dumps(budget.analyze(covfile.parse_cov(data, "x"))), "budget.json")
    with open(os.path.join(out, "summary.md"), encoding="utf-8") as fh:
        md = fh.read()
    check("| 1 | e_po (initial) | altimeter e_po | 37.0 % |" in md, "summary top table")
    figs = sorted(os.listdir(os.path.join(out, "figures")))
    check(figs == sorted("%s_%s.png" % (k, d) for k in ("rms", "sandpile") for d in "ABC"),
          "figures %s" % figs)
    camp = os.path.join(work, "camp")
    os.makedirs(camp, exist_ok=True)
    with open(os.path.join(camp, "stats.json"), "w", encoding="ascii") as fh:
        fh.write(cstats.dumps(synthetic.sample_stats(h, arr, 300, seed=3)))
    chk = os.path.join(work, "check")
    shutil.rmtree(chk, ignore_errors=True)
    p = cli(["check", "--cov", src, "--campaign", camp, "--out", chk], 0)
    check("states inside the band" in p.stdout, "check output %s" % p.stdout)
    with open(os.path.join(chk, "covariance.md"), encoding="utf-8") as fh:
        md = fh.read()
    check("# Cross-check with the Monte Carlo campaign" in md and "## Design C (N = 300)" in md,
          "covariance.md")
    check("expected by chance at z = 3" in md, "covariance.md chance count")
    cj = json.load(open(os.path.join(chk, "crosscheck.json"), encoding="ascii"))
    check(cj["z"] == 3 and cj["designs"]["A"]["n_runs"] == 300, "crosscheck.json")
    check(os.path.isfile(os.path.join(chk, "figures", "check_B.png")), "check figure")
    cli(["report", out], 0)
    with open(os.path.join(out, "budget.json"), encoding="ascii") as fh:
        check(fh.read() == bj, "report rewrote a different budget.json")


def case_cli_errors(a, work):
    """Usage errors exit 2 naming the option (--designs, --set, --seeds, --z, the
    scenario); a missing igi-covariance, a corrupt covariance file and a campaign
    directory without the linearization exit 1 with the reason; nothing is written then."""
    data, h, arr = syn_bytes(k=10)
    src = os.path.join(work, "e.blk")
    with open(src, "wb") as fh:
        fh.write(data)
    out = os.path.join(work, "err")
    shutil.rmtree(out, ignore_errors=True)
    p = cli(["run", "--cov", src, "--designs", "A,E", "--out", out], 2)
    check("--designs" in p.stderr, p.stderr)
    p = cli(["run", "--cov", src, "--set", "novalue", "--out", out], 2)
    check("--set" in p.stderr, p.stderr)
    p = cli(["check", "--cov", src, "--seeds", "1", "--out", out], 2)
    check("--seeds" in p.stderr, p.stderr)
    p = cli(["check", "--cov", src, "--z", "0", "--out", out], 2)
    check("--z" in p.stderr, p.stderr)
    p = cli(["synthetic", "--cycles", "0", "--out", os.path.join(work, "s.blk")], 2)
    check("--cycles" in p.stderr, p.stderr)
    p = cli(["run", "--scenario", os.path.join(work, "none.yaml"), "--out", out], 2)
    check("--scenario" in p.stderr, p.stderr)
    p = cli(["run", "--exe", os.path.join(work, "no-igi-covariance"), "--out", out], 1)
    check("no such executable" in p.stderr, p.stderr)
    bad = os.path.join(work, "bad.blk")
    with open(bad, "wb") as fh:
        fh.write(data[:-16])
    p = cli(["run", "--cov", bad, "--out", out], 1)
    check("bad.blk" in p.stderr and "bytes" in p.stderr, p.stderr)
    check(not os.path.exists(os.path.join(out, "budget.json")), "outputs written on error")
    camp = os.path.join(work, "campx")
    os.makedirs(camp, exist_ok=True)
    st = synthetic.sample_stats(h, arr, 20)
    st["points"][0]["lin"] = {"best_estimate": st["points"][0]["lin"]["legacy"]}
    with open(os.path.join(camp, "stats.json"), "w", encoding="ascii") as fh:
        fh.write(cstats.dumps(st))
    p = cli(["check", "--cov", src, "--campaign", camp, "--out", out], 1)
    check("linearization legacy" in p.stderr, p.stderr)


def case_cruise_6h_loads(a, work):
    """tools/scenarios/cruise_6h.yaml loads (igi-sim --dump-scenario-json): six hours, two
    jamming windows inside the flight, one straight maneuver at the report's 23,335 ft and
    819 ft/s heading east, and the error sources, GPS (but the jamming), filter, vertical
    channel and seed exactly those of f4_mission_random.yaml; the CI scenario
    data/short_random.yaml loads, 60 s, with the same error sources."""
    if not a.sim_exe or not os.path.isfile(a.sim_exe):
        raise Skip("igi-sim is not built")

    def dump(path):
        p = subprocess.run([a.sim_exe, "--scenario", path, "--dump-scenario-json", "-"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, check=False)
        check(p.returncode == 0, "%s: %s" % (path, p.stderr))
        return json.loads(p.stdout)

    def strip(o):
        """The dump without its source line numbers (keys line, line_*)."""
        if isinstance(o, dict):
            return {k: strip(v) for k, v in o.items()
                    if k != "line" and not k.startswith("line_")}
        if isinstance(o, list):
            return [strip(v) for v in o]
        return o

    c = strip(dump(os.path.join(SCENARIOS, "cruise_6h.yaml")))
    r = strip(dump(os.path.join(SCENARIOS, "f4_mission_random.yaml")))
    check(c["duration_s"] == 21600, "duration %r" % c["duration_s"])
    jam = c["gps"].pop("jamming")
    r["gps"].pop("jamming")
    check(len(jam) == 2, "jamming %r" % jam)
    check(all(0 < w["start_s"] < w["end_s"] < 21600 for w in jam), "windows %r" % jam)
    check(jam[0]["end_s"] < jam[1]["start_s"], "windows in order")
    check(c["start"]["alt_ft"] == 23335 and c["start"]["speed_fps"] == 819, "start %r"
          % c["start"])
    near(c["start"]["heading_rad"], math.pi / 2.0, 1e-12, "heading east")
    man = c["trajectory"]["maneuvers"]
    check(len(man) == 1 and man[0]["type"] == "straight", "maneuvers %r" % man)
    for key in ("error_sources", "gps", "filter", "baro_loop", "seed"):
        check(c.get(key) == r.get(key), "%s differs from f4_mission_random.yaml" % key)
    sr = strip(dump(SHORT_RANDOM))
    check(sr["duration_s"] == 60, "short_random duration %r" % sr["duration_s"])
    check(sr["error_sources"] == r["error_sources"],
          "short_random.yaml's error sources differ from f4_mission_random.yaml's")


def case_real_analysis_vs_campaign(a, work):
    """igi-covariance on the 60-s mission with every source drawn (data/short_random.yaml;
    A, B, C, D, legacy) through covariance.py check against a 50-seed campaign: the file
    passes the reader and the sum check, and at z = 3 (band r (1 +- 3 rho / sqrt(50)), at
    most +-30 %) at least 95 % of the (cycle, state) comparisons of every design are
    inside the band and every group's NEES before jamming is inside nu (1 +- 3 sqrt(2/50)).
    Where it is not, covariance.md in the work directory lists it."""
    if not a.cov_exe or not os.path.isfile(a.cov_exe):
        raise Skip("igi-covariance is not built")
    if not a.campaign_exe or not os.path.isfile(a.campaign_exe):
        raise Skip("igi-campaign-block is not built")
    out = os.path.join(work, "real")
    shutil.rmtree(out, ignore_errors=True)
    cli(["check", "--scenario", SHORT_RANDOM, "--designs", "A,B,C,D", "--linearization", "legacy",
         "--seeds", "1:50", "--exe", a.cov_exe, "--campaign-exe", a.campaign_exe,
         "--workers", "2", "--no-progress", "--out", out], 0)
    cov = covfile.read_cov(os.path.join(out, "covariance.blk"))
    check(cov.designs == ["A", "B", "C", "D"], "designs")
    check(len(cov.group_indices("D")) == 6, "D's groups")
    cj = json.load(open(os.path.join(out, "crosscheck.json"), encoding="ascii"))
    for d, de in cj["designs"].items():
        check(de["n_runs"] == 50, "%s runs %d" % (d, de["n_runs"]))
        tot = sum(e["n_cycles"] for e in de["states"].values())
        inside = sum(e["n_cycles"] * e["frac_in_band"] for e in de["states"].values()
                     if e["frac_in_band"] is not None)
        check(inside >= 0.95 * tot, "%s: %.1f %% of the comparisons in the band (see %s)"
              % (d, 100.0 * inside / tot, os.path.join(out, "covariance.md")))
        for g, ge in de["nees"].items():
            w = ge["windows"]["pre_jam"]
            check(w is not None, "%s %s: no NEES before jamming" % (d, g))
            check(w["inside"], "%s %s NEES before jamming: predicted %s, "
                  "campaign %s" % (d, g, w["predicted"], w["campaign"]))


CASES = {
    "reader_reads_synthetic": case_reader_reads_synthetic,
    "reader_refuses_corrupt": case_reader_refuses_corrupt,
    "sum_check_fails_loudly": case_sum_check_fails_loudly,
    "top_contributors_known_answer": case_top_contributors_known_answer,
    "band_formula": case_band_formula,
    "budget_json_deterministic": case_budget_json_deterministic,
    "crosscheck_flags_differences": case_crosscheck_flags_differences,
    "cli_run_and_check_synthetic": case_cli_run_and_check_synthetic,
    "cli_errors": case_cli_errors,
    "design_d_synthetic": case_design_d_synthetic,
    "cruise_6h_loads": case_cruise_6h_loads,
    "real_analysis_vs_campaign": case_real_analysis_vs_campaign,
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cov-exe", default="")
    ap.add_argument("--campaign-exe", default="")
    ap.add_argument("--sim-exe", default="")
    ap.add_argument("--work", required=True)
    ap.add_argument("case", choices=sorted(CASES))
    a = ap.parse_args()
    work = os.path.join(a.work, a.case)
    os.makedirs(work, exist_ok=True)
    try:
        CASES[a.case](a, work)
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
