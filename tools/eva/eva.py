#!/usr/bin/env python3
"""Frama-C Eva over the firmware (`make eva`; docs/verification.md).

One Eva run per precision (double on x86_64, float on x86_32, the 32-bit
data model of the flight targets) and design (A, B, C, D): every C file of
firmware/src with the driver verification/eva/driver.c (entry point
eva_main, -DEVA_DESIGN=<1..4>), the stubs of verification/eva/stubs.h
force-included, -eva-precision N.  Runs go JOBS at a time.

Each run's log and the Report plug-in's CSV of every property are kept in
OUT/<precision>-<design>.{log,csv}.  An alarm is a property the analysis
emitted that it could not prove (status Unknown or Invalid, not dead code):
a run-time-error assertion (non-finite float, invalid memory access,
uninitialized read, ...) or a precondition of a library function (sqrt,
memcpy, ...).  Counted once per precision however many designs reach it
(the same file, line, kind and property), by kind; the statements the
analyses reached are counted too (an analysis that reaches less proves
less).  Writes OUT/report.md and OUT/summary.json, prints the table, and
exits 1 when a precision has more alarms of a kind, or reaches fewer
statements, than verification/eva/baseline.txt allows (a ratchet: lower it
when the counts go down, --write-baseline); 2 when frama-c is missing or a
run fails.  Standard library only.
"""
import argparse
import collections
import concurrent.futures
import csv
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
DRIVER = "verification/eva/driver.c"
STUBS = "verification/eva/stubs.h"
BASELINE = "verification/eva/baseline.txt"
DESIGNS = (("A", 1), ("B", 2), ("C", 3), ("D", 4))
# precision -> (extra preprocessor definitions, Frama-C machdep)
PRECISIONS = {
    "double": ([], "x86_64"),
    "float": (["-DIGI_USE_FLOAT"], "x86_32"),
}
# On top of -eva-precision: every loop of up to 20 turns unrolled (the
# kernels' loops over the 15..19 states, so an index is one value, not an
# interval), and one alarm per property however many paths raise it.
# The driver's own functions get their own slevel, so that the states the
# split below keeps apart stay apart in the driver whatever -eva-precision.
EVA_OPTIONS = ("-eva-auto-loop-unroll", "20", "-eva-remove-redundant-alarms",
               "-eva-slevel-function",
               "eva_flight:64,eva_ins_step:16,eva_measurements:64,eva_design:16")
# The calls whose status the driver branches on: their return states are
# kept apart by IGI_OK / not IGI_OK, so that the filter of a successful call
# is not merged with the untouched one of a refused call.
SPLIT_RETURN = ("igi_filter_default_config_abi", "igi_filter_config_check_abi",
                "igi_filter_init_abi", "igi_filter_ins_sample", "igi_filter_time_update")
# The Report plug-in's property kinds, by the name the report prints.
KIND_NAMES = {
    "is_nan_or_infinite": "non-finite float",
    "mem_access": "invalid memory access",
    "index_bound": "index out of bounds",
    "initialization": "uninitialized read",
    "float_to_int": "float-to-int overflow",
    "signed_overflow": "signed overflow",
    "unsigned_overflow": "unsigned overflow",
    "signed_downcast": "signed downcast",
    "division_by_zero": "division by zero",
    "shift": "invalid shift",
    "pointer_value": "invalid pointer",
    "dangling_pointer": "dangling pointer",
    "differing_blocks": "pointer comparison",
    "separation": "overlapping copy",
    "bool_value": "invalid bool",
    "function_pointer": "invalid function pointer",
}
# Kinds that are the code's annotations or the libraries' contracts, not
# alarms (their status is that of the specification, "Considered valid").
NOT_ALARMS = ("assigns clause", "from clause", "postcondition", "termination clause",
              "exits clause", "complete behaviors", "disjoint behaviors")
SUMMARY_REACHED = re.compile(r"In these functions, (\d+) statements reached \(out of (\d+)\)")
SUMMARY_FUNCS = re.compile(r"(\d+) functions analyzed \(out of (\d+)\)")


def kind_name(kind):
    if kind.startswith("precondition of "):
        return "precondition of " + kind[len("precondition of "):]
    if kind == "precondition":
        return "precondition"
    return KIND_NAMES.get(kind, kind)


