#!/usr/bin/env python3
"""igi's mission figures beside the report's (AFAL-TR-77-208 Section IV, MODEL_NOTES 5), and
the figures of Sections II and IV.

    python3 tools/report.py --out DIR [--igi-sim EXE] [--no-plots] [--no-compare-lin]
                            [--random-seeds N] [--random-scenario FILE]

DIR holds an `igi-sim --design all` run (summary.json, nav_none.csv, run_A/B/C.csv; `make
run` writes build/out).  report.py
  * prints the table of summary.json figures beside the report's numbers and writes it to
    DIR/report_table.md and DIR/report_table.csv;
  * runs the same scenario with the other measurement linearization into DIR/<lin>/ (needs
    igi-sim: --igi-sim, default build/host-double/igi-sim) so that the legacy north bias and
    its removal by best_estimate stand side by side (--no-compare-lin skips it);
  * with --random-seeds N, flies tools/scenarios/f4_mission_random.yaml (every source drawn)
    for seeds 1..N into DIR/random/seed_<k>/ and counts how often each of the report's
    findings holds (issue 4: "run a few seeds and report how often each holds");
  * draws Figures 2-3..2-9 (tools/plot_ins.py) and 4-1..4-16, Table 4-1
    (tools/plot_filter.py) into DIR, unless --no-plots.
Nothing here is tuned to the report: the report's numbers are printed, never used.
Exit status 0 unless a run or a file fails (a finding that differs is reported, not failed).
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)

# The report's numbers (MODEL_NOTES 5; Section IV and V of the report).
REPORT = {
    "jam_peak_abs_dh_ft": {"A": "~400", "B": "680", "C": "885", "none": "> 1000"},
    "jam_min_dh_ft": {"A": "", "B": "-340", "C": "-885", "none": ""},
    "jam_max_dh_ft": {"A": "~400", "B": "+680", "C": "+770", "none": ""},
    "jam_peak_abs_dvz_fps": {"A": "<= ~2", "B": "~3", "C": "> 4", "none": "3 and 4 (peaks)"},
    "prejam_sigma_east_ft": "10-12",
    "prejam_sigma_north_ft": "10-12",
    "prejam_mean_north_ft": {"legacy": "~20", "best_estimate": "~0 (the proposed fix)"},
    "prejam_rms_dh_ft": "~2x horizontal",
    "prejam_mean_err_eps_e_arcsec": "-44 (Eq. 4-5)",
    "prejam_mean_err_eps_n_arcsec": "+46 (Eq. 4-6)",
    "early_rms_dve_fps": "~0.2 (before 300 s)",
    "held_e_bh_ft": "1466",
    "held_e_seff": "0.079",
    "held_e_hsf_err": "< 0.01",
    "jam_end_sigma_e_hsf": "~0.02",
    "dh0_ft": "1303 (Eq. 2-17)",
    "da0_fps2": "1.38e-2 printed (Eq. 2-18 gives 1.32e-2)",
    "table_4_1_err_1000_ft": "393",
}

ROWS = [
    # (label, key, where: "design" per A/B/C(/none), "single" a design-independent figure)
    ("altitude error in jamming, peak |dh| (ft)", "jam_peak_abs_dh_ft", "design+none"),
    ("altitude error in jamming, min (ft)", "jam_min_dh_ft", "design+none"),
    ("altitude error in jamming, max (ft)", "jam_max_dh_ft", "design+none"),
    ("vertical velocity error in jamming, peak |dvz| (ft/s)", "jam_peak_abs_dvz_fps",
     "design+none"),
    ("east position 1-sigma, 100 s..jam (ft)", "prejam_sigma_east_ft", "design"),
    ("north position 1-sigma, 100 s..jam (ft)", "prejam_sigma_north_ft", "design"),
    ("east position error rms, 100 s..jam (ft)", "prejam_rms_east_ft", "design"),
    ("north position error rms, 100 s..jam (ft)", "prejam_rms_north_ft", "design"),
    ("north position error mean, 100 s..jam (ft)", "prejam_mean_north_ft", "design"),
    ("altitude error rms, 100 s..jam (ft)", "prejam_rms_dh_ft", "design"),
    ("east attitude error mean, 100 s..jam (arc sec)", "prejam_mean_err_eps_e_arcsec",
     "design"),
    ("north attitude error mean, 100 s..jam (arc sec)", "prejam_mean_err_eps_n_arcsec",
     "design"),
    ("east velocity error rms, 100-300 s (ft/s)", "early_rms_dve_fps", "design"),
]


def fmt(v):
    if v is None:
        return "-"
    if isinstance(v, float):
        if math.isnan(v):
            return "-"
        a = abs(v)
        if a != 0.0 and (a < 0.01 or a >= 1e5):
            return "%.3g" % v
        if a < 1.0:
            return "%.4f" % v
        return "%.1f" % v
    return str(v)


def load(path):
    with open(path) as fh:
        return json.load(fh)


def report_value(key, d, lin):
    r = REPORT.get(key, "")
    if isinstance(r, dict):
        if key == "prejam_mean_north_ft":
            return r.get(lin, "")
        return r.get(d, "")
    return r


def build_table(s, other=None):
    """Rows of (quantity, A, B, C, none, report)."""
    lin = s.get("linearization", "?")
    designs = [d for d in "ABC" if d in s]
    table = []
    for label, key, where in ROWS:
        vals = {d: s[d].get(key) for d in designs}
        none = s["none"].get(key) if where == "design+none" else None
        if key in ("jam_peak_abs_dh_ft", "jam_peak_abs_dvz_fps", "jam_min_dh_ft",
                   "jam_max_dh_ft"):
            rep = "; ".join("%s %s" % (d, report_value(key, d, lin))
                            for d in ["A", "B", "C", "none"] if report_value(key, d, lin))
        else:
            rep = report_value(key, "A", lin)
        table.append([label + " [%s]" % lin if key == "prejam_mean_north_ft" else label,
                      *[fmt(vals.get(d)) for d in "ABC"], fmt(none), rep])
        if key == "prejam_mean_north_ft" and other is not None:
            olin = other.get("linearization", "?")
            table.append(["north position error mean, 100 s..jam (ft) [%s]" % olin,
                          *[fmt(other.get(d, {}).get(key)) for d in "ABC"], "-",
                          report_value(key, "A", olin)])
    if "A" in s:
        a = s["A"]
        err = a.get("held_e_hsf")
        table.append(["A: scale factor held in jamming (true 0.03 - estimate)", fmt(
            0.03 - err if isinstance(err, float) else None), "", "", "",
            REPORT["held_e_hsf_err"]])
        table.append(["A: scale factor 1-sigma at the end of jamming",
                      fmt(a.get("jam_end_sigma_e_hsf")), "", "", "",
                      REPORT["jam_end_sigma_e_hsf"]])
        t41 = {int(round(e["t_s"])): e for e in a.get("table_4_1", [])}
        if 1000 in t41:
            table.append(["A: Table 4-1 bias error at 1000 s (ft)", fmt(t41[1000]["err_ft"]),
                          "", "", "", REPORT["table_4_1_err_1000_ft"]])
    if "B" in s:
        table.append(["B: e_bh held in jamming (ft)", "", fmt(s["B"].get("held_e_bh_ft")), "",
                      "", REPORT["held_e_bh_ft"]])
    if "C" in s:
        table.append(["C: e_seff held in jamming", "", "", fmt(s["C"].get("held_e_seff")), "",
                      REPORT["held_e_seff"]])
    table.append(["dh(0) (ft)", "", "", "", fmt(s["none"].get("dh0_ft")), REPORT["dh0_ft"]])
    table.append(["delta a_hat(0) (ft/s^2)", "", "", "", fmt(s["none"].get("da0_fps2")),
                  REPORT["da0_fps2"]])
    for d in designs:
        f = s[d].get("frac_within_1sigma", {})
        table.append(["%s: fraction |error| <= 1 sigma (pos/vel/att/clk/alt)" % d] +
                     ["/".join(fmt(f.get(g)) for g in ["position", "velocity", "attitude",
                                                       "clock", "altimeter"])
                      if x == d else "" for x in "ABC"] + ["", "~0.68 if consistent"])
    for d in designs:
        table.append(["%s: measurements rejected by the gate" % d] +
                     [fmt(s[d].get("rejected_measurements")) if x == d else "" for x in "ABC"]
                     + ["", "0 (no gate)"])
    return table


def findings(s):
    """The report's qualitative findings, each True/False/None (not computable)."""
    def g(d, k):
        v = s.get(d, {}).get(k)
        return v if isinstance(v, (int, float)) else None
    out = []
    dh = {d: g(d, "jam_peak_abs_dh_ft") for d in "ABC"}
    dv = {d: g(d, "jam_peak_abs_dvz_fps") for d in "ABC"}
    nv = s.get("none", {}).get("jam_peak_abs_dvz_fps")
    ok = all(v is not None for v in dh.values())
    out.append(("jamming altitude error: A < B < C (peak |dh|)",
                ok and dh["A"] < dh["B"] < dh["C"] if ok else None))
    ok = all(v is not None for v in dv.values())
    out.append(("jamming vertical velocity error: A < B < C (peak |dvz|)",
                ok and dv["A"] < dv["B"] < dv["C"] if ok else None))
    out.append(("C's vertical velocity error exceeds the unaided INS's",
                dv["C"] > nv if dv["C"] is not None and nv is not None else None))
    out.append(("A's vertical velocity error is below the unaided INS's",
                dv["A"] < nv if dv["A"] is not None and nv is not None else None))
    sig = [g(d, k) for d in "ABC" for k in ("prejam_sigma_east_ft", "prejam_sigma_north_ft")]
    sig = [v for v in sig if v is not None]
    out.append(("before jamming the designs nearly coincide (north rms within 10 %)",
                (max(g(d, "prejam_rms_north_ft") for d in "ABC") <=
                 1.1 * min(g(d, "prejam_rms_north_ft") for d in "ABC"))
                if all(g(d, "prejam_rms_north_ft") for d in "ABC") else None))
    out.append(("horizontal 1-sigma before jamming within 10-12 ft",
                all(10.0 <= v <= 12.0 for v in sig) if sig else None))
    return out


