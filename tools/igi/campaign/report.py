"""The Markdown summary and the figures of a Monte Carlo campaign (docs/campaign.md).

    write_outputs(campaign_dir, stats)

writes DIR/summary.md (render_summary) and DIR/figures/*.png (igi.campaign.figures) from
the statistics of stats.json (its schema is in docs/campaign.md).  The summary is a pure
function of the stats and the directory name: the same stats give the same bytes, so a
resumed campaign, or one reduced with another number of workers, gives the same
summary.md.  Every sentence of its conclusions is computed from the numbers it states (the
comparisons, the verdicts, the trends); none is written by hand.  Neither stats.json nor
the blocks are ever changed.

The statistics themselves (ensemble moments, ANEES and its chi-square band, NIS,
Clopper-Pearson and paired-t intervals) are computed by igi.campaign.stats (the reduction);
this module only presents them.  Designs A, B, C are the report's vertical channels
(AFAL-TR-77-208 Section III); D is igi's own design (docs/design_d.md: A's altimeter states,
the baro measurement, the horizontal accelerometer states), marked so wherever it is named
(design_label); "none" is the unaided baro-inertial INS (Section II).
"""

import math
import os
import shlex

from . import stats as campaign_stats

DESIGNS = ("A", "B", "C", "D")
GROUPS = ("position", "velocity", "attitude", "clock", "altimeter", "accelerometer")
NIS_KINDS = (("pr", "pr"), ("prr", "prr"), ("baro", "baro"))
# How a design is named in the tables and figure legends: D is not the report's.
D_LABEL = "D (igi's design, not the report's)"
WINDOWS = ("pre_jam", "jam", "post_jam")
WINDOW_TITLE = {"pre_jam": "before jamming", "jam": "in jamming", "post_jam": "after jamming"}
LINS = ("legacy", "best_estimate")

# The altimeter state each design holds through jamming (the run field "D.held_est").
HELD_STATE = {"A": "e_hsf", "B": "e_bh (ft)", "C": "e_seff", "D": "e_hsf"}

# The scenario key of the Myers-Butler variant of design C (docs/scenario.md).
MB_KEY = "filter.design_c.scale_factor"
MB_CONSTANT, MB_WALK = "random_constant", "random_walk"

# The probabilities of stats.json, in the order of the table, with what each counts.
PROBABILITIES = (
    ("A_smallest_peak_abs_dh", "A has the smallest peak |δh| in jamming (of A, B, C)"),
    ("A_smallest_peak_abs_dvz", "A has the smallest peak |δvz| in jamming (of A, B, C)"),
    ("A_smallest_both", "A has the smallest peak |δh| and the smallest peak |δvz|"),
    ("C_dvz_above_ins", "C's peak |δvz| is above the unaided INS's"),
    ("C_dh_above_B", "C's peak |δh| is above B's"),
    ("C_dvz_above_B", "C's peak |δvz| is above B's"),
    ("D_dh_below_A", "D's peak |δh| is below A's"),
    ("D_dvz_below_A", "D's peak |δvz| is below A's"),
)
# Probabilities that exist only when the campaign flies both designs they name.
PROB_NEEDS = {"D_dh_below_A": ("A", "D"), "D_dvz_below_A": ("A", "D")}
# The paired differences (same seed) of stats.json "paired", with their labels.
PAIRED = (("C_minus_B_peak_abs_dh_ft", "C − B peak |δh| (ft)"),
          ("C_minus_B_peak_abs_dvz_fps", "C − B peak |δvz| (ft/s)"),
          ("D_minus_A_peak_abs_dh_ft", "D − A peak |δh| (ft)"),
          ("D_minus_A_peak_abs_dvz_fps", "D − A peak |δvz| (ft/s)"))

# The jamming figures (stats "jam" keys) with their labels; "none" has the first and fourth.
JAM_FIGURES = (
    ("peak_abs_dh_ft", "peak |δh| (ft)"),
    ("min_dh_ft", "min δh (ft)"),
    ("max_dh_ft", "max δh (ft)"),
    ("peak_abs_dvz_fps", "peak |δvz| (ft/s)"),
    ("held_est", "held altimeter state"),
    ("held_err", "held altimeter state error"),
)
NONE_JAM = ("peak_abs_dh_ft", "peak_abs_dvz_fps")
PREJAM_FIGURES = (
    ("rms_east_ft", "rms east (ft)"),
    ("rms_north_ft", "rms north (ft)"),
    ("rms_dh_ft", "rms δh (ft)"),
    ("mean_north_ft", "mean north (ft)"),
)
ONSET_FIGURES = (("alt_ft", "altitude (ft)"), ("e_po_ft", "e_po (ft)"), ("e_hsf", "e_hsf"))
DIST_COLS = ("n", "median", "p90", "p99", "mean", "min", "max")

# Markers around the main results, which `make campaign` prints.
MAIN_BEGIN = "<!-- igi-campaign-main: begin -->"
MAIN_END = "<!-- igi-campaign-main: end -->"


# ---------------------------------------------------------------- formatting

def num(x):
    """A stats value as a float, None for null / missing / non-finite."""
    if x is None or isinstance(x, bool):
        return None
    try:
        v = float(x)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def fmt(x, sig=3):
    """x to `sig` significant digits, fixed-point between 1e-3 and 1e5, else exponent; an
    absent or non-finite value is an em dash.  Deterministic (no locale)."""
    v = num(x)
    if v is None:
        return "—"
    if v == 0.0:
        return "0"
    e = math.floor(math.log10(abs(v)))
    if -3 <= e < 5:
        s = "%.*f" % (max(0, sig - 1 - e), v)
        # rounding may add a digit (9.996 -> 10.00): recompute at the new exponent
        e2 = math.floor(math.log10(abs(float(s)))) if float(s) != 0.0 else e
        if e2 != e:
            s = "%.*f" % (max(0, sig - 1 - e2), v)
        return s
    return "%.*e" % (sig - 1, v)