def is_alarm(row):
    status = row["status"]
    if row["property kind"] in NOT_ALARMS:
        return False
    # A library function's own precondition: the consolidated status of its
    # call sites, each of which is listed ("precondition of f") and counted.
    if row["property kind"] == "precondition" and not row["directory"].startswith(ROOT):
        return False
    if "dead" in status.lower():
        return False
    return status.startswith("Unknown") or status.startswith("Invalid")


def frama_c_command(precision, design_no, eva_precision, csv_path, defines=()):
    defs, machdep = PRECISIONS[precision]
    defs = [*defs, *("-D" + d for d in defines)]
    cpp = " ".join(["-I" + os.path.join(ROOT, "firmware/include"),
                    "-I" + os.path.join(ROOT, "firmware/src"),
                    "-DEVA_DESIGN=%d" % design_no, *defs,
                    "-include", os.path.join(ROOT, STUBS)])
    sources = sorted(glob.glob(os.path.join(ROOT, "firmware/src/*.c")))
    return (["frama-c", "-machdep", machdep, "-cpp-extra-args=" + cpp, *sources,
             os.path.join(ROOT, DRIVER), "-main", "eva_main",
             "-eva", "-eva-precision", str(eva_precision), *EVA_OPTIONS,
             "-eva-split-return-function", ",".join(f + ":0" for f in SPLIT_RETURN),
             "-eva-use-spec", "igi__not_a_number", "-eva-no-show-progress",
             "-then", "-report-csv", csv_path, "-report-no-proven"])


def run_one(precision, design, design_no, eva_precision, out_dir, timeout_s, defines=()):
    name = "%s-%s" % (precision, design)
    log_path = os.path.join(out_dir, name + ".log")
    csv_path = os.path.join(out_dir, name + ".csv")
    if os.path.exists(csv_path):
        os.remove(csv_path)
    cmd = frama_c_command(precision, design_no, eva_precision, csv_path, defines)
    t0 = time.monotonic()
    with open(log_path, "w", encoding="utf-8") as log:
        log.write("# " + " ".join(cmd) + "\n")
        log.flush()
        try:
            rc = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, cwd=out_dir,
                                timeout=timeout_s, check=False).returncode
        except subprocess.TimeoutExpired:
            rc = "timeout after %d s" % timeout_s
    seconds = time.monotonic() - t0
    result = {"name": name, "precision": precision, "design": design, "rc": rc,
              "seconds": round(seconds, 1), "log": os.path.relpath(log_path, ROOT),
              "alarms": [], "reached": 0, "statements": 0, "functions": 0}
    with open(log_path, encoding="utf-8", errors="replace") as log:
        text = log.read()
    m = SUMMARY_REACHED.search(text)
    if m:
        result["reached"], result["statements"] = int(m.group(1)), int(m.group(2))
    m = SUMMARY_FUNCS.search(text)
    if m:
        result["functions"] = int(m.group(1))
    if rc == 0 and os.path.exists(csv_path):
        with open(csv_path, encoding="utf-8", newline="") as f:
            for row in csv.DictReader(f, delimiter="\t"):
                if is_alarm(row):
                    result["alarms"].append({
                        "file": row["file"], "line": int(row["line"] or 0),
                        "function": row["function"], "kind": kind_name(row["property kind"]),
                        "status": row["status"], "property": row["property"]})
    return result


def read_baseline(path):
    base = {}
    if not os.path.exists(path):
        return base
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            precision, value = line.rsplit(None, 1)
            prec, _, key = precision.partition(" ")
            base[(prec, key.strip())] = int(value)
    return base


def write_baseline(path, totals, eva_precision):
    lines = ["# The Eva gate (make eva, tools/eva/eva.py): per precision, the most",
             "# alarms of each kind and in all, and the fewest statements reached, that",
             "# the analyses may give at -eva-precision %d.  A ratchet: lower the counts"
             % eva_precision,
             "# (raise reached) when the analysis improves, never the other way; the goal",
             "# is no alarm (docs/verification.md).  Regenerate with",
             "#   python3 tools/eva/eva.py --write-baseline",
             "# after a change that lowers them.",
             "eva-precision %d" % eva_precision]
    for prec in sorted(totals):
        t = totals[prec]
        lines.append("%s reached %d" % (prec, t["reached"]))
        lines.append("%s total %d" % (prec, t["total"]))
        for kind in sorted(t["kinds"]):
            lines.append("%s %s %d" % (prec, kind, t["kinds"][kind]))
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


