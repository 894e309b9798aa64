"""The Markdown of a covariance analysis: summary.md (the budget tables) and, with a
cross-check, covariance.md (the budget tables and the comparison with the campaign).

Every number comes from the budget (budget.analyze) or the cross-check (crosscheck.compare);
the text is a function of them alone.
"""

import math

from igi.campaign.report import design_label

WINDOWS = (("pre_jam", "before jamming"), ("jam", "in jamming"), ("post_jam", "after jamming"))


def _g(x, digits=3):
    if x is None:
        return "—"
    return "%.*g" % (digits, x)


def _pct(x):
    return "—" if x is None else "%.1f %%" % (100.0 * x)


def _top_lines(tab, unit, what):
    """A table of the top sources and the groups of one variance."""
    if tab is None:
        return ["(%s: no cycle in the window)" % what, ""]
    head = "%s: true RMS %s %s" % (what, _g(tab["rms"], 4), unit)
    if "t_s" in tab:
        head += " at t = %g s" % tab["t_s"]
    else:
        head += " (mean square over %g-%g s, %d cycles)" % (tab["window_s"][0],
                                                             tab["window_s"][1],
                                                             tab["n_cycles"])
    if tab.get("filter_sigma") is not None:
        head += "; filter 1-sigma %s %s" % (_g(tab["filter_sigma"], 4), unit)
    if tab.get("mean") is not None:
        head += "; mean error %s %s" % (_g(tab["mean"], 4), unit)
    head += "; mean error squared %s of the mean square" % _pct(
        tab["mean_sq"] / (tab["mean_sq"] + tab["variance"])
        if tab["mean_sq"] + tab["variance"] > 0 else None)
    out = [head, "", "| rank | source | group | share of variance | RMS (%s) |" % unit,
           "|---|---|---|---|---|"]
    for i, e in enumerate(tab["top"], 1):
        out.append("| %d | %s | %s | %s | %s |" % (i, e["source"], e["group"],
                                                   _pct(e["share"]), _g(e["rms"])))
    out += ["", "| group | share of variance | RMS (%s) |" % unit, "|---|---|---|"]
    for e in tab["groups"]:
        out.append("| %s | %s | %s |" % (e["group"], _pct(e["share"]), _g(e["rms"])))
    return out + [""]


def design_section(budget, d):
    """The budget tables of design d."""
    de = budget["designs"][d]
    out = ["## Design %s" % design_label(d), ""]
    for j in de["tables"]["jam"]:
        a, b = j["window_s"]
        out += ["### Jamming window %d (%g-%g s)" % (j["window"] + 1, a, b), ""]
        out += _top_lines(j["dh"], "ft", "Peak |dh|")
        out += _top_lines(j["dvz"], "ft/s", "Peak |dvz|")
    out += ["### Before jamming", ""]
    out += _top_lines(de["tables"]["pre_jam_horizontal"], "ft", "Horizontal position error")
    if de["tables"].get("pre_jam_tilt") is not None:
        out += _top_lines(de["tables"]["pre_jam_tilt"], "arc sec",
                          "Tilt (eps_e, eps_n root-sum-square)")
    out += ["### Predicted NEES (e_g^T P_g^-1 e_g, mean included; consistent = dim)", "",
            "| group | dim | %s |" % " | ".join(w for _, w in WINDOWS),
            "|---|---|%s" % ("---|" * len(WINDOWS))]
    for g, e in de["nees_pred"].items():
        out.append("| %s | %d | %s |" % (g, e["dim"], " | ".join(_g(e["windows"][w])
                                                               for w, _ in WINDOWS)))
    return out + [""]


