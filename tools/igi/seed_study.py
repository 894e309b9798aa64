"""How often the report's findings hold: igi-sim over N seeds of the all-random scenario,
both measurement linearizations, beside the report's case (docs/spec/results.md section 2).

    python3 tools/seed_study.py [--seeds N] [--out DIR] [--igi-sim EXE]
                                [--scenario FILE] [--report-scenario FILE] [--first-seed K]
                                [--no-report-case] [--no-geometry-scan] [--keep-csv]
                                [--fragment FILE]

One command regenerates every figure of docs/results.md's comparison (defaults: 10 seeds,
DIR = build/out, EXE = build/host-double/igi-sim):
  * the report's case (tools/scenarios/f4_mission.yaml), legacy and best_estimate, into
    DIR/report_case/<lin>/ (the legacy run also with --dump-inputs and --dump-truth, for the
    geometry and attitude-bias diagnostics);
  * seeds K..K+N-1 of tools/scenarios/f4_mission_random.yaml, both linearizations, into
    DIR/seed_study/<lin>/seed_<k>/ (only summary.json is kept unless --keep-csv);
  * a scan of the GPS epoch of the report's case (every hour of a day: the geometry of the
    least-GDOP sets against the filter's horizontal 1-sigma) into DIR/geometry_scan/;
and writes DIR/seed_study.json (every per-seed figure; deterministic: the same inputs give
the same file), DIR/seed_study.md (the tables) and DIR/results_fragment.md (the report's
case table of tools/report.py, its diagnostics, and the seed study, with this command and
the date: the text pasted into docs/results.md).

The findings and their numeric criteria are tools/report.py's FINDINGS / findings():
  (a) before jamming A, B, C nearly coincide: pre-jam (100 s .. jam) rms altitude, east and
      north errors of A, B, C each within 10 % ((max - min) / min <= 0.10);
  (b) design A's mean east and north 1-sigma, 100 s .. jam, both within 10-12 ft;
  (c) design A's mean north error with legacy within 10-40 ft (about 20) and with
      best_estimate at most a quarter of it (same seed);
  (d) peak |dh| in jamming A < B < C;  (e) peak |dvz| A < B < C;
  (f) C's peak |dvz| above the unaided INS's.
The predictor of docs/spec/results.md section 2: "C worse than B exactly when e_po > e_hsf h
at the onset of jamming", tested against the B-vs-C order of peak |dh| and of peak |dvz|;
beside it the same with magnitudes and the static-pressure term,
|e_po + c_sp v^2| > |e_hsf| h (the drawn e_po and e_hsf can be negative).
Nothing is tuned: the report's numbers are only printed.
"""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys

from igi import scenario as scn
from igi.common import ROOT, default_exe, load_json, run_sim
from igi.report import case as report
from igi.stream import LINEARIZATIONS as LINS

KEYS_DESIGN = ("jam_peak_abs_dh_ft", "jam_min_dh_ft", "jam_max_dh_ft", "jam_peak_abs_dvz_fps",
               "prejam_sigma_east_ft", "prejam_sigma_north_ft", "prejam_rms_east_ft",
               "prejam_rms_north_ft", "prejam_rms_dh_ft", "prejam_mean_north_ft",
               "prejam_mean_east_ft", "held_e_bh_ft", "held_e_seff", "held_e_po_ft",
               "held_e_hsf", "rejected_measurements")
KEYS_NONE = ("dh0_ft", "da0_fps2", "jam_peak_abs_dh_ft", "jam_min_dh_ft", "jam_max_dh_ft",
             "jam_peak_abs_dvz_fps")


