"""The error budget from a covariance file (docs/covariance.md, "The budget").

For every design and the navigation outputs (east and north position in feet with the
cycle's feet per radian, the horizontal position, altitude, the three velocities, the
three attitude errors in arc seconds) and every filter state:

* true RMS error sqrt(mean^2 + var) beside the filter's own 1-sigma sqrt(P_ii);
* the variance split by source (var_src) and by group (the sum over the group's sources);
* the top contributors (share of the variance, and the contribution's RMS in the output's
  units) to the peak jamming |dh| and |dvz| (at the cycle of peak true RMS inside each
  jamming window) and to the pre-jamming horizontal error and tilt (the level attitude
  errors eps_e, eps_n root-sum-squared; mean square over the pre-jamming window);
* the predicted NEES per state group, per cycle and per window.

analyze(cov) returns all of it as plain Python (lists, floats); dumps() writes it as
budget.json: "%.9g" numbers, null for NaN, sorted keys, the same bytes for the same file.
"""

import math

import numpy as np

from igi.campaign.stats import window_masks

from .covfile import KINDS, NONE_STATES, SOURCE_GROUPS

BUDGET_FORMAT = "igi-covariance-budget"
BUDGET_VERSION = 2
TOP_N = 5
ARCSEC_PER_RAD = 180.0 / math.pi * 3600.0
DEG_HR_PER_RAD_S = ARCSEC_PER_RAD
UG_PER_FPS2 = 1.0e6 / 32.174
# Navigation outputs: name -> (label, unit, [(state, factor)]); factor "e"/"n": the cycle's
# feet per radian east / north.  A two-state output (horizontal) is the root-sum-square of
# its states' errors: its mean square and every contribution are the sums of theirs.
OUTPUTS = (
    ("east", "east position", "ft", (("dlon", "e"),)),
    ("north", "north position", "ft", (("dlat", "n"),)),
    ("horizontal", "horizontal position", "ft", (("dlon", "e"), ("dlat", "n"))),
    ("dh", "altitude", "ft", (("dh", 1.0),)),
    ("dve", "east velocity", "ft/s", (("dve", 1.0),)),
    ("dvn", "north velocity", "ft/s", (("dvn", 1.0),)),
    ("dvz", "vertical velocity", "ft/s", (("dvz", 1.0),)),
    ("eps_e", "east attitude", "arc sec", (("eps_e", ARCSEC_PER_RAD),)),
    ("eps_n", "north attitude", "arc sec", (("eps_n", ARCSEC_PER_RAD),)),
    ("eps_z", "azimuth", "arc sec", (("eps_z", ARCSEC_PER_RAD),)),
    ("tilt", "tilt (level attitude)", "arc sec", (("eps_e", ARCSEC_PER_RAD),
                                                  ("eps_n", ARCSEC_PER_RAD))),
)
OUTPUT_NAMES = tuple(o[0] for o in OUTPUTS)
# Report units of the filter states (the outputs' for the navigation states).
STATE_UNITS = {"dlon": ("ft", "e"), "dlat": ("ft", "n"), "dh": ("ft", 1.0),
               "dve": ("ft/s", 1.0), "dvn": ("ft/s", 1.0), "dvz": ("ft/s", 1.0),
               "eps_e": ("arc sec", ARCSEC_PER_RAD), "eps_n": ("arc sec", ARCSEC_PER_RAD),
               "eps_z": ("arc sec", ARCSEC_PER_RAD), "dtu": ("ft", 1.0),
               "dtru": ("ft/s", 1.0), "dxf": ("deg/hr", DEG_HR_PER_RAD_S),
               "dyf": ("deg/hr", DEG_HR_PER_RAD_S), "dzf": ("deg/hr", DEG_HR_PER_RAD_S),
               "daz": ("micro-g", UG_PER_FPS2), "e_po": ("ft", 1.0), "e_hsf": ("-", 1.0),
               "e_bh": ("ft", 1.0), "e_seff": ("-", 1.0), "c_sp": ("ft/(ft/s)^2", 1.0),
               "ab_x": ("micro-g", UG_PER_FPS2), "ab_y": ("micro-g", UG_PER_FPS2)}


def _factor(cov, f):
    """The per-cycle factor [K] of f (a number, "e" or "n")."""
    k = cov.header["n_cycles"]
    if f == "e":
        return np.asarray(cov["cycle_ft_per_rad_e"], dtype=float)
    if f == "n":
        return np.asarray(cov["cycle_ft_per_rad_n"], dtype=float)
    return np.full(k, float(f))


def source_groups(cov):
    """[(group, [source indices])] of the groups that have sources, in SOURCE_GROUPS order."""
    out = []
    for g in SOURCE_GROUPS:
        idx = [i for i, s in enumerate(cov.sources) if s["group"] == g]
        if idx:
            out.append((g, idx))
    return out