def print_table(table, title, fh=None):
    widths = [max(len(str(r[i])) for r in table + [["quantity", "A", "B", "C", "none",
                                                     "report"]]) for i in range(6)]
    head = ["quantity", "A", "B", "C", "none", "report"]
    lines = [title, "  ".join(h.ljust(w) for h, w in zip(head, widths)),
             "  ".join("-" * w for w in widths)]
    for r in table:
        lines.append("  ".join(str(c).ljust(w) for c, w in zip(r, widths)))
    text = "\n".join(lines)
    print(text)
    return text


def write_table_files(out, table, fnd, title):
    with open(os.path.join(out, "report_table.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["quantity", "A", "B", "C", "none", "report"])
        w.writerows(table)
    with open(os.path.join(out, "report_table.md"), "w") as fh:
        fh.write("# %s\n\n" % title)
        fh.write("| quantity | A | B | C | none | report |\n|---|---|---|---|---|---|\n")
        for r in table:
            fh.write("| " + " | ".join(str(c) for c in r) + " |\n")
        fh.write("\n## The report's findings on this run\n\n")
        for name, ok in fnd:
            fh.write("- %s: %s\n" % (name, {True: "holds", False: "does NOT hold",
                                            None: "n/a"}[ok]))


def default_exe():
    for p in ("build/host-double/igi-sim",):
        q = os.path.join(ROOT, p)
        if os.path.exists(q):
            return q
    return None


def run_sim(exe, scenario, out, extra):
    cmd = [exe, "--scenario", scenario, "--out", out, "--design", "all", "--quiet"] + extra
    print("+", " ".join(cmd))
    subprocess.run(cmd, check=True)
    return load(os.path.join(out, "summary.json"))


def epo_condition(out_dir, s):
    """MODEL_NOTES 5.1: C is worse than B when e_po > e_hsf h at jamming onset."""
    j0 = s.get("mission", {}).get("jam_start_s")
    if j0 is None:
        return None
    best = None
    with open(os.path.join(out_dir, "nav_none.csv")) as fh:
        rows = csv.DictReader(line for line in fh if not line.startswith("#"))
        for r in rows:
            if float(r["t_s"]) >= j0 - 1e-6:
                best = r
                break
    if best is None:
        return None
    return float(best["baro_epo_ft"]) > float(best["e_hsf"]) * float(best["alt_ft"])


def random_study(exe, scenario, out, n, lin_args):
    counts, total, cond_agree = {}, 0, 0
    per_seed = []
    for k in range(1, n + 1):
        d = os.path.join(out, "random", "seed_%d" % k)
        s = run_sim(exe, scenario, d, ["--seed", str(k)] + lin_args)
        fnd = findings(s)
        cond = epo_condition(d, s)
        b_lt_c = (s["B"]["jam_peak_abs_dh_ft"] < s["C"]["jam_peak_abs_dh_ft"])
        per_seed.append((k, fnd, cond, b_lt_c))
        total += 1
        for name, ok in fnd:
            counts[name] = counts.get(name, 0) + (1 if ok else 0)
        if cond is not None and cond == b_lt_c:
            cond_agree += 1
    print("\nAll-random scenario (%s), %d seeds: how often each finding holds" % (scenario, n))
    lines = []
    for name, c in counts.items():
        lines.append("  %-70s %d / %d" % (name, c, total))
    lines.append("  %-70s %d / %d" % ("B < C in peak |dh| exactly when e_po > e_hsf h at "
                                     "jamming onset (MODEL_NOTES 5.1)", cond_agree, total))
    print("\n".join(lines))
    with open(os.path.join(out, "random", "findings.txt"), "w") as fh:
        fh.write("\n".join(lines) + "\n")
        for k, fnd, cond, b_lt_c in per_seed:
            fh.write("seed %d: e_po > e_hsf h at onset: %s; B < C: %s; %s\n" % (
                k, cond, b_lt_c, "; ".join("%s=%s" % (nm, ok) for nm, ok in fnd)))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True, help="directory of an igi-sim --design all run")
    ap.add_argument("--igi-sim", help="igi-sim executable (default build/host-double/igi-sim)")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--no-compare-lin", action="store_true",
                    help="do not run the other linearization")
    ap.add_argument("--random-seeds", type=int, default=0)
    ap.add_argument("--random-scenario",
                    default=os.path.join(ROOT, "tools", "scenarios", "f4_mission_random.yaml"))
    a = ap.parse_args(argv)

    s = load(os.path.join(a.out, "summary.json"))
    exe = a.igi_sim or default_exe()
    other = None
    if not a.no_compare_lin and exe:
        lin = s.get("linearization", "legacy")
        olin = "best_estimate" if lin == "legacy" else "legacy"
        try:
            other = run_sim(exe, s.get("scenario_abs", s["scenario"]), os.path.join(a.out, olin),
                            ["--linearization", olin, "--seed", str(s["seed"])])
        except (subprocess.CalledProcessError, OSError) as e:
            print("report: the %s run failed: %s" % (olin, e))
    title = "igi (%s, seed %s, %s) beside AFAL-TR-77-208" % (
        os.path.basename(s.get("scenario", "?")), s.get("seed"), s.get("linearization"))
    table = build_table(s, other)
    print_table(table, title)
    fnd = findings(s)
    print("\nThe report's findings on this run:")
    for name, ok in fnd:
        print("  %-70s %s" % (name, {True: "holds", False: "does NOT hold", None: "n/a"}[ok]))
    write_table_files(a.out, table, fnd, title)
    print("wrote", os.path.join(a.out, "report_table.md"), "and report_table.csv")

    if a.random_seeds > 0:
        if not exe:
            print("report: --random-seeds needs igi-sim (--igi-sim EXE)")
            return 1
        random_study(exe, a.random_scenario, a.out, a.random_seeds,
                     ["--linearization", s.get("linearization", "legacy")])

    if not a.no_plots:
        import plot_filter
        import plot_ins
        n = len(plot_ins.plot_all(plot_ins.read_csv(os.path.join(a.out, "nav_none.csv")),
                                  a.out, plot_ins.jam_window(a.out)))
        if any(os.path.exists(os.path.join(a.out, "run_%s.csv" % d)) for d in "ABC"):
            n += len(plot_filter.plot_all(a.out, a.out))
        print("wrote %d figure and table files into %s" % (n, a.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