def rnd(v, n=6):
    """Round floats for the JSON (significant digits), recursively."""
    if isinstance(v, float):
        return float("%.*g" % (n, v))
    if isinstance(v, dict):
        return {k: rnd(x, n) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [rnd(x, n) for x in v]
    return v


def compact(s):
    out = {d: {k: s[d].get(k) for k in KEYS_DESIGN if k in s[d]} for d in "ABC" if d in s}
    out["none"] = {k: s["none"].get(k) for k in KEYS_NONE}
    return out


def predictors(onset):
    epo, ehsf, h, sp = onset["e_po_ft"], onset["e_hsf"], onset["alt_ft"], onset["sp_ft"]
    return {"e_po_gt_e_hsf_h": epo > ehsf * h,
            "abs_e_po_sp_gt_abs_e_hsf_h": abs(epo + sp) > abs(ehsf) * h}


EXTRA = (("A_best_dh", "A has the smallest peak \\|dh\\|"),
         ("C_worst_dh", "C has the largest peak \\|dh\\|"),
         ("A_best_dvz", "A has the smallest peak \\|dvz\\|"),
         ("C_worst_dvz", "C has the largest peak \\|dvz\\|"),
         ("A_dvz_below_ins", "A's peak \\|dvz\\| below the unaided INS's"))


def extra_orders(s):
    dh = [s[d]["jam_peak_abs_dh_ft"] for d in "ABC"]
    dv = [s[d]["jam_peak_abs_dvz_fps"] for d in "ABC"]
    return {"A_best_dh": dh[0] == min(dh), "C_worst_dh": dh[2] == max(dh),
            "A_best_dvz": dv[0] == min(dv), "C_worst_dvz": dv[2] == max(dv),
            "A_dvz_below_ins": dv[0] < s["none"]["jam_peak_abs_dvz_fps"]}


def one_seed(exe, scenario, sc, out_dir, seed, lin, keep_csv):
    d = os.path.join(out_dir, "seed_%d" % seed)
    s = run_sim(exe, scenario, d, ["--seed", str(seed), "--linearization", lin])
    dg = report.diagnostics(d, s, sc)
    rec = {"seed": seed, "linearization": lin, "summary": compact(s),
           "onset": dg.get("onset"), "north_bias": dg.get("north_bias")}
    rec["predictors"] = predictors(dg["onset"])
    rec["orders"] = extra_orders(s)
    b, c = s["B"], s["C"]
    rec["B_better_than_C_dh"] = b["jam_peak_abs_dh_ft"] < c["jam_peak_abs_dh_ft"]
    rec["B_better_than_C_dvz"] = b["jam_peak_abs_dvz_fps"] < c["jam_peak_abs_dvz_fps"]
    if not keep_csv:
        for f in os.listdir(d):
            if f.endswith(".csv"):
                os.remove(os.path.join(d, f))
    return rec, s


def geometry_scan(exe, scenario, out_dir, epochs):
    """Fly the report's case (design A) at other GPS epochs: geometry vs horizontal sigma."""
    os.makedirs(out_dir, exist_ok=True)
    with open(scenario) as fh:
        text = fh.read()
    rows = []
    t_pre = report.stats_windows(scn.load(scenario, exe))[0]   # the same in every epoch file
    for ep in epochs:
        new, n = re.subn(r"(\n\s*gps_epoch_s:\s*)[0-9.eE+-]+", r"\g<1>%d" % ep, text, count=1)
        if n != 1:
            raise SystemExit("seed_study: no gps_epoch_s in %s" % scenario)
        sc = os.path.join(out_dir, "epoch_%d.yaml" % ep)
        with open(sc, "w") as fh:
            fh.write(new)
        od = os.path.join(out_dir, "epoch_%d" % ep)
        inp = os.path.join(out_dir, "inputs_%d.txt" % ep)
        cmd = [exe, "--scenario", sc, "--out", od, "--design", "A", "--quiet",
               "--linearization", "best_estimate", "--dump-inputs", inp]
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        if p.returncode != 0:
            rows.append({"epoch_s": ep, "flown": False,
                         "why": p.stderr.decode(errors="replace").strip().splitlines()[-1:]})
            continue
        s = load_json(os.path.join(od, "summary.json"))
        j0 = s["mission"]["jam_start_s"]
        dop = report.dops_from_inputs(inp, t_pre, j0)
        os.remove(inp)
        for f in os.listdir(od):
            if f.endswith(".csv"):
                os.remove(os.path.join(od, f))
        rows.append({"epoch_s": ep, "flown": True, "dop_100_jam": dop,
                     "sigma_east_ft": s["A"]["prejam_sigma_east_ft"],
                     "sigma_north_ft": s["A"]["prejam_sigma_north_ft"],
                     "rms_east_ft": s["A"]["prejam_rms_east_ft"],
                     "rms_north_ft": s["A"]["prejam_rms_north_ft"],
                     "sigma_dh_ft": s["A"]["prejam_sigma_dh_ft"],
                     "early_rms_dve_fps": s["A"]["early_rms_dve_fps"],
                     "early_rms_dvn_fps": s["A"]["early_rms_dvn_fps"],
                     "jam_end_sigma_e_hsf": s["A"]["jam_end_sigma_e_hsf"],
                     "jam_peak_abs_dh_ft": s["A"]["jam_peak_abs_dh_ft"]})
    return rows


def dist(vals):
    v = sorted(x for x in vals if x is not None)
    if not v:
        return None
    return {"min": v[0], "median": statistics.median(v), "max": v[-1], "n": len(v)}


def fdist(d, nd=1):
    if not d:
        return "-"
    return "%.*f / %.*f / %.*f" % (nd, d["min"], nd, d["median"], nd, d["max"])


def mark(ok):
    return {True: "yes", False: "no", None: "-"}[ok]


def study(a):
    exe = a.igi_sim or default_exe()
    if not exe or not os.path.exists(exe):
        raise SystemExit("seed_study: igi-sim not found (--igi-sim EXE)")
    out = a.out
    os.makedirs(out, exist_ok=True)
    result = {"generator": "tools/seed_study.py", "igi_sim": os.path.relpath(exe, ROOT),
              "random_scenario": os.path.relpath(a.scenario, ROOT),
              "report_scenario": os.path.relpath(a.report_scenario, ROOT),
              "seeds": list(range(a.first_seed, a.first_seed + a.seeds)),
              "criteria": {"coincide_tol": report.COINCIDE_TOL,
                           "sigma_band_ft": list(report.SIGMA_BAND_FT),
                           "bias_band_ft": list(report.BIAS_BAND_FT),
                           "bias_removed_frac": report.BIAS_REMOVED_FRAC},
              "findings_text": dict(report.FINDINGS)}
    # --- the report's case -----------------------------------------------------------
    case = {}
    if not a.no_report_case:
        summ, figs, diags = {}, {}, {}
        report_sc = scn.load(a.report_scenario, exe)   # its statistics windows, constants
        for lin in LINS:
            d = os.path.join(out, "report_case", lin)
            extra = ["--linearization", lin]
            inputs = truth = None
            if lin == "legacy":
                inputs, truth = os.path.join(d, "inputs.txt"), os.path.join(d, "truth.csv")
                os.makedirs(d, exist_ok=True)
                extra += ["--dump-inputs", inputs, "--dump-truth", truth]
            print("seed_study: report's case, %s" % lin, flush=True)
            summ[lin] = run_sim(exe, a.report_scenario, d, extra)
            figs[lin] = report.case_figures(d, summ[lin], report_sc)
            diags[lin] = report.diagnostics(d, summ[lin], report_sc, inputs=inputs,
                                            truth=truth)
            if inputs:
                diags[lin]["prr_terms_check"] = report.prr_terms_check(
                    inputs, d, summ[lin]["mission"]["jam_start_s"], report_sc)
            if truth and not a.keep_csv:
                os.remove(truth)
        fnd = {lin: report.findings(summ[lin], summ["legacy"], summ["best_estimate"])
               for lin in LINS}
        case = {"summary": {lin: compact(summ[lin]) for lin in LINS},
                "findings": {lin: {k: v[0] for k, v in fnd[lin].items()} for lin in LINS},
                "findings_detail": {lin: {k: v[1] for k, v in fnd[lin].items()}
                                    for lin in LINS},
                "predictors": predictors(diags["legacy"]["onset"]),
                "onset": diags["legacy"]["onset"],
                "B_better_than_C_dh": summ["legacy"]["B"]["jam_peak_abs_dh_ft"]
                < summ["legacy"]["C"]["jam_peak_abs_dh_ft"],
                "B_better_than_C_dvz": summ["legacy"]["B"]["jam_peak_abs_dvz_fps"]
                < summ["legacy"]["C"]["jam_peak_abs_dvz_fps"],
                "orders": {lin: extra_orders(summ[lin]) for lin in LINS},
                "diagnostics": diags}
        result["report_case"] = case
        result["_figures"] = figs          # for the fragment; not written to the JSON
    # --- the seeds -------------------------------------------------------------------
    recs = {lin: [] for lin in LINS}
    sums = {lin: {} for lin in LINS}
    random_sc = scn.load(a.scenario, exe)   # its statistics windows
    for lin in LINS:
        for k in result["seeds"]:
            print("seed_study: seed %d, %s" % (k, lin), flush=True)
            rec, s = one_seed(exe, a.scenario, random_sc, os.path.join(out, "seed_study", lin),
                              k, lin, a.keep_csv)
            recs[lin].append(rec)
            sums[lin][k] = s
    for lin in LINS:
        for rec in recs[lin]:
            k = rec["seed"]
            f = report.findings(sums[lin][k], sums["legacy"][k], sums["best_estimate"][k])
            rec["findings"] = {key: v[0] for key, v in f.items()}
    counts = {}
    for lin in LINS:
        c = {key: sum(1 for r in recs[lin] if r["findings"][key]) for key, _ in report.FINDINGS}
        for p in ("e_po_gt_e_hsf_h", "abs_e_po_sp_gt_abs_e_hsf_h"):
            c["predictor_%s_true" % p] = sum(1 for r in recs[lin] if r["predictors"][p])
            for o in ("dh", "dvz"):
                # predictor true <=> C worse <=> B better
                c["predictor_%s_matches_%s" % (p, o)] = sum(
                    1 for r in recs[lin] if r["predictors"][p] == r["B_better_than_C_%s" % o])
        for key, _ in EXTRA:
            c[key] = sum(1 for r in recs[lin] if r["orders"][key])
        c["B_better_than_C_dh"] = sum(1 for r in recs[lin] if r["B_better_than_C_dh"])
        c["B_better_than_C_dvz"] = sum(1 for r in recs[lin] if r["B_better_than_C_dvz"])
        c["n"] = len(recs[lin])
        counts[lin] = c
    result["counts"] = counts
    result["distributions"] = {
        lin: {"sigma_east_A_ft": dist([r["summary"]["A"]["prejam_sigma_east_ft"]
                                       for r in recs[lin]]),
              "sigma_north_A_ft": dist([r["summary"]["A"]["prejam_sigma_north_ft"]
                                        for r in recs[lin]]),
              "abs_mean_north_A_ft": dist([abs(r["summary"]["A"]["prejam_mean_north_ft"])
                                           for r in recs[lin]]),
              "abs_predicted_legacy_bias_ft": dist(
                  [abs(r["north_bias"]["predicted_legacy_bias_ft"]) for r in recs[lin]]),
              "mean_north_minus_predicted_ft": dist(
                  [r["summary"]["A"]["prejam_mean_north_ft"]
                   - r["north_bias"]["predicted_legacy_bias_ft"] for r in recs[lin]])}
        for lin in LINS}
    result["per_seed"] = recs
    # --- the geometry scan -----------------------------------------------------------
    if not a.no_geometry_scan:
        print("seed_study: geometry scan", flush=True)
        result["geometry_scan"] = geometry_scan(exe, a.report_scenario,
                                                os.path.join(out, "geometry_scan"),
                                                list(range(0, 86400, 3600)))
    return result


def md_tables(res):
    L = []
    n = res["counts"]["legacy"]["n"]
    case = res.get("report_case")
    seeds = res["seeds"]
    L.append("### Seed study: the report's findings over %d seeds of `%s` (seeds %d..%d)"
             % (n, os.path.basename(res["random_scenario"]), seeds[0], seeds[-1]))
    L.append("")
    L.append("| finding (criterion) | report's case legacy | report's case best_estimate | "
             "random legacy: holds | random best_estimate: holds |")
    L.append("|---|---|---|---|---|")
    for key, label in report.FINDINGS:
        cl = mark(case["findings"]["legacy"][key]) if case else "-"
        cb = mark(case["findings"]["best_estimate"][key]) if case else "-"
        if case:
            cl += " (%s)" % case["findings_detail"]["legacy"][key]
            cb += " (%s)" % case["findings_detail"]["best_estimate"][key]
        L.append("| (%s) %s | %s | %s | %d / %d | %d / %d |" % (
            key, report.md_cell(label), report.md_cell(cl), report.md_cell(cb),
            res["counts"]["legacy"][key], n, res["counts"]["best_estimate"][key], n))
    for key, label in EXTRA:
        L.append("| ... %s | %s | %s | %d / %d | %d / %d |" % (
            label, mark(case["orders"]["legacy"][key]) if case else "-",
            mark(case["orders"]["best_estimate"][key]) if case else "-",
            res["counts"]["legacy"][key], n, res["counts"]["best_estimate"][key], n))
    for p, txt in (("e_po_gt_e_hsf_h", "e_po > e_hsf h at 685 s (docs/spec/results.md section 2)"),
                   ("abs_e_po_sp_gt_abs_e_hsf_h",
                    "\\|e_po + c_sp v^2\\| > \\|e_hsf\\| h at 685 s")):
        cp = mark(case["predictors"][p]) if case else "-"
        L.append("| predictor %s: true | %s | %s | %d / %d | %d / %d |" % (
            txt, cp, cp, res["counts"]["legacy"]["predictor_%s_true" % p], n,
            res["counts"]["best_estimate"]["predictor_%s_true" % p], n))
        for o, on in (("dh", "peak \\|dh\\|"), ("dvz", "peak \\|dvz\\|")):
            cm = mark(case["predictors"][p] == case["B_better_than_C_%s" % o]) if case else "-"
            L.append("| ... predicts the B-vs-C order of %s | %s | %s | %d / %d | %d / %d |" % (
                on, cm, cm, res["counts"]["legacy"]["predictor_%s_matches_%s" % (p, o)], n,
                res["counts"]["best_estimate"]["predictor_%s_matches_%s" % (p, o)], n))
    for o, on in (("dh", "peak \\|dh\\|"), ("dvz", "peak \\|dvz\\|")):
        cm = mark(case["B_better_than_C_%s" % o]) if case else "-"
        L.append("| B better than C in %s | %s | %s | %d / %d | %d / %d |" % (
            on, cm, cm, res["counts"]["legacy"]["B_better_than_C_%s" % o], n,
            res["counts"]["best_estimate"]["B_better_than_C_%s" % o], n))
    L.append("")
    dl, db = res["distributions"]["legacy"], res["distributions"]["best_estimate"]
    L.append("Distributions over the seeds (min / median / max): design A's pre-jam east "
             "1-sigma %s ft, north 1-sigma %s ft (report 10-12); |mean north error| legacy "
             "%s ft, best_estimate %s ft; |predicted legacy bias| ((R_N+h)/(R_M+h) - 1 "
             "times the mean INS north error) %s ft; legacy mean north minus the prediction "
             "%s ft." % (
                 fdist(dl["sigma_east_A_ft"], 2), fdist(dl["sigma_north_A_ft"], 2),
                 fdist(dl["abs_mean_north_A_ft"]), fdist(db["abs_mean_north_A_ft"]),
                 fdist(dl["abs_predicted_legacy_bias_ft"]),
                 fdist(dl["mean_north_minus_predicted_ft"])))
    L.append("")
    L.append("Per seed (legacy; findings a-f; P = e_po > e_hsf h at 685 s):")
    L.append("")
    L.append("| seed | e_po(685) ft | e_hsf h(685) ft | peak \\|dh\\| A / B / C / INS ft | "
             "peak \\|dvz\\| A / B / C / INS ft/s | 1-sigma E / N ft | mean N legacy (predicted) / "
             "best ft | "
             "a b c d e f | P | B < C (dh) |")
    L.append("|---|---|---|---|---|---|---|---|---|---|")
    best = {r["seed"]: r for r in res["per_seed"]["best_estimate"]}
    for r in res["per_seed"]["legacy"]:
        s, on = r["summary"], r["onset"]
        L.append("| %d | %.0f | %.0f | %.0f / %.0f / %.0f / %.0f | %.2f / %.2f / %.2f / %.2f | "
                 "%.1f / %.1f | %.1f (%.1f) / %.1f | %s | %s | %s |" % (
                     r["seed"], on["e_po_ft"], on["e_hsf"] * on["alt_ft"],
                     *[s[d]["jam_peak_abs_dh_ft"] for d in ("A", "B", "C", "none")],
                     *[s[d]["jam_peak_abs_dvz_fps"] for d in ("A", "B", "C", "none")],
                     s["A"]["prejam_sigma_east_ft"], s["A"]["prejam_sigma_north_ft"],
                     s["A"]["prejam_mean_north_ft"],
                     r["north_bias"]["predicted_legacy_bias_ft"],
                     best[r["seed"]]["summary"]["A"]["prejam_mean_north_ft"],
                     " ".join(mark(r["findings"][k])[0] for k, _ in report.FINDINGS),
                     mark(r["predictors"]["e_po_gt_e_hsf_h"]), mark(r["B_better_than_C_dh"])))
    gs = res.get("geometry_scan")
    if gs:
        L.append("")
        L.append("### Geometry scan: the report's case at other GPS epochs (design A, "
                 "best_estimate, 100 s .. jam)")
        L.append("")
        L.append("| epoch (s) | GDOP | EDOP / NDOP / VDOP | east / north 1-sigma ft | "
                 "1-sigma per unit EDOP / NDOP ft | east / north rms ft | altitude 1-sigma ft | "
                 "rms dve / dvn 100-300 s ft/s | e_hsf 1-sigma at jam end | A peak \\|dh\\| ft |")
        L.append("|---|---|---|---|---|---|---|---|---|---|")
        for g in gs:
            if not g["flown"]:
                L.append("| %d | not flyable: %s | | | | | | | | |" % (
                    g["epoch_s"], report.md_cell(" ".join(g["why"]))))
                continue
            dp = g["dop_100_jam"]
            L.append("| %d | %.2f | %.2f / %.2f / %.2f | %.1f / %.1f | %.2f / %.2f | %.1f / %.1f | "
                     "%.1f | %.3f / %.3f | %.4f | %.0f |" % (
                         g["epoch_s"], dp["gdop"], dp["edop"], dp["ndop"], dp["vdop"],
                         g["sigma_east_ft"], g["sigma_north_ft"],
                         g["sigma_east_ft"] / dp["edop"], g["sigma_north_ft"] / dp["ndop"],
                         g["rms_east_ft"], g["rms_north_ft"], g["sigma_dh_ft"],
                         g["early_rms_dve_fps"], g["early_rms_dvn_fps"],
                         g["jam_end_sigma_e_hsf"], g["jam_peak_abs_dh_ft"]))
    return "\n".join(L) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seeds", type=int, default=10, help="number of seeds (default 10)")
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "out"))
    ap.add_argument("--igi-sim", help="igi-sim executable (default build/host-double/igi-sim)")
    ap.add_argument("--scenario",
                    default=os.path.join(ROOT, "tools", "scenarios", "f4_mission_random.yaml"))
    ap.add_argument("--report-scenario",
                    default=os.path.join(ROOT, "tools", "scenarios", "f4_mission.yaml"))
    ap.add_argument("--no-report-case", action="store_true")
    ap.add_argument("--no-geometry-scan", action="store_true")
    ap.add_argument("--keep-csv", action="store_true",
                    help="keep every run's CSV files (default: summary.json only for seeds)")
    ap.add_argument("--fragment", help="results fragment (default DIR/results_fragment.md)")
    ap.add_argument("--paste", metavar="DOC",
                    help="also replace the text between '<!-- BEGIN generated -->' and "
                         "'<!-- END generated -->' in DOC (docs/results.md) by the fragment")
    a = ap.parse_args(argv)
    if a.seeds < 1:
        ap.error("--seeds must be at least 1")
    a.scenario = os.path.abspath(a.scenario)
    a.report_scenario = os.path.abspath(a.report_scenario)
    res = study(a)
    figs = res.pop("_figures", None)
    res_json = rnd(res)
    with open(os.path.join(a.out, "seed_study.json"), "w") as fh:
        json.dump(res_json, fh, indent=1, sort_keys=True)
        fh.write("\n")
    tables = md_tables(res)
    with open(os.path.join(a.out, "seed_study.md"), "w") as fh:
        fh.write(tables)
    print(tables)
    cmd = "python3 tools/seed_study.py " + " ".join(
        argv if argv is not None else sys.argv[1:])
    frag = a.fragment or os.path.join(a.out, "results_fragment.md")
    with open(frag, "w") as fh:
        if res.get("report_case"):
            rc = res["report_case"]
            dl, db = rc["diagnostics"]["legacy"], rc["diagnostics"]["best_estimate"]
            fh.write(report.case_fragment(figs["legacy"], figs["best_estimate"], dl, db, cmd))
            fh.write("\n")
        else:
            fh.write(report.fragment_header(cmd) + "\n\n")
        fh.write(tables)
    if a.paste:
        with open(frag) as fh:
            body = fh.read()
        with open(a.paste) as fh:
            doc = fh.read()
        b, e = "<!-- BEGIN generated -->", "<!-- END generated -->"
        i, j = doc.find(b), doc.find(e)
        if i < 0 or j < i:
            raise SystemExit("seed_study: no %s ... %s markers in %s" % (b, e, a.paste))
        with open(a.paste, "w") as fh:
            fh.write(doc[:i + len(b)] + "\n" + body + doc[j:])
        print("pasted the fragment into", a.paste)
    print("wrote %s, %s and %s" % (os.path.join(a.out, "seed_study.json"),
                                   os.path.join(a.out, "seed_study.md"), frag))
    return 0


if __name__ == "__main__":
    sys.exit(main())