def series(cov, prefix, states, parts):
    """One output of design prefix (or "none"): {"mean" [K] (None for a two-state output),
    "mean_sq" [K], "var_src" [K][S], "var" [K], "rms" [K], "filter_var" [K] (None for the
    INS)} in the output's units."""
    mean_sq = 0.0
    var_src = 0.0
    fvar = 0.0
    mean = None
    for state, f in parts:
        i = states.index(state)
        c = _factor(cov, f)
        m = cov[prefix + ".mean_err"][:, i] * c
        mean = m if len(parts) == 1 else None
        mean_sq = mean_sq + m * m
        var_src = var_src + cov[prefix + ".var_src"][:, :, i] * (c * c)[:, None]
        if prefix != "none":
            fvar = fvar + cov[prefix + ".filter_var"][:, i] * c * c
    var = np.sum(var_src, axis=1)
    return {"mean": mean, "mean_sq": mean_sq, "var_src": var_src, "var": var,
            "rms": np.sqrt(mean_sq + var), "filter_var": None if prefix == "none" else fvar}


def group_split(cov, var_src):
    """{group: [K] variance} of a [K][S] contribution array."""
    return {g: np.sum(var_src[:, idx], axis=1) for g, idx in source_groups(cov)}


def top_table(cov, var_src_row, mean_sq, n=TOP_N):
    """The contributors to one variance (var_src_row [S] at a cycle or window): the n
    largest sources [{"source", "group", "variance", "share", "rms"}] (share of the
    variance; ties in source order), every group's the same way, and the totals."""
    v = np.asarray(var_src_row, dtype=float)
    total = float(np.sum(v))

    def entry(name, group, x):
        return {"source": name, "group": group, "variance": float(x),
                "share": float(x / total) if total > 0 else None, "rms": math.sqrt(max(x, 0.0))}

    order = sorted(range(len(v)), key=lambda i: (-v[i], i))
    top = [entry(cov.sources[i]["name"], cov.sources[i]["group"], v[i]) for i in order[:n]]
    groups = [entry(None, g, float(np.sum(v[idx]))) for g, idx in source_groups(cov)]
    groups.sort(key=lambda e: -e["variance"])
    for e in groups:
        del e["source"]
    return {"top": top, "groups": groups, "variance": total, "mean_sq": float(mean_sq),
            "rms": math.sqrt(max(total + mean_sq, 0.0))}


def jam_windows(cov):
    """[(index, [start, end], bool mask [K])] of the jamming windows (the jammed cycles in
    [start, end])."""
    t = np.asarray(cov["cycle_t_s"], dtype=float)
    jammed = np.asarray(cov["cycle_jammed"]) != 0.0
    return [(j, [float(a), float(b)], jammed & (t >= a) & (t <= b))
            for j, (a, b) in enumerate(cov.header["windows"]["jam"])]


def peak_table(cov, out, mask):
    """The table of an output at the cycle of peak true RMS inside mask, or None."""
    if not np.any(mask):
        return None
    idx = np.flatnonzero(mask)
    k = int(idx[np.argmax(out["rms"][idx])])
    tab = top_table(cov, out["var_src"][k], out["mean_sq"][k])
    tab.update({"cycle": k, "t_s": float(cov["cycle_t_s"][k]),
                "mean": None if out["mean"] is None else float(out["mean"][k]),
                "filter_sigma": (None if out["filter_var"] is None
                                 else math.sqrt(float(out["filter_var"][k])))})
    return tab


def window_table(cov, out, mask, span):
    """The table of an output's mean square over the cycles of mask, or None."""
    if not np.any(mask):
        return None
    tab = top_table(cov, np.mean(out["var_src"][mask], axis=0),
                    float(np.mean(out["mean_sq"][mask])))
    tab.update({"window_s": span, "n_cycles": int(np.count_nonzero(mask)),
                "filter_sigma": (None if out["filter_var"] is None
                                 else math.sqrt(float(np.mean(out["filter_var"][mask]))))})
    return tab


def _windows(cov):
    t = np.asarray(cov["cycle_t_s"], dtype=float)
    return window_masks(t, cov["cycle_jammed"], cov.header["windows"])


