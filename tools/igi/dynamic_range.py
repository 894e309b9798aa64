"""Fixed-point dynamic range of the igi filter's internal quantities over a mission.

    python3 tools/dynamic_range.py CSV [CSV ...] [--json PATH] [--md PATH] [--word-bits W]
    python3 tools/dynamic_range.py --stream FILE --dump-raw EXE [--linearization L] ...

Input: the CSV files written by bench/filter/dump_raw (one per design): the scaled
state x, the U-D factors (D, and U above its unit diagonal) and the diagonal process
noise Q of the last time update, in the filter's internal units (docs/state_scaling.md),
after init, after every time update and after every scalar measurement update.  With
--stream, dump_raw (--dump-raw, e.g. build/host-double/bench/filter/dump_raw) is run
first on that filter input stream for designs A, B and C, writing
<json dir>/dynamic_range_raw_<D>.csv.

For every element and design:
  min     the smallest nonzero magnitude over the mission (exact zeros are skipped:
          a fixed-point word holds zero exactly)
  max     the largest magnitude
  I       integer bits a signed fixed-point format needs so that max < 2^I (may be
          zero or negative for an element always below 1/2: the format then has more
          fraction bits than the word has bits below the sign, i.e. an implied scale)
  F       fraction bits left in a W-bit word (default 32): W = 1 sign + I + F
  b_min   significant bits left to the smallest nonzero magnitude in that format,
          floor(log2 min) + 1 + F; b_min <= 0 means min rounds to zero
  span    log2(max / min), the dynamic range in bits
For the states, also the smallest 1-sigma (internal units, sqrt of
P_ii = D_i + sum_{j>i} U_ij^2 D_j over the rows after the first time update) and the
bits of the format below it (floor(log2 sigma_min) + 1 + F): the resolution of the
estimate in units of its own uncertainty.  Group figures ("one format for all D", ...)
take the largest I of the group and the b_min of its smallest element in that format.

Output: a table on stdout, PATH.json (default build/out/dynamic_range.json) and a
Markdown report (default docs/dynamic_range.md; --md '' to skip) whose header states
the command that produced it.
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys

import numpy as np

from igi.stream import LINEARIZATIONS

GROUPS = (("x", "state x"), ("d", "D"), ("u", "U (off-diagonal)"), ("q", "Q (diagonal)"))


def read_raw_csv(path):
    """One dump_raw CSV -> dict(meta, names, columns {name: np.array}, phase)."""
    meta = {"path": path, "scale": {}}
    header = None
    rows = []
    with open(path, newline="") as fp:
        for line in fp:
            if line.startswith("#"):
                words = line[1:].split()
                if words and words[0] == "design":
                    it = iter(words)
                    for k in it:
                        meta[k] = next(it, "")
                elif words and words[0] == "source":
                    meta["source"] = words[1] if len(words) > 1 else ""
                elif words and words[0] == "note":
                    meta["note"] = line[1:].strip()[len("note"):].strip()
                elif words and words[0] == "scale":
                    for w in words[1:]:
                        k, _, v = w.partition("=")
                        meta["scale"][k] = float(v)
                continue
            if header is None:
                header = next(csv.reader([line]))
                continue
            if line.strip():
                rows.append(next(csv.reader([line])))
    if header is None or not rows:
        raise SystemExit(f"dynamic_range: {path}: no header or no rows")
    idx = {h: i for i, h in enumerate(header)}
    for need in ("design", "phase", "cycle"):
        if need not in idx:
            raise SystemExit(f"dynamic_range: {path}: column {need!r} missing")
    cols = {}
    for h, i in idx.items():
        if h.split("_", 1)[0] in ("x", "d", "u", "q") or h == "t_s":
            cols[h] = np.array([float(r[i]) for r in rows])
    meta["design"] = rows[0][idx["design"]]
    phase = np.array([r[idx["phase"]] for r in rows])
    cycle = np.array([int(r[idx["cycle"]]) for r in rows])
    names = [h[2:] for h in header if h.startswith("x_")]
    return {"meta": meta, "names": names, "cols": cols, "phase": phase, "cycle": cycle,
            "header": header}


def int_bits(vmax):
    """Integer bits I with vmax < 2^I (signed format; the sign bit not counted)."""
    return int(math.floor(math.log2(vmax))) + 1


def element_stats(v, word_bits, settled):
    """Stats of one element over all rows, and I / max over the rows `settled`."""
    a = np.abs(v)
    nz = a[a > 0.0]
    if nz.size == 0:
        return {"min_nonzero": None, "max": 0.0, "int_bits": None, "frac_bits": None,
                "bits_at_min": None, "span_bits": None, "max_settled": None,
                "int_bits_settled": None}
    vmin, vmax = float(nz.min()), float(nz.max())
    i_b = int_bits(vmax)
    f_b = word_bits - 1 - i_b
    a_s = a[settled]
    s_max = float(a_s.max()) if a_s.size else 0.0
    return {"min_nonzero": vmin, "max": vmax, "int_bits": i_b, "frac_bits": f_b,
            "bits_at_min": int(math.floor(math.log2(vmin))) + 1 + f_b,
            "span_bits": math.log2(vmax / vmin),
            "max_settled": s_max, "int_bits_settled": int_bits(s_max) if s_max > 0 else None}


def sigma_min(raw):
    """Smallest 1-sigma of every state (internal units) after the first time update."""
    names = raw["names"]
    n = len(names)
    keep = raw["cycle"] >= 1
    out = {}
    for i in range(n):
        p = raw["cols"]["d_" + names[i]][keep].copy()
        for j in range(i + 1, n):
            u = raw["cols"][f"u_{names[i]}_{names[j]}"][keep]
            p += u * u * raw["cols"]["d_" + names[j]][keep]
        out[names[i]] = float(np.sqrt(p.min())) if p.size else None
    return out


def bits_at(v, frac_bits):
    return int(math.floor(math.log2(v))) + 1 + frac_bits


def analyse(raw, word_bits, settle_s):
    settled = raw["cols"]["t_s"] >= settle_s
    elems = {}
    for h, v in raw["cols"].items():
        if h == "t_s":
            continue
        elems[h] = element_stats(v, word_bits, settled)
    sig = sigma_min(raw)
    for name in raw["names"]:
        e = elems["x_" + name]
        s = sig[name]
        e["sigma_min"] = s
        e["bits_at_sigma_min"] = (bits_at(s, e["frac_bits"])
                                  if s and e["frac_bits"] is not None else None)
    groups = {}
    for g, label in GROUPS:
        es = [(h, e) for h, e in elems.items() if h.startswith(g + "_") and e["max"] > 0.0]
        if not es:
            continue
        h_i, e_i = max(es, key=lambda t: t[1]["int_bits"])
        h_m, e_m = min(es, key=lambda t: t[1]["min_nonzero"])
        f_b = word_bits - 1 - e_i["int_bits"]
        gr = {"label": label, "int_bits": e_i["int_bits"], "int_bits_element": h_i,
              "frac_bits": f_b, "min_nonzero": e_m["min_nonzero"], "min_element": h_m,
              "bits_at_min": bits_at(e_m["min_nonzero"], f_b),
              "span_bits": math.log2(e_i["max"] / e_m["min_nonzero"])}
        ss = [(h, e) for h, e in es if e["int_bits_settled"] is not None]
        if ss:
            h_s, e_s = max(ss, key=lambda t: t[1]["int_bits_settled"])
            gr["int_bits_settled"] = e_s["int_bits_settled"]
            gr["int_bits_settled_element"] = h_s
            gr["frac_bits_settled"] = word_bits - 1 - e_s["int_bits_settled"]
        if g == "x":
            h_sg = min(raw["names"], key=lambda nm: elems["x_" + nm]["sigma_min"])
            gr["sigma_min"] = elems["x_" + h_sg]["sigma_min"]
            gr["sigma_min_element"] = "x_" + h_sg
            gr["bits_at_sigma_min"] = bits_at(gr["sigma_min"], f_b)
        if g == "d":
            # the smallest D in the format fixed by the settled part of the mission
            # (the initial variances, larger, would then have to be clipped or
            # start in a different scale)
            gr["bits_at_min_settled"] = (bits_at(e_m["min_nonzero"], gr["frac_bits_settled"])
                                         if "frac_bits_settled" in gr else None)
        groups[g] = gr
    return {"design": raw["meta"]["design"], "n_states": len(raw["names"]),
            "names": raw["names"], "source": raw["meta"].get("source", ""),
            "linearization": raw["meta"].get("linearization", ""),
            "note": raw["meta"].get("note", ""),
            "precision": raw["meta"].get("precision", ""), "csv": raw["meta"]["path"],
            "rows": int(raw["phase"].size), "cycles": int(raw["cycle"].max()),
            "settle_s": settle_s,
            "scale": raw["meta"]["scale"], "elements": elems, "groups": groups}


# ---- formatting --------------------------------------------------------------

def g3(v):
    return "-" if v is None else f"{v:.3g}"


def ib(v):
    return "-" if v is None else str(v)


def state_rows(res):
    """One row per state: x, D and Q figures."""
    out = []
    for name in res["names"]:
        x = res["elements"]["x_" + name]
        d = res["elements"]["d_" + name]
        q = res["elements"]["q_" + name]
        span = None if d["span_bits"] is None else round(d["span_bits"])
        out.append((name, g3(x["max"]), ib(x["int_bits"]), g3(x["sigma_min"]),
                    ib(x["bits_at_sigma_min"]), g3(d["min_nonzero"]), g3(d["max"]),
                    ib(d["int_bits"]), ib(d["int_bits_settled"]), ib(d["bits_at_min"]),
                    ib(span), g3(q["max"]), ib(q["int_bits"])))
    return out


STATE_HEAD = ("state", "max abs x", "I_x", "sigma min", "b_sigma", "D min", "D max", "I_D",
              "I_D set", "b_Dmin", "span_D", "q max", "I_q")


def group_lines(res):
    """Plain-text description of the one-format-per-group figures."""
    out = []
    for g, gr in res["groups"].items():
        t = (f"{gr['label']}: I {gr['int_bits']} ({gr['int_bits_element']}), F "
             f"{gr['frac_bits']}; smallest nonzero {gr['min_nonzero']:.3g} "
             f"({gr['min_element']}) keeps b = {gr['bits_at_min']}; span "
             f"{gr['span_bits']:.0f} bits")
        if "int_bits_settled" in gr:
            t += (f"; t >= {res['settle_s']:g} s: I {gr['int_bits_settled']} "
                  f"({gr['int_bits_settled_element']})")
        if g == "x":
            t += (f"; smallest sigma {gr['sigma_min']:.3g} ({gr['sigma_min_element']}) "
                  f"keeps b = {gr['bits_at_sigma_min']}")
        if g == "d" and gr.get("bits_at_min_settled") is not None:
            t += f", the smallest D then keeps b = {gr['bits_at_min_settled']}"
        out.append(t)
    return out


def top_u(res, k):
    us = [(h, e) for h, e in res["elements"].items() if h.startswith("u_") and e["max"] > 0]
    us.sort(key=lambda t: (-t[1]["int_bits"], -t[1]["max"]))
    return us[:k]


def u_grid(res, key):
    names = res["names"]
    n = len(names)
    grid = [["" for _ in range(n)] for _ in range(n)]
    for i in range(n):
        for j in range(i + 1, n):
            e = res["elements"][f"u_{names[i]}_{names[j]}"]
            grid[i][j] = ib(e[key])
    return grid


def print_table(results, word_bits):
    for res in results:
        print(f"\ndesign {res['design']} ({res['n_states']} states, {res['cycles']} cycles, "
              f"{res['rows']} rows; {res['linearization']}, {res['precision']}; "
              f"source {res['source']})")
        print(f"  {word_bits}-bit signed words: 1 sign + I integer + F = {word_bits - 1} - I "
              "fraction bits; b = significant bits left to a value; "
              f"'I_D set' = I of D for t >= {res['settle_s']:g} s")
        w = (8, 9, 4, 9, 7, 9, 9, 4, 7, 6, 6, 9, 4)
        print("  " + " ".join(h.rjust(x) for h, x in zip(STATE_HEAD, w, strict=True)))
        for r in state_rows(res):
            print("  " + " ".join(str(c).rjust(x) for c, x in zip(r, w, strict=True)))
        print("  U elements needing the most integer bits:")
        for h, e in top_u(res, 6):
            print(f"    {h:22s} max {e['max']:.3g}  I {e['int_bits']}  min {e['min_nonzero']:.3g}"
                  f"  b_min {e['bits_at_min']}")
        print("  one format per group:")
        for t in group_lines(res):
            print("    " + t)


def write_md(path, results, word_bits, regen):
    lines = []
    add = lines.append
    add("# Dynamic range of the filter's internal quantities (fixed-point study)")
    add("")
    add("<!-- generated by tools/dynamic_range.py; do not edit by hand. Regenerate with:")
    for c in regen:
        add(f"     {c}")
    add("-->")
    add("")
    add("Generated by `tools/dynamic_range.py` from the CSV that `bench/filter/dump_raw` "
        "writes when it replays a filter input stream through the filter "
        "(`firmware/include/igi/filter.h`). Every quantity is in the filter's internal, "
        "scaled units (`docs/state_scaling.md`: x_internal = scale × x_report), sampled "
        "after init, after every time update and after every scalar measurement update.")
    add("")
    add(f"Format: a signed {word_bits}-bit word, 1 sign bit + I integer bits + "
        f"F = {word_bits - 1} − I fraction bits, with I the smallest integer such that "
        "max |v| < 2^I (I ≤ 0 means an element always below ½: an implied scale). "
        "b = floor(log2 v) + 1 + F is the number of significant bits the format leaves to "
        "a value v: b_min for the smallest nonzero magnitude (b ≤ 0: it rounds to zero), "
        "b_sigma for the smallest 1σ of a state (P_ii from U and D, after the first time "
        "update), i.e. the estimate's resolution in units of its own uncertainty. span is "
        "log2(max/min nonzero). Exact zeros are skipped (a fixed-point word holds zero "
        "exactly).")
    add("")
    add("Reading. The smallest nonzero magnitude is what a format must resolve only "
        "where small values carry information. D is a variance: its smallest value "
        "must keep enough bits (b_Dmin) or the factorization loses precision or "
        "positivity. A state passes through zero and its U elements start at zero, so "
        "their smallest magnitudes are transients; for a state the criterion is b_sigma "
        "(the LSB against the state's own 1σ), and a U element below the LSB only "
        "perturbs P by about LSB² D. U_ij carries the unit of state i over state j, so "
        "the position-velocity elements are large even when the states are scaled.")
    add("")
    add("## Summary")
    add("")
    add(summary_md(results, word_bits))
    for res in results:
        add("")
        add(f"## Design {res['design']} ({res['n_states']} states)")
        add("")
        add(f"Source `{res['source']}`, {res['cycles']} cycles, {res['rows']} samples, "
            f"linearization {res['linearization']}, {res['precision']} build."
            + (f" Stream: {res['note']}." if res["note"] else ""))
        add("")
        add("| " + " | ".join(STATE_HEAD) + " |")
        add("|" + "---|" * len(STATE_HEAD))
        for r in state_rows(res):
            add("| " + " | ".join(str(c) for c in r) + " |")
        add("")
        add("One format per group (the largest I of the group; b of its smallest "
            "element in that format):")
        add("")
        for t in group_lines(res):
            add("- " + t.replace("_", "\\_"))
        add("")
        add("U elements needing the most integer bits:")
        add("")
        add("| element | max | I | min nonzero | b_min |")
        add("|---|---|---|---|---|")
        for h, e in top_u(res, 10):
            add(f"| `{h}` | {e['max']:.3g} | {e['int_bits']} | {e['min_nonzero']:.3g} | "
                f"{e['bits_at_min']} |")
        add("")
        add("Integer bits I of every U element (row i, column j > i):")
        add("")
        names = res["names"]
        grid = u_grid(res, "int_bits")
        add("| | " + " | ".join(names) + " |")
        add("|---|" + "---|" * len(names))
        for i, name in enumerate(names):
            add(f"| **{name}** | " + " | ".join(grid[i]) + " |")
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as fp:
        fp.write("\n".join(lines) + "\n")


def summary_md(results, word_bits):
    """Data-driven summary: the elements needing most integer bits, the group formats."""
    best = {}
    for res in results:
        for h, e in res["elements"].items():
            if e["int_bits"] is None:
                continue
            b = best.setdefault(h, {"I": e["int_bits"], "Iset": e["int_bits_settled"],
                                    "max": e["max"], "designs": []})
            if e["int_bits"] > b["I"]:
                b.update(I=e["int_bits"], max=e["max"])
            if e["int_bits_settled"] is not None and (b["Iset"] is None
                                                       or e["int_bits_settled"] > b["Iset"]):
                b["Iset"] = e["int_bits_settled"]
            b["designs"].append(res["design"])
    top = sorted(best.items(), key=lambda t: (-t[1]["I"], -t[1]["max"]))[:10]
    settle = results[0]["settle_s"]
    lines = ["Elements needing the most integer bits (largest over the designs that have "
             f"them; in brackets the figure for t ≥ {settle:g} s):", ""]
    for h, b in top:
        lines.append(f"- `{h}` ({''.join(b['designs'])}): I = {b['I']} "
                     f"(max {b['max']:.3g}) [{ib(b['Iset'])}]")
    lines.append("")
    lines.append(f"One {word_bits}-bit format per group, worst design:")
    lines.append("")
    for g, label in GROUPS:
        grs = [(r["design"], r["groups"][g]) for r in results if g in r["groups"]]
        if not grs:
            continue
        d_i, gi = max(grs, key=lambda t: t[1]["int_bits"])
        d_m, gm = min(grs, key=lambda t: t[1]["bits_at_min"])
        t = (f"- {label}: I = {gi['int_bits']} (`{gi['int_bits_element']}`, {d_i}), "
             f"span up to {max(x[1]['span_bits'] for x in grs):.0f} bits; the smallest "
             f"nonzero (`{gm['min_element']}`, {d_m}) keeps b = {gm['bits_at_min']}")
        if g == "x":
            d_s, gs = min(grs, key=lambda t2: t2[1]["bits_at_sigma_min"])
            t += (f"; the smallest 1σ (`{gs['sigma_min_element']}`, {d_s}) keeps "
                  f"b = {gs['bits_at_sigma_min']}")
        if g == "d":
            d_s, gs = max(grs, key=lambda t2: t2[1].get("int_bits_settled", -99))
            t += (f"; for t ≥ {settle:g} s I = {gs.get('int_bits_settled')} and the "
                  f"smallest D keeps b = {gs.get('bits_at_min_settled')}")
        lines.append(t + ".")
    return "\n".join(lines)


def highlights(results):
    """Elements needing the most integer bits across designs (for the JSON)."""
    allel = []
    for res in results:
        for h, e in res["elements"].items():
            if e["int_bits"] is not None:
                allel.append({"design": res["design"], "element": h, "int_bits": e["int_bits"],
                              "max": e["max"]})
    allel.sort(key=lambda t: (-t["int_bits"], -t["max"]))
    return allel[:12]


def run_dump(args):
    out_dir = os.path.dirname(os.path.abspath(args.json)) if args.json else "."
    os.makedirs(out_dir, exist_ok=True)
    base = os.path.join(out_dir, "dynamic_range_raw.csv")
    cmd = [args.dump_raw, "--stream", args.stream, "--out", base, "--design", "all"]
    if args.linearization:
        cmd += ["--linearization", args.linearization]
    subprocess.run(cmd, check=True)
    return [os.path.join(out_dir, f"dynamic_range_raw_{d}.csv") for d in "ABC"]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("csv", nargs="*", help="dump_raw CSV files (one per design)")
    ap.add_argument("--stream", help="filter input stream: run dump_raw on it first")
    ap.add_argument("--dump-raw", help="the dump_raw executable (with --stream)")
    ap.add_argument("--linearization", choices=LINEARIZATIONS,
                    help="passed to dump_raw (with --stream; default: the filter's)")
    ap.add_argument("--json", default="build/out/dynamic_range.json")
    ap.add_argument("--md", default="docs/dynamic_range.md", help="'' to skip")
    ap.add_argument("--word-bits", type=int, default=32)
    ap.add_argument("--regen", action="append", default=[],
                    help="a command line for the Markdown's 'regenerate with' note "
                         "(repeatable; default: this tool's own command line)")
    ap.add_argument("--settle-s", type=float, default=100.0,
                    help="start of the settled part of the mission (s) for the "
                         "'I after settling' figures (default 100, the report's "
                         "pre-jamming window)")
    args = ap.parse_args(argv)
    if args.stream:
        if not args.dump_raw:
            ap.error("--stream needs --dump-raw")
        files = run_dump(args) + list(args.csv)
    else:
        files = list(args.csv)
    if not files:
        ap.error("no CSV given")
    if not 8 <= args.word_bits <= 64:
        ap.error("--word-bits must lie in 8..64")
    results = [analyse(read_raw_csv(p), args.word_bits, args.settle_s) for p in files]
    results.sort(key=lambda r: r["design"])
    print_table(results, args.word_bits)
    command = "python3 tools/dynamic_range.py " + " ".join(
        (argv if argv is not None else sys.argv[1:]))
    regen = args.regen if args.regen else [command]
    doc = {"word_bits": args.word_bits, "command": command,
           "highlights_int_bits": highlights(results),
           "designs": {r["design"]: r for r in results}}
    if args.json:
        os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
        with open(args.json, "w") as fp:
            json.dump(doc, fp, indent=1)
        print(f"\nwrote {args.json}")
    if args.md:
        write_md(args.md, results, args.word_bits, regen)
        print(f"wrote {args.md}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