def unique_alarms(results, prec):
    seen = {}
    for r in results:
        if r["precision"] != prec:
            continue
        for a in r["alarms"]:
            key = (a["file"], a["line"], a["kind"], a["property"])
            entry = seen.setdefault(key, dict(a, designs=[]))
            entry["designs"].append(r["design"])
    return sorted(seen.values(), key=lambda a: (a["file"], a["line"], a["kind"], a["property"]))


def report(results, totals, eva_precision, version, wall_s, verdicts, gate_note, out_dir):
    md = ["# Frama-C Eva over the firmware", "",
          "%s, -eva-precision %d, `make eva` (tools/eva/eva.py); %.0f s in all." % (
              version, eva_precision, wall_s), "",
          "| run | seconds | functions | statements reached | alarms (this run) |",
          "|---|---|---|---|---|"]
    for r in results:
        md.append("| %s | %s | %d | %d / %d | %d |" % (r["name"], r["seconds"], r["functions"],
                                                     r["reached"], r["statements"],
                                                     len(r["alarms"])))
    md += ["", "Alarms, each location and property once per precision:", "",
           "| precision | kind | alarms |", "|---|---|---|"]
    for prec in sorted(totals):
        for kind, n in sorted(totals[prec]["kinds"].items()):
            md.append("| %s | %s | %d |" % (prec, kind, n))
        md.append("| %s | **all** | **%d** |" % (prec, totals[prec]["total"]))
    md += ["", "Gate: " + (gate_note or "; ".join(verdicts) or "within the baseline"), ""]
    for prec in sorted(totals):
        md += ["## %s: alarms by file and function" % prec, ""]
        by_fn = collections.Counter()
        for a in unique_alarms(results, prec):
            by_fn[(a["file"], a["function"], a["kind"])] += 1
        md += ["| file | function | kind | alarms |", "|---|---|---|---|"]
        for (fil, fn, kind), n in sorted(by_fn.items()):
            md.append("| %s | %s | %s | %d |" % (fil, fn, kind, n))
        md += ["", "## %s: every alarm" % prec, "",
               "| location | function | kind | designs | property |", "|---|---|---|---|---|"]
        for a in unique_alarms(results, prec):
            md.append("| %s:%d | %s | %s | %s | `%s` |" % (
                a["file"], a["line"], a["function"], a["kind"], "".join(a["designs"]),
                a["property"].replace("|", "\\|")))
        md.append("")
    with open(os.path.join(out_dir, "report.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(md))
    with open(os.path.join(out_dir, "summary.json"), "w", encoding="utf-8") as f:
        json.dump({"version": version, "eva_precision": eva_precision, "seconds": round(wall_s),
                   "totals": totals, "verdicts": verdicts, "gate_note": gate_note,
                   "runs": [{k: v for k, v in r.items() if k != "alarms"} for r in results]},
                  f, indent=1, sort_keys=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--precision", type=int, default=None,
                    help="-eva-precision (default: the baseline's)")
    ap.add_argument("--precisions", default="double,float")
    ap.add_argument("--designs", default="A,B,C,D")
    ap.add_argument("--out", default=os.path.join(ROOT, "build/out/eva"))
    ap.add_argument("--baseline", default=os.path.join(ROOT, BASELINE))
    ap.add_argument("--timeout", type=int, default=900, help="seconds per run")
    ap.add_argument("-D", dest="defines", action="append", default=[],
                    help="a definition for the driver, e.g. -D EVA_LIN=0 (not gated)")
    ap.add_argument("--write-baseline", action="store_true",
                    help="write the counts of this run as the baseline")
    args = ap.parse_args()

    if shutil.which("frama-c") is None:
        print("eva: frama-c not found (Debian 12: apt-get install frama-c-base); "
              "nothing analysed", file=sys.stderr)
        return 2
    version = "Frama-C " + subprocess.run(["frama-c", "-version"], capture_output=True,
                                          text=True, check=False).stdout.strip()
    base = read_baseline(args.baseline)
    eva_precision = args.precision
    if eva_precision is None:
        eva_precision = base.get(("eva-precision", ""), 0)
    precisions = [p for p in args.precisions.split(",") if p]
    designs = [d for d in DESIGNS if d[0] in args.designs.split(",")]
    os.makedirs(args.out, exist_ok=True)
    print("eva: %s, -eva-precision %d, %d runs, %d at a time -> %s" % (
        version, eva_precision, len(precisions) * len(designs), args.jobs,
        os.path.relpath(args.out, ROOT)), flush=True)
    t0 = time.monotonic()
    jobs = [(p, d, n) for p in precisions for d, n in designs]
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futs = [pool.submit(run_one, p, d, n, eva_precision, args.out, args.timeout,
                            args.defines)
                for p, d, n in jobs]
        for fut in concurrent.futures.as_completed(futs):
            r = fut.result()
            print("eva: %-8s %6.1f s, %4d alarms, %d of %d statements reached%s" % (
                r["name"], r["seconds"], len(r["alarms"]), r["reached"], r["statements"],
                "" if r["rc"] == 0 else "  FAILED (%s; %s)" % (r["rc"], r["log"])), flush=True)
            results.append(r)
    results.sort(key=lambda r: (r["precision"], r["design"]))
    wall_s = time.monotonic() - t0
    failed = [r["name"] for r in results if r["rc"] != 0]

    totals = {}
    for prec in precisions:
        kinds = collections.Counter(a["kind"] for a in unique_alarms(results, prec))
        totals[prec] = {"total": sum(kinds.values()), "kinds": dict(kinds),
                        "reached": sum(r["reached"] for r in results if r["precision"] == prec)}

    verdicts = []
    if args.write_baseline:
        if args.defines:
            print("eva: the baseline is of the driver as committed, without -D", file=sys.stderr)
            return 2
        if failed:
            print("eva: not writing a baseline from failed runs", file=sys.stderr)
            return 2
        write_baseline(args.baseline, totals, eva_precision)
        print("eva: baseline written to %s" % os.path.relpath(args.baseline, ROOT))
        base = read_baseline(args.baseline)
    gated = base.get(("eva-precision", ""), eva_precision) == eva_precision
    if args.defines and not args.write_baseline:
        print("eva: driver definitions %s: counts reported, not gated" % " ".join(args.defines))
        gated, base = False, {}
    elif not gated:
        print("eva: the baseline is for -eva-precision %d: counts at %d reported, not gated" % (
            base[("eva-precision", "")], eva_precision))
        base = {}
    elif not base:
        verdicts.append("no baseline (%s): write one with --write-baseline" % BASELINE)
    for prec in precisions if gated else []:
        t = totals[prec]
        for kind, n in sorted(t["kinds"].items()) + [("total", t["total"])]:
            allowed = base.get((prec, kind), 0)
            if n > allowed:
                verdicts.append("%s %s: %d alarms > baseline %d" % (prec, kind, n, allowed))
        if (prec, "reached") in base and t["reached"] < base[(prec, "reached")]:
            verdicts.append("%s: %d statements reached < baseline %d" % (
                prec, t["reached"], base[(prec, "reached")]))
    gate_note = "" if gated else ("not gated (another -eva-precision or driver definitions "
                                  "than the baseline's)")
    report(results, totals, eva_precision, version, wall_s, verdicts, gate_note, args.out)

    print("eva: alarms per precision and kind (each location once):")
    for prec in precisions:
        t = totals[prec]
        for kind, n in sorted(t["kinds"].items()):
            print("eva:   %-6s %-34s %5d  (baseline %d)" % (prec, kind, n,
                                                          base.get((prec, kind), 0)))
        print("eva:   %-6s %-34s %5d  (baseline %d); %d statements reached (baseline %s)" % (
            prec, "ALL", t["total"], base.get((prec, "total"), 0), t["reached"],
            base.get((prec, "reached"), "-")))
    lower = [(p, k) for (p, k), v in base.items() if p in totals and k not in ("reached",)
             and (totals[p]["kinds"].get(k, 0) if k != "total" else totals[p]["total"]) < v]
    print("eva: report %s, %.0f s" % (os.path.relpath(os.path.join(args.out, "report.md"), ROOT),
                                     wall_s))
    if failed:
        print("eva: FAILED runs: %s" % ", ".join(failed), file=sys.stderr)
        return 2
    if not gated:
        return 0
    if verdicts:
        print("eva: FAIL: " + "; ".join(verdicts), file=sys.stderr)
        return 1
    if lower:
        print("eva: below the baseline (%s): lower %s (--write-baseline)" % (
            ", ".join("%s %s" % pk for pk in sorted(lower)), BASELINE))
    print("eva: PASS (within the baseline)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