def design_budget(cov, d):
    """The budget entry of design d (see the module docstring)."""
    states = cov.states(d)
    wins = _windows(cov)
    outputs = {}
    for name, label, unit, parts in OUTPUTS:
        if not all(s in states for s, _ in parts):
            continue
        o = series(cov, d, states, parts)
        outputs[name] = {
            "label": label, "unit": unit, "rms": o["rms"],
            "mean": o["mean"], "filter_sigma": np.sqrt(o["filter_var"]),
            "var_total": o["var"], "mean_sq": o["mean_sq"],
            "var_group": group_split(cov, o["var_src"]),
            "var_source": {s["name"]: o["var_src"][:, i] for i, s in enumerate(cov.sources)},
            "_series": o}
    st = {}
    for i, s in enumerate(states):
        unit, f = STATE_UNITS.get(s, ("api", 1.0))
        c = _factor(cov, f)
        m = cov[d + ".mean_err"][:, i] * c
        v = cov[d + ".var_src"][:, :, i] * (c * c)[:, None]
        st[s] = {"unit": unit, "mean": m, "rms": np.sqrt(m * m + np.sum(v, axis=1)),
                 "filter_sigma": np.sqrt(cov[d + ".filter_var"][:, i]) * c,
                 "var_group": group_split(cov, v)}
    tables = {"jam": [], "pre_jam_horizontal": None, "pre_jam_tilt": None}
    for j, span, mask in jam_windows(cov):
        entry = {"window": j, "window_s": span}
        for name in ("dh", "dvz"):
            entry[name] = peak_table(cov, outputs[name]["_series"], mask)
        tables["jam"].append(entry)
    for name in ("horizontal", "tilt"):
        if name in outputs:
            mask, span = wins["pre_jam"]
            tables["pre_jam_" + name] = window_table(cov, outputs[name]["_series"], mask,
                                                     span)
    nees = {}
    for gi, (g, idx) in enumerate(cov.group_indices(d)):
        per = np.asarray(cov[d + ".nees_pred"][:, gi], dtype=float)
        nees[g] = {"dim": len(idx), "states": [states[i] for i in idx], "per_cycle": per,
                   "windows": {w: (float(np.mean(per[m])) if np.any(m) else None)
                               for w, (m, _) in wins.items()}}
    for o in outputs.values():
        del o["_series"]
    return {"states": states, "outputs": outputs, "state_errors": st, "tables": tables,
            "nees_pred": nees}


def none_budget(cov):
    """The unaided INS's outputs (no filter 1-sigma)."""
    outputs = {}
    for name, label, unit, parts in OUTPUTS:
        if not all(s in NONE_STATES for s, _ in parts):
            continue
        o = series(cov, "none", list(NONE_STATES), parts)
        outputs[name] = {"label": label, "unit": unit, "rms": o["rms"], "mean": o["mean"],
                         "var_total": o["var"], "mean_sq": o["mean_sq"],
                         "var_group": group_split(cov, o["var_src"])}
    return {"states": list(NONE_STATES), "outputs": outputs}


def analyze(cov):
    """The whole budget of a CovFile (the budget.json object)."""
    h = cov.header
    wins = _windows(cov)
    return {"format": BUDGET_FORMAT, "version": BUDGET_VERSION,
            "source_file": {k: h[k] for k in ("format", "version", "software_version",
                                              "scenario", "sets", "linearization")},
            "designs_list": list(h["designs"]),
            "t_s": cov["cycle_t_s"], "jammed": cov["cycle_jammed"],
            "windows": {"pre_jam": wins["pre_jam"][1], "jam": h["windows"]["jam"],
                        "post_jam": wins["post_jam"][1]},
            "sources": [{"name": s["name"], "group": s["group"], "kind": KINDS[s["kind"]]}
                        for s in cov.sources],
            "source_groups": [g for g, _ in source_groups(cov)],
            "state_groups": {d: [g for g, _ in cov.group_indices(d)] for d in h["designs"]},
            "designs": {d: design_budget(cov, d) for d in h["designs"]},
            "none": none_budget(cov)}


# ---------------------------------------------------------------- the text form

def _num(x):
    if isinstance(x, (bool, np.bool_)):
        return "true" if x else "false"
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    x = float(x)
    if not math.isfinite(x):
        return "null"
    return "%.9g" % x


def _emit(obj, level, out):
    import json

    if isinstance(obj, np.ndarray):
        obj = obj.tolist()
    if isinstance(obj, dict):
        if not obj:
            out.append("{}")
            return
        pad = "\n" + " " * (level + 1)
        out.append("{")
        for i, k in enumerate(sorted(obj)):
            out.append(("," if i else "") + pad + json.dumps(str(k)) + ": ")
            _emit(obj[k], level + 1, out)
        out.append("\n" + " " * level + "}")
    elif isinstance(obj, (list, tuple)):
        if all(not isinstance(v, (dict, list, tuple, np.ndarray)) for v in obj):
            out.append("[" + ", ".join("null" if v is None else json.dumps(v)
                                       if isinstance(v, str) else _num(v) for v in obj) + "]")
            return
        pad = "\n" + " " * (level + 1)
        out.append("[")
        for i, v in enumerate(obj):
            out.append(("," if i else "") + pad)
            _emit(v, level + 1, out)
        out.append("\n" + " " * level + "]")
    elif obj is None:
        out.append("null")
    elif isinstance(obj, str):
        out.append(json.dumps(obj))
    else:
        out.append(_num(obj))


def dumps(budget):
    """budget as deterministic JSON text: "%.9g" numbers, null for NaN and infinities,
    sorted keys, objects indented by one space, arrays of numbers on one line."""
    out = []
    _emit(budget, 0, out)
    return "".join(out) + "\n"