def summary_md(budget, elapsed_s=None):
    """summary.md: the analysis's provenance and every design's tables."""
    sf = budget["source_file"]
    out = ["# Covariance analysis: error budget", "",
           "Scenario `%s`%s, linearization %s, designs %s (igi %s)." % (
               sf["scenario"], (" with " + ", ".join("`%s`" % s for s in sf["sets"]))
               if sf["sets"] else "", sf["linearization"], ", ".join(budget["designs_list"]),
               sf["software_version"]), ""]
    if elapsed_s is not None:
        out += ["Analysis wall time: %.2f s." % elapsed_s, ""]
    out += ["True RMS = sqrt(mean^2 + variance) of the estimation error over the ensemble "
            "of the error sources; shares are of the variance; a source's RMS is the square "
            "root of its variance contribution (docs/covariance.md).", ""]
    ins = budget["none"]["outputs"]
    for d in budget["designs_list"]:
        out += design_section(budget, d)
    out += ["## Unaided INS", ""]
    jam = budget["windows"]["jam"]
    import numpy as np

    t = np.asarray(budget["t_s"], dtype=float)
    for j, (a, b) in enumerate(jam):
        m = (t >= a) & (t <= b) & (np.asarray(budget["jammed"]) != 0)
        if not np.any(m):
            continue
        parts = []
        for name, unit in (("dh", "ft"), ("dvz", "ft/s")):
            r = np.asarray(ins[name]["rms"], dtype=float)[m]
            parts.append("peak RMS %s %s %s" % (name, _g(float(np.max(r)), 4), unit))
        out += ["Jamming window %d: %s." % (j + 1, "; ".join(parts)), ""]
    return "\n".join(out).rstrip("\n") + "\n"


def check_md(budget, check):
    """The cross-check section of covariance.md."""
    out = ["# Cross-check with the Monte Carlo campaign", "",
           "Per cycle and state the campaign's ensemble RMS error against the analysis's "
           "RMS r with the band r (1 +- z rho / sqrt(N)), z = %g, rho = sqrt((v^2 + 2 m^2 v)"
           " / 2) / (m^2 + v) <= 1/sqrt(2); the NEES band nu (1 +- z sqrt(2) / sqrt(N)) "
           "(docs/covariance.md).  %d cycles compared." % (check["z"],
                                                           check["n_cycles_compared"]), ""]
    for d, de in check["designs"].items():
        out += ["## Design %s (N = %d)" % (design_label(d), de["n_runs"]), "",
                "| group | window | predicted NEES | campaign ANEES | band | inside |",
                "|---|---|---|---|---|---|"]
        for g in de["nees"]:
            for w, wname in WINDOWS:
                e = de["nees"][g]["windows"].get(w)
                if e is None:
                    continue
                out.append("| %s | %s | %s | %s | %s-%s | %s |" % (
                    g, wname, _g(e["predicted"]), _g(e["campaign"]), _g(e["band"][0]),
                    _g(e["band"][1]), "yes" if e["inside"] else "**no**"))
        n_cmp = sum(e["n_cycles"] for e in de["states"].values())
        n_out = sum(x["n_cycles"] for e in de["states"].values() for x in e["outside"])
        out += ["", "%d of %d (cycle, state) comparisons outside the band; about %.1f "
                "expected by chance at z = %g if the cycles were independent."
                % (n_out, n_cmp, n_cmp * _two_sided(check["z"]), check["z"]), ""]
        out += _state_lines(de["states"])
    if "none" in check:
        out += ["## Unaided INS (N = %d)" % check["none"]["n_runs"], ""]
        out += _state_lines(check["none"]["states"])
    return "\n".join(out).rstrip("\n") + "\n"


def _two_sided(z):
    """P(|N(0, 1)| > z)."""
    return math.erfc(z / math.sqrt(2.0))


def _state_lines(states):
    out = ["| state | cycles in band | max relative difference | widest band (+-) | "
           "stretches outside |", "|---|---|---|---|---|"]
    outside = []
    for s, e in states.items():
        out.append("| %s | %s | %s | %s | %d |" % (s, _pct(e["frac_in_band"]),
                                                  _pct(e["max_abs_rel_diff"]),
                                                  _pct(e["band_rel_halfwidth_max"]),
                                                  len(e["outside"])))
        for x in e["outside"]:
            outside.append("- %s: %g-%g s (%d cycles), campaign %+.1f %% against the "
                           "analysis" % (s, x["t0_s"], x["t1_s"], x["n_cycles"],
                                         100.0 * x["max_rel_diff"]))
    out.append("")
    if outside:
        out += ["Outside the band:", ""] + outside + [""]
    else:
        out += ["Every cycle of every state is inside the band.", ""]
    return out


def covariance_md(budget, check):
    """covariance.md: the budget tables followed by the cross-check."""
    return summary_md(budget) + "\n" + check_md(budget, check)