def fmt_signed(x, sig=3):
    """fmt with an explicit + on positive values (differences)."""
    s = fmt(x, sig)
    v = num(x)
    return "+" + s if v is not None and v > 0.0 else s


def fmt_ci(ci, signed=False):
    """A [lo, hi] interval."""
    if not ci or len(ci) != 2:
        return "—"
    f = fmt_signed if signed else fmt
    return "[%s, %s]" % (f(ci[0]), f(ci[1]))


def fmt_time(t):
    """A time in seconds, as short as it is exact to 0.1 ms."""
    v = num(t)
    return "—" if v is None else ("%.4f" % v).rstrip("0").rstrip(".")


def fmt_pct(p):
    v = num(p)
    return "—" if v is None else "%.0f %%" % (100.0 * v)


def table(header, rows):
    """A Markdown table."""
    def cell(c):
        return str(c).replace("|", "\\|")

    out = ["| " + " | ".join(cell(h) for h in header) + " |",
           "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(cell(c) for c in r) + " |" for r in rows]
    return out


def label_value(v):
    """A set's value as text (YAML scalars come back as str, int or float)."""
    if isinstance(v, float):
        return "%.6g" % v
    return str(v)


# ---------------------------------------------------------------- stats access

def canonical(obj):
    """The stats as stats.json holds them: numpy arrays and scalars as lists and numbers,
    every float rounded to 9 significant digits ("%.9g") and non-finite ones as None,
    mappings with sorted keys.  The orchestrator hands write_outputs its stats in memory;
    reading them through this gives the same summary.md as reading stats.json back."""
    if isinstance(obj, dict):
        return {str(k): canonical(obj[k]) for k in sorted(obj, key=str)}
    if isinstance(obj, (list, tuple)):
        return [canonical(v) for v in obj]
    if hasattr(obj, "tolist") and not isinstance(obj, (str, bytes)):
        return canonical(obj.tolist())  # numpy array or scalar
    if isinstance(obj, bool) or obj is None or isinstance(obj, str):
        return obj
    if isinstance(obj, int):
        return obj
    if isinstance(obj, float):
        return float("%.9g" % obj) if math.isfinite(obj) else None
    return obj


def get(d, *path):
    """d[path[0]][path[1]]..., None where a level is missing or null."""
    for k in path:
        if d is None:
            return None
        if isinstance(d, dict):
            d = d.get(k)
        elif isinstance(d, list) and isinstance(k, int) and 0 <= k < len(d):
            d = d[k]
        else:
            return None
    return d


def definition(stats):
    return stats.get("definition") or {}


def def_designs(stats):
    ds = definition(stats).get("designs") or list(DESIGNS[:3])
    return [d for d in DESIGNS if d in ds]


def design_label(d):
    """A design's name in tables and legends: D is marked as igi's, not the report's."""
    return D_LABEL if d == "D" else d


def point_lins(stats, point):
    """The linearizations of a point, in the definition's order (then any others)."""
    lins = list(definition(stats).get("linearizations") or LINS)
    present = point.get("lin") or {}
    order = [lin for lin in lins if lin in present]
    order += sorted(lin for lin in present if lin not in order)
    return order


def grid_keys(stats):
    """The grid's keys, first key slowest: the definition's "grid_keys" (stats.json sorts
    the keys of every mapping), else the mapping's own order."""
    d = definition(stats)
    grid = d.get("grid") or {}
    keys = [k for k in (d.get("grid_keys") or []) if k in grid]
    return keys + [k for k in grid if k not in keys]


def set_items(stats):
    """The fixed overrides (KEY, VALUE) in the definition's order ("set_keys")."""
    d = definition(stats)
    sets = d.get("set") or {}
    keys = [k for k in (d.get("set_keys") or []) if k in sets]
    return [(k, sets[k]) for k in keys + [k for k in sets if k not in keys]]


def point_sets(point):
    """A point's grid values {KEY: VALUE}: "sets" in docs/campaign.md's schema ("grid" is
    read as well, the same mapping under the name the orchestrator first gave it)."""
    s = point.get("sets")
    if s is None:
        s = point.get("grid")
    return s or {}


def point_label(stats, point):
    """'KEY=V, KEY=V' of the point's grid values (all its sets when there is no grid)."""
    sets = point_sets(point)
    keys = grid_keys(stats) or sorted(sets)
    parts = ["%s=%s" % (k, label_value(sets[k])) for k in keys if k in sets]
    return ", ".join(parts) if parts else "no overrides"


def window_cycles(point, window):
    """Indices of the cycles of a window ("pre_jam", "jam", "post_jam") of a stats.json
    point, on its own cycle axis, by the rule the statistics use
    (igi.campaign.stats.point_window_masks)."""
    if not point.get("t_s"):
        return []
    mask, _ = campaign_stats.point_window_masks(point)[window]
    return [int(k) for k in mask.nonzero()[0]]


def jam_start_cycle(point):
    """The last cycle before the point's first jammed one (the state jamming starts from),
    or None."""
    jammed = point.get("jammed") or []
    for k, j in enumerate(jammed):
        if j:
            return k - 1 if k > 0 else None
    return None


def state_index(design_stats, name):
    states = design_stats.get("states") or []
    return states.index(name) if name in states else None


def ft_per_rad(point, axis, k):
    """Feet per radian of dlon (axis "e") or dlat ("n") at cycle k of a stats.json point:
    its "ft_per_rad_e" / "ft_per_rad_n" (the true path's), None when the stats do not carry
    them (then no value in feet is shown)."""
    return num(get(point, "ft_per_rad_" + axis, k))


def window_rms(design_stats, key, idx, cycles, scale=None):
    """sqrt(mean over the cycles of (scale(k) per_cycle[key][k][idx])^2): the ensemble RMS
    over a window (rms_err, rms_sigma), None without cycles or values."""
    rows = get(design_stats, "per_cycle", key) or []
    vals = [num(get(rows, k, idx)) for k in cycles]
    if scale is not None:
        factors = [scale(k) for k in cycles]
        vals = [None if v is None or f is None else v * f
                for v, f in zip(vals, factors, strict=True)]
    vals = [v for v in vals if v is not None]
    if not vals:
        return None
    return math.sqrt(sum(v * v for v in vals) / len(vals))


def window_mean(design_stats, key, idx, cycles):
    rows = get(design_stats, "per_cycle", key) or []
    vals = [num(get(rows, k, idx)) for k in cycles]
    vals = [v for v in vals if v is not None]
    return sum(vals) / len(vals) if vals else None


# ---------------------------------------------------------------- sections

def section_definition(stats, campaign_dir):
    d = definition(stats)
    seeds = d.get("seeds") or {}
    first, count = seeds.get("first"), seeds.get("count")
    points = stats.get("points") or []
    req = sum(int(get(p, "runs", "requested") or 0) for p in points)
    ok = sum(int(get(p, "runs", "ok") or 0) for p in points)
    failed = sum(int(get(p, "runs", "failed") or 0) for p in points)
    sets = set_items(stats)
    grid = d.get("grid") or {}
    if first is not None and count is not None:
        seed_text = "%d .. %d (%d)" % (int(first), int(first) + int(count) - 1, int(count))
    else:
        seed_text = "—"
    rows = [
        ("scenario", "`%s`" % d.get("scenario", "—")),
        ("designs", ", ".join(def_designs(stats))),
        ("linearizations", ", ".join(d.get("linearizations") or [])),
        ("seeds", seed_text),
        ("runs per block", str(d.get("block_size", "—"))),
        ("fixed overrides", ", ".join("`%s=%s`" % (k, label_value(v)) for k, v in sets)
         or "none"),
        ("grid", "; ".join("`%s`: %s" % (k, ", ".join(label_value(v) for v in grid[k]))
                           for k in grid_keys(stats)) + " (%d points)" % len(points)
         if grid else "none"),
        ("software version", str(stats.get("software_version", "—"))),
        ("runs (all points, linearizations)", "%d requested, %d ok, %d failed"
         % (req, ok, failed)),
    ]
    out = ["## Definition", ""]
    out += table(["", ""], rows)
    out += ["", "The same campaign from the command line, DIR being this directory (resume "
            "with `python3 tools/campaign.py resume DIR`):", "",
            "    " + command_line(stats, campaign_dir), ""]
    return out


def command_line(stats, campaign_dir=None):
    """The tools/campaign.py command equivalent to the definition, the directory written
    DIR: the summary depends on the stats alone, not on how the directory was named."""
    d = definition(stats)
    seeds = d.get("seeds") or {}
    args = ["python3", "tools/campaign.py", "run"]
    if d.get("scenario"):
        args += ["--scenario", str(d["scenario"])]
    if d.get("designs"):
        args += ["--designs", ",".join(d["designs"])]
    if d.get("linearizations"):
        args += ["--linearizations", ",".join(d["linearizations"])]
    if seeds.get("first") is not None and seeds.get("count") is not None:
        args += ["--seeds", "%d:%d" % (int(seeds["first"]), int(seeds["count"]))]
    for k, v in set_items(stats):
        args += ["--set", "%s=%s" % (k, label_value(v))]
    for k in grid_keys(stats):
        args += ["--grid", "%s=%s" % (k, ",".join(label_value(v) for v in d["grid"][k]))]
    if d.get("block_size") is not None:
        args += ["--block-size", str(d["block_size"])]
    if d.get("keep_runs"):
        args += ["--keep-runs"]
    return " ".join(shlex.quote(a) for a in args) + " --out DIR"


def verdict_cell(w, key="anees"):
    """'4.62 overconfident (3 % in band)' from a window's entry."""
    if not w or num(w.get(key)) is None:
        return "—"
    s = fmt(w.get(key))
    if w.get("verdict"):
        s += " " + str(w["verdict"])
    if num(w.get("frac_cycles_in_band")) is not None:
        s += " (%s in band)" % fmt_pct(w["frac_cycles_in_band"])
    return s


def consistency_rows(stats, point):
    rows = []
    for g in GROUPS:
        for lin in point_lins(stats, point):
            for d in DESIGNS:
                ds = get(point, "lin", lin, "designs", d)
                grp = get(ds, "groups", g)
                if not grp:
                    continue
                rows.append([g + " (%s)" % grp.get("dim", "—"), design_label(d), lin,
                             str(ds.get("n_runs", "—")), fmt_ci(grp.get("band95"))]
                            + [verdict_cell(get(grp, "windows", w)) for w in WINDOWS])
    return rows


def consistency_conclusions(stats, point):
    """Per linearization and window: which groups are consistent, overconfident and
    underconfident in every design present, from the verdicts."""
    out = []
    for lin in point_lins(stats, point):
        for w in WINDOWS:
            by_verdict = {}
            for g in GROUPS:
                verdicts = {}
                for d in DESIGNS:
                    v = get(point, "lin", lin, "designs", d, "groups", g, "windows", w)
                    if v and v.get("verdict") and num(v.get("anees")) is not None:
                        verdicts[d] = (v["verdict"], v["anees"])
                if not verdicts:
                    continue
                kinds = sorted({v[0] for v in verdicts.values()})
                if len(kinds) == 1:
                    text = "%s (%s)" % (g, ", ".join("%s %s" % (d, fmt(verdicts[d][1]))
                                                     for d in verdicts))
                    by_verdict.setdefault(kinds[0], []).append(text)
                else:
                    for d in verdicts:
                        by_verdict.setdefault(verdicts[d][0], []).append(
                            "%s in %s (%s)" % (g, d, fmt(verdicts[d][1])))
            if by_verdict:
                parts = ["%s: %s" % (k, "; ".join(by_verdict[k])) for k in sorted(by_verdict)]
                out.append("- %s, %s — %s." % (lin, WINDOW_TITLE[w], " — ".join(parts)))
    return out


def prob_cell(pr):
    if not pr or num(pr.get("p")) is None:
        return ["—", "—", "—"]
    return [fmt(pr["p"]), fmt_ci(pr.get("ci95")),
            "%s / %s" % (pr.get("k", "—"), pr.get("n", "—"))]


def probabilities_of(stats):
    """PROBABILITIES without those whose designs the campaign does not fly."""
    have = set(def_designs(stats))
    return [(k, t) for k, t in PROBABILITIES if set(PROB_NEEDS.get(k, ())) <= have]


def probability_rows(stats, point):
    rows = []
    for key, text in probabilities_of(stats):
        for lin in point_lins(stats, point):
            pr = get(point, "lin", lin, "probabilities", key)
            rows.append([text, lin] + prob_cell(pr))
    return rows


def probability_sentence(pr, text):
    """'<text> in 41 % of the runs (95 % CI 37-46 %): a minority' from the interval."""
    p, ci = num(get(pr, "p")), get(pr, "ci95")
    if p is None:
        return None
    s = "%s in %s of the runs" % (text, fmt_pct(p))
    if ci and num(ci[0]) is not None and num(ci[1]) is not None:
        s += " (95 %% CI %s to %s)" % (fmt_pct(ci[0]), fmt_pct(ci[1]))
        if ci[0] > 0.5:
            s += ": in most runs"
        elif ci[1] < 0.5:
            s += ": in a minority of the runs"
        else:
            s += ": not decided either way at this number of runs"
    return s


def probability_conclusions(stats, point):
    out = []
    for lin in point_lins(stats, point):
        for key, text in probabilities_of(stats):
            s = probability_sentence(get(point, "lin", lin, "probabilities", key), text)
            if s:
                out.append("- %s: %s." % (lin, s))
    return out


def nis_rows(stats, point):
    rows = []
    for lin in point_lins(stats, point):
        for d in DESIGNS:
            nis = get(point, "lin", lin, "designs", d, "nis")
            if not nis:
                continue
            row = [design_label(d), lin]
            for m in ("pr", "prr"):
                for w in ("pre_jam", "post_jam"):
                    row.append(verdict_cell(get(nis, m, "windows", w), key="nis"))
            if has_baro(stats, point):
                for w in ("pre_jam", "jam", "post_jam"):
                    row.append(verdict_cell(get(nis, "baro", "windows", w), key="nis"))
            rows.append(row)
    return rows


def has_baro(stats, point):
    """Whether a design of the point has the baro measurement's NIS (D's)."""
    return any(get(point, "lin", lin, "designs", d, "nis", "baro")
               for lin in point_lins(stats, point) for d in DESIGNS)


def dist_cells(dist):
    return [fmt(get(dist, c)) if c != "n" else str(get(dist, "n") if get(dist, "n")
                                                    is not None else "—")
            for c in DIST_COLS]


def jam_rows(stats, point, lin):
    rows = []
    ds = [d for d in DESIGNS if get(point, "lin", lin, "designs", d)]
    for key, label in JAM_FIGURES:
        for d in ds:
            dist = get(point, "lin", lin, "designs", d, "jam", key)
            if dist is None:
                continue
            lab = label
            if key in ("held_est", "held_err"):
                lab = "%s: %s%s" % (label, HELD_STATE[d], "" if key == "held_est" else "")
            rows.append([lab, design_label(d)] + dist_cells(dist))
        if key in NONE_JAM:
            dist = get(point, "lin", lin, "none", "jam", key)
            if dist is not None:
                rows.append([label, "none (INS)"] + dist_cells(dist))
    return rows


def jam_conclusions(stats, point, lin):
    out = []
    for key, label in (("peak_abs_dh_ft", "peak |δh|"), ("peak_abs_dvz_fps", "peak |δvz|")):
        meds = []
        for d in DESIGNS:
            m = num(get(point, "lin", lin, "designs", d, "jam", key, "median"))
            if m is not None:
                meds.append((m, d))
        ins = num(get(point, "lin", lin, "none", "jam", key, "median"))
        if not meds:
            continue
        order = " < ".join("%s %s" % (d, fmt(m)) for m, d in sorted(meds))
        s = "- %s: median %s in jamming, smallest to largest: %s" % (lin, label, order)
        if ins is not None:
            above = [d for m, d in sorted(meds) if m > ins]
            s += "; unaided INS %s" % fmt(ins)
            s += (" (%s above it)" % ", ".join(above)) if above else " (every design below it)"
        out.append(s + ".")
    return out


def simple_dist_rows(stats, point, lin, sub, figures, designs=True):
    rows = []
    for key, label in figures:
        if designs:
            for d in DESIGNS:
                dist = get(point, "lin", lin, "designs", d, sub, key)
                if dist is not None:
                    rows.append([label, design_label(d)] + dist_cells(dist))
        else:
            dist = get(point, "lin", lin, sub, key)
            if dist is not None:
                rows.append([label] + dist_cells(dist))
    return rows


def section_point(stats, point, level):
    """The per-point sections: consistency and probabilities (the main results, once per
    point), NIS, jamming, before jamming, onset."""
    h = "#" * level
    out = []
    ok = int(get(point, "runs", "ok") or 0)
    if ok == 0 or not point.get("lin"):
        out += ["No run of this point succeeded: no statistics (see Failures).", ""]
        return out, []
    main = []
    main += [h + " Consistency: ANEES per state group", ""]
    main += table(["group (dim)", "design", "linearization", "runs N", "95 % band",
                   "before jamming", "in jamming", "after jamming"],
                  consistency_rows(stats, point))
    main += ["", "(ANEES: the window's mean of the per-cycle average NEES of the group; a "
             "consistent filter's is near the group's dimension, inside the band; above it "
             "the filter is overconfident, its 1-sigma too small. The verdict compares the "
             "window's mean with the per-cycle band, which is lenient: a mean over many "
             "cycles scatters less than one cycle. In band: the fraction of the window's "
             "cycles inside the band, 95 % expected for a consistent filter)", ""]
    main += consistency_conclusions(stats, point) + [""]
    main += [h + " Probabilities over the runs (Clopper-Pearson 95 %)", ""]
    main += table(["event", "linearization", "P", "95 % CI", "runs k / n"],
                  probability_rows(stats, point))
    main += [""] + probability_conclusions(stats, point) + [""]

    baro = has_baro(stats, point)
    out += [h + " Innovations: NIS of pseudo-range and range-rate%s"
            % (" and baro" if baro else ""), ""]
    nrows = nis_rows(stats, point)
    if nrows:
        out += table(["design", "linearization", "pr before jamming", "pr after jamming",
                      "prr before jamming", "prr after jamming"]
                     + (["baro before jamming", "baro in jamming", "baro after jamming"]
                        if baro else []), nrows)
        out += ["", "(no GPS measurement is processed in jamming%s; a consistent filter's "
                "mean NIS per measurement is 1; only accepted measurements count, so with "
                "the innovation gate on the NIS is biased low)"
                % ("; the baro measurement, D's, is: the altimeter is not jammed"
                   if baro else ""), ""]
    else:
        out += ["No NIS in the stats.", ""]
    for lin in point_lins(stats, point):
        out += [h + " Jamming figures, %s (distribution over the runs)" % lin, ""]
        out += table(["figure", "design"] + list(DIST_COLS), jam_rows(stats, point, lin))
        out += [""] + jam_conclusions(stats, point, lin) + [""]
        pre = simple_dist_rows(stats, point, lin, "prejam", PREJAM_FIGURES)
        if pre:
            out += [h + " Before jamming, %s (per-run figures)" % lin, ""]
            out += table(["figure", "design"] + list(DIST_COLS), pre) + [""]
        ons = simple_dist_rows(stats, point, lin, "onset", ONSET_FIGURES, designs=False)
        if ons:
            out += [h + " Truth at the jamming onset, %s" % lin, ""]
            out += table(["truth"] + list(DIST_COLS), ons) + [""]
        paired = get(point, "lin", lin, "paired")
        if paired:
            prow = []
            for key, lab in PAIRED:
                p = paired.get(key)
                if p:
                    prow.append([lab, str(p.get("n", "—")), fmt_signed(p.get("mean")),
                                 fmt_ci(p.get("ci95"), signed=True),
                                 fmt_signed(p.get("median"))])
            if prow:
                out += [h + " Paired differences, %s (same seed, t interval)" % lin, ""]
                out += table(["difference", "n", "mean", "95 % CI", "median"], prow) + [""]
            out += d_goal_lines(paired)
    return out, main


def d_goal_lines(paired):
    """The design-D jamming goal (median and 90th percentile of the peaks at most 0.8 x
    A's, docs/design_d.md): the ratios of stats.json paired.D_over_A_* and whether each
    meets it; nothing when the campaign has no D and A."""
    rows = []
    for key, lab in (("D_over_A_peak_abs_dh_ft", "peak |δh|"),
                     ("D_over_A_peak_abs_dvz_fps", "peak |δvz|")):
        r = paired.get(key)
        if not r:
            continue
        for q, qlab in (("median", "median"), ("p90", "90th percentile")):
            v = num(r.get(q))
            rows.append(["%s, %s" % (lab, qlab), fmt(v),
                         "—" if v is None else ("yes" if v <= 0.8 else "no")])
    if not rows:
        return []
    return (["D against A in jamming: ratio of D's figure to A's (goal: at most 0.8)", ""]
            + table(["figure", "D / A", "at most 0.8"], rows) + [""])


# ---------------------------------------------------------------- sweep

def numeric(v):
    """A grid value as a number for ordering, None if it is not one."""
    if isinstance(v, bool):
        return None
    if isinstance(v, (int, float)):
        return float(v)
    try:
        return float(str(v))
    except ValueError:
        return None


def sweep_rows(stats, lin):
    keys = grid_keys(stats)
    rows = []
    for p in stats.get("points") or []:
        sets = point_sets(p)
        pd = get(p, "lin", lin)
        row = [str(p.get("index"))] + [label_value(sets.get(k, "—")) for k in keys]
        row.append(str(get(p, "runs", "ok") or 0))
        for key in ("C_minus_B_peak_abs_dh_ft", "C_minus_B_peak_abs_dvz_fps"):
            pr = get(pd, "paired", key)
            row.append("%s %s" % (fmt_signed(get(pr, "mean")), fmt_ci(get(pr, "ci95"),
                                                                        signed=True)))
        row.append(fmt(get(pd, "designs", "C", "jam", "peak_abs_dh_ft", "mean")))
        for key in ("C_dh_above_B", "C_dvz_above_B"):
            pr = get(pd, "probabilities", key)
            row.append("%s %s" % (fmt(get(pr, "p")), fmt_ci(get(pr, "ci95"))))
        rows.append(row)
    return rows


def trend(stats, lin, key, value_of):
    """How value_of(point's stats for lin) -> (y, lo, hi) changes along grid key `key`:
    a list of (grid value, mean y over the points with that value) in increasing value,
    and for each combination of the other keys the first and last (y, lo, hi) along
    `key`.  Points without a value are left out."""
    keys = grid_keys(stats)
    others = [k for k in keys if k != key]
    by_value, by_other, label = {}, {}, {}
    for p in stats.get("points") or []:
        sets = point_sets(p)
        v = numeric(sets.get(key))
        y = value_of(get(p, "lin", lin))
        if v is None or y is None or y[0] is None:
            continue
        label[v] = label_value(sets.get(key))
        by_value.setdefault(v, []).append(y[0])
        o = tuple(label_value(sets.get(k)) for k in others)
        by_other.setdefault(o, []).append((v, y))
    means = [(label[v], sum(ys) / len(ys)) for v, ys in sorted(by_value.items())]
    ends = []
    for o in sorted(by_other):
        seq = sorted(by_other[o], key=lambda e: e[0])
        if len(seq) >= 2:
            ends.append((seq[0][1], seq[-1][1]))
    return means, ends


def trend_sentence(stats, lin, key, what, value_of, unit):
    """One computed sentence: the direction of the change along a grid key, in how many
    rows of the other keys it holds, and (with intervals) in how many the intervals at
    the two ends are apart."""
    means, ends = trend(stats, lin, key, value_of)
    if len(means) < 2:
        return None
    (v0, y0), (v1, y1) = means[0], means[-1]
    direction = "falls" if y1 < y0 else ("rises" if y1 > y0 else "does not change")
    s = ("%s: as `%s` goes from %s to %s, %s %s from %s to %s %s (mean over the other "
         "grid values)" % (lin, key, v0, v1, what, direction, fmt(y0), fmt(y1), unit))
    if ends:
        n_fall = sum(1 for a, b in ends if b[0] < a[0])
        n_rise = sum(1 for a, b in ends if b[0] > a[0])
        s += "; from the first to the last value it falls in %d and rises in %d of %d %s" % (
            n_fall, n_rise, len(ends), "rows of the other grid values" if len(grid_keys(
                stats)) > 1 else "comparison")
        with_ci = [(a, b) for a, b in ends
                   if None not in (a[1], a[2], b[1], b[2])]
        if with_ci:
            apart = sum(1 for a, b in with_ci if a[2] < b[1] or b[2] < a[1])
            s += ", the 95 %% intervals at the two ends apart in %d of %d" % (apart,
                                                                           len(with_ci))
    return s + "."


def _paired_value(key):
    def value_of(pd):
        pr = get(pd, "paired", key)
        ci = get(pr, "ci95") or [None, None]
        return (num(get(pr, "mean")), num(get(ci, 0)), num(get(ci, 1)))
    return value_of


def _c_peak_dh(pd):
    return (num(get(pd, "designs", "C", "jam", "peak_abs_dh_ft", "mean")), None, None)


def section_sweep(stats, figure_names):
    keys = grid_keys(stats)
    out = ["## Sweep", ""]
    out += ["Per grid point, the paired difference C − B of the jamming figures (same seed; "
            "mean and its 95 % t interval), C's own mean peak |δh| and the probabilities "
            "that C's figure is above B's (Clopper-Pearson 95 %).", ""]
    has_cb = all(d in def_designs(stats) for d in ("B", "C"))
    for lin in list(definition(stats).get("linearizations") or LINS):
        out += ["### %s" % lin, ""]
        out += table(["point"] + ["`%s`" % k for k in keys]
                     + ["runs ok", "C − B peak |δh| (ft) [95 % CI]",
                        "C − B peak |δvz| (ft/s) [95 % CI]", "C mean peak |δh| (ft)",
                        "P(C |δh| > B) [CI]", "P(C |δvz| > B) [CI]"],
                     sweep_rows(stats, lin))
        out += [""]
        if not has_cb:
            out += ["(the differences need designs B and C in the campaign)", ""]
            continue
        lines = []
        for k in keys:
            for what, fn, unit in (
                    ("C's mean peak |δh|", _c_peak_dh, "ft"),
                    ("the mean C − B peak |δh|", _paired_value("C_minus_B_peak_abs_dh_ft"),
                     "ft"),
                    ("the mean C − B peak |δvz|",
                     _paired_value("C_minus_B_peak_abs_dvz_fps"), "ft/s")):
                s = trend_sentence(stats, lin, k, what, fn, unit)
                if s:
                    lines.append("- " + s)
        out += lines + ([""] if lines else [])
    pics = [os.path.basename(f) for f in figure_names
            if os.path.basename(f).startswith("sweep_")]
    out += ["![%s](figures/%s)" % (f, f) for f in pics]
    return out + ([""] if pics else [])


# ---------------------------------------------------------------- Myers-Butler

def mb_pairs(stats):
    """(other-keys label, random_walk point, random_constant point) for every combination
    of the grid's other keys that has both variants."""
    others = [k for k in grid_keys(stats) if k != MB_KEY]
    by = {}
    for p in stats.get("points") or []:
        sets = point_sets(p)
        variant = str(sets.get(MB_KEY))
        o = tuple("%s=%s" % (k, label_value(sets.get(k))) for k in others)
        by.setdefault(o, {})[variant] = p
    pairs = []
    for o in sorted(by):
        if MB_WALK in by[o] and MB_CONSTANT in by[o]:
            pairs.append((", ".join(o), by[o][MB_WALK], by[o][MB_CONSTANT]))
    return pairs


def mb_figures(stats, point, lin):
    """Design C's figures of the comparison for one variant (None where absent)."""
    c = get(point, "lin", lin, "designs", "C")
    if not c:
        return None
    pre = window_cycles(point, "pre_jam")
    k0 = jam_start_cycle(point)
    i_seff = state_index(c, "e_seff")
    f = {"n": c.get("n_runs")}
    f["sigma_seff_jam"] = (num(get(c, "per_cycle", "rms_sigma", k0, i_seff))
                           if k0 is not None and i_seff is not None else None)
    f["sigma_seff_first"] = (num(get(c, "per_cycle", "rms_sigma", 0, i_seff))
                             if i_seff is not None else None)
    for st in ("dh", "dlat", "dlon", "dtu", "e_seff"):
        i = state_index(c, st)
        scale = None
        if st in ("dlat", "dlon"):
            axis = "n" if st == "dlat" else "e"

            def scale(k, axis=axis):
                return ft_per_rad(point, axis, k)
        f["rms_" + st] = window_rms(c, "rms_err", i, pre, scale) if i is not None else None
        f["sig_" + st] = window_rms(c, "rms_sigma", i, pre, scale) if i is not None else None
    for g in ("position", "clock", "altimeter"):
        f["anees_" + g] = get(c, "groups", g, "windows", "pre_jam")
    f["jam_dh"] = num(get(c, "jam", "peak_abs_dh_ft", "median"))
    f["jam_dvz"] = num(get(c, "jam", "peak_abs_dvz_fps", "median"))
    return f


def mb_cell(x, sigma_key, figures):
    """A value, with the rms 1-sigma beside it when there is one."""
    if sigma_key is None:
        return fmt(x)
    return "%s (1σ %s)" % (fmt(x), fmt(figures.get(sigma_key)))


def ratio_text(a, b):
    if a is None or b is None or b == 0.0:
        return "—"
    return "%s×" % fmt(a / b)


def section_myers_butler(stats):
    out = ["## Myers-Butler: design C with a random-constant scale factor", ""]
    out += ["`%s`: random_walk is the report's design C (Eq. 3-19, with Eq. 3-27's Q); "
            "random_constant gives e_seff no driving noise, as in the Myers and Butler design "
            "the report discusses (Section III). Figures of design C; the rms are ensemble "
            "rms over the before-jamming cycles (√ of the mean over those cycles of the "
            "per-cycle mean square), each variant's on its own point's cycles; dlat and dlon "
            "converted to feet at each cycle with the feet per radian of that point's true "
            "path (stats.json ft_per_rad_n, ft_per_rad_e)." % MB_KEY,
            ""]
    pairs = mb_pairs(stats)
    if not pairs:
        out += ["The grid has no pair of points that differ only in `%s`." % MB_KEY, ""]
        return out
    labels = (("runs", "n", None), ("e_seff 1σ at the first cycle", "sigma_seff_first", None),
              ("e_seff 1σ at the jamming start", "sigma_seff_jam", None),
              ("rms δh before jamming (ft)", "rms_dh", "sig_dh"),
              ("rms north position before jamming (ft)", "rms_dlat", "sig_dlat"),
              ("rms east position before jamming (ft)", "rms_dlon", "sig_dlon"),
              ("rms clock phase dtu before jamming (ft)", "rms_dtu", "sig_dtu"),
              ("rms e_seff error before jamming", "rms_e_seff", "sig_e_seff"),
              ("median peak |δh| in jamming (ft)", "jam_dh", None),
              ("median peak |δvz| in jamming (ft/s)", "jam_dvz", None))
    for other, pw, pc in pairs:
        for lin in point_lins(stats, pw):
            fw, fc = mb_figures(stats, pw, lin), mb_figures(stats, pc, lin)
            if fw is None or fc is None:
                continue
            title = "### %s%s" % (lin, (" (%s)" % other) if other else "")
            rows = []
            for lab, key, sig in labels:
                a, b = fw.get(key), fc.get(key)
                rows.append([lab, str(a) if key == "n" else mb_cell(a, sig, fw),
                             str(b) if key == "n" else mb_cell(b, sig, fc),
                             "—" if key == "n" else ratio_text(b, a)])
            for g in ("position", "clock", "altimeter"):
                rows.append(["ANEES %s before jamming" % g, verdict_cell(fw["anees_" + g]),
                             verdict_cell(fc["anees_" + g]), "—"])
            out += [title, ""]
            out += table(["figure (design C)", MB_WALK, MB_CONSTANT, "constant / walk"],
                         rows)
            out += [""] + mb_conclusions(fw, fc) + [""]
    return out


def mb_conclusions(fw, fc):
    """The report's argument, count by count, from the numbers."""
    def smaller(a, b):
        return a is not None and b is not None and a < b

    def larger(a, b):
        return a is not None and b is not None and a > b

    checks = []
    checks.append(("its e_seff 1σ at the jamming start is smaller (%s against %s)"
                   % (fmt(fc["sigma_seff_jam"]), fmt(fw["sigma_seff_jam"])),
                   smaller(fc["sigma_seff_jam"], fw["sigma_seff_jam"])))
    checks.append(("its rms altitude error before jamming is larger (%s against %s ft)"
                   % (fmt(fc["rms_dh"]), fmt(fw["rms_dh"])),
                   larger(fc["rms_dh"], fw["rms_dh"])))
    llc = [larger(fc["rms_" + s], fw["rms_" + s]) for s in ("dlat", "dlon", "dtu")]
    checks.append(("its rms latitude, longitude and clock errors before jamming are larger "
                   "(%d of 3; north %s, east %s, clock %s)" % (
                       sum(llc), ratio_text(fc["rms_dlat"], fw["rms_dlat"]),
                       ratio_text(fc["rms_dlon"], fw["rms_dlon"]),
                       ratio_text(fc["rms_dtu"], fw["rms_dtu"])), all(llc)))
    an = get(fc, "anees_altimeter", "verdict")
    checks.append(("its altimeter state is %s before jamming (ANEES %s)"
                   % (an or "—", fmt(get(fc, "anees_altimeter", "anees"))),
                   an == "overconfident"))
    n_yes = sum(1 for _, ok in checks if ok)
    out = ["With the random-constant scale factor, against the random walk:"]
    out += ["- %s: %s" % (text, "yes" if ok else "no") for text, ok in checks]
    out += ["", "The report's argument that this design diverges while GPS is available "
            "(σ collapses, the altitude estimate stops following GPS, the residual goes into "
            "latitude, longitude and clock) holds on %d of these 4 counts." % n_yes]
    return out


# ---------------------------------------------------------------- failures, figures

def section_failures(stats):
    rows = []
    for p in stats.get("points") or []:
        failed = int(get(p, "runs", "failed") or 0)
        if failed:
            errs = p.get("errors") or []
            rows.append([str(p.get("index")), point_label(stats, p),
                         "%d of %s" % (failed, get(p, "runs", "requested")),
                         "; ".join("`%s`" % str(e).replace("`", "'")
                                   for e in errs) or "—"])
    if not rows:
        return ["## Failures", "", "Every run succeeded.", ""]
    out = ["## Failures", "", "Runs that failed are recorded with their message and left "
           "out of every statistic; the campaign went on (per-run status in campaign.json).",
           ""]
    out += table(["point", "overrides", "runs failed", "messages (first distinct)"], rows)
    return out + [""]


def section_figures(figure_names):
    out = ["## Figures", ""]
    if not figure_names:
        return out + ["None.", ""]
    out += ["In `figures/` (how to read them: docs/campaign.md). Per state: ensemble rms "
            "error (solid) against the rms 1σ (dashed) of each design, jamming shaded; per "
            "group: the ANEES against its 95 % band; NIS; histograms of the per-run jamming "
            "figures (drawn from the blocks); for a grid, the sweep surface.", ""]
    out += ["- `%s`" % os.path.basename(f) for f in figure_names]
    out += ["- `hist_*.png`: the histograms, when the blocks are in `blocks/`"]
    return out + [""]


# ---------------------------------------------------------------- the document

def render_summary(stats, campaign_dir=None, figure_names=()):
    """summary.md's text: a pure function of the stats and the list of figure names
    (itself a function of the stats, figures.planned); campaign_dir is not written."""
    stats = canonical(stats)
    d = definition(stats)
    name = d.get("name") or "campaign"
    out = ["# Monte Carlo campaign: %s" % name, "",
           "Generated by tools/igi/campaign/report.py from stats.json (format %s, version %s); "
           "do not edit. The statistics and their formulas are in docs/campaign.md."
           % (stats.get("format", "—"), stats.get("version", "—")), ""]
    out += section_definition(stats, campaign_dir)
    points = stats.get("points") or []
    w = stats.get("windows") or {}
    out += ["Windows (s): " + ", ".join(
        "%s %s" % (WINDOW_TITLE[k], "[%s, %s]" % (fmt_time(w[k][0]), fmt_time(w[k][1]))
                   if w.get(k) and len(w[k]) == 2 else "none") for k in WINDOWS), ""]
    many = len(points) > 1
    body, mains = [], []
    for p in points:
        level = 3 if not many else 4
        sec, main = section_point(stats, p, level)
        if many:
            head = "### Point %s: %s (%s of %s runs ok)" % (
                p.get("index"), point_label(stats, p), get(p, "runs", "ok"),
                get(p, "runs", "requested"))
            body += [head, ""] + sec
            if main:
                mains += [head, ""] + main
        else:
            body += sec
            mains += main
    out += ["## Main results", "", MAIN_BEGIN, ""] + mains + [MAIN_END, ""]
    out += ["## Details", ""] + body
    if grid_keys(stats):
        out += section_sweep(stats, figure_names)
    if MB_KEY in grid_keys(stats):
        out += section_myers_butler(stats)
    out += section_failures(stats)
    out += section_figures(figure_names)
    while out and out[-1] == "":
        out.pop()
    return "\n".join(out) + "\n"


def main_table(summary_text):
    """The lines between the main-results markers (what `make campaign` prints)."""
    lines = summary_text.splitlines()
    try:
        i, j = lines.index(MAIN_BEGIN), lines.index(MAIN_END)
    except ValueError:
        return ""
    return "\n".join(lines[i + 1:j]).strip() + "\n"


def write_text_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as fh:
        fh.write(text)
    os.replace(tmp, path)


def write_outputs(campaign_dir, stats, *, draw=True):
    """Write DIR/summary.md and DIR/figures/*.png for the campaign's stats (it never
    changes stats.json or the blocks: they stay the campaign's record).  The figures need matplotlib
    (draw=False leaves them as they are, for a summary alone).  summary.md lists the
    figures that follow from the stats alone (figures.planned), so that it stays a
    function of the stats; the histograms, drawn from the blocks' per-run rows when the
    blocks are there, are named by pattern.  summary.md is written to a temporary file
    and renamed: a reader sees the old or the new one, never a part."""
    from igi.campaign import figures

    stats = canonical(stats)
    fig_dir = os.path.join(campaign_dir, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    if draw:
        figures.write_figures(campaign_dir, stats, fig_dir)
    write_text_atomic(os.path.join(campaign_dir, "summary.md"),
                      render_summary(stats, campaign_dir, figures.planned(stats)))
