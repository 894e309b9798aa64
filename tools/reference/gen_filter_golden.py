#!/usr/bin/env python3
"""Golden vectors of the navigation filter from the numpy reference (filter_ref.py).

Runs designs A, B, C with the legacy and best_estimate linearizations on a filter input
stream and writes, per design and linearization, tests/golden/filter_<D>_<lin>.txt:

    golden 1 <design> <linearization> <n_states> <n_cycles>
    states <name_0> ... <name_n-1>
    units <unit_0> ... <unit_n-1>
    prior <cycle> <t_s> <x_0..x_n-1> <sigma_0..sigma_n-1>   after the cycle's time update
    q <cycle> <q_0..q_n-1>                                 its diagonal process noise
    grad <cycle> <pr|prr> <sat_id> <h_0..h_n-1>             gradient (only some cycles)
    meas <cycle> <pr|prr> <sat_id> <z_hat> <residual> <innov_var>   one per scalar
    post <cycle> <t_s> <x> <sigma>                         after the cycle's measurements

in the report's units (rad, ft, ft/s, rad/s, ft/s^2, 1), numbers as %.17g.  `cycle`
counts time updates from 1.  Cycles without measurements (jamming) have post = prior.

    python3 tools/reference/gen_filter_golden.py            # write the golden files
    python3 tools/reference/gen_filter_golden.py --check    # regenerate stream and golden
                                                            # files in a temporary
                                                            # directory, compare bytes
"""

import argparse
import filecmp
import os
import shutil
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import filter_ref as fr  # noqa: E402
import make_stream  # noqa: E402

REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
STREAM_REL = "tests/golden/filter_stream_synth.txt"
OUT_REL = "tests/golden"
N_CYCLES = 40
GRAD_CYCLES = (1, 2, 12, 22)      # first cycles, mid-turn, mid-descent
REGEN = "python3 tools/reference/gen_filter_golden.py"


def g17(v):
    return "%.17g" % v


def golden_name(design, lin):
    return "filter_%s_%s.txt" % (design, lin)


def config_summary(cfg):
    keys = ("f_eval", "phi_order", "speed", "r_earth_ft", "legacy_r_ft", "legacy_r_plus_h",
            "best_prediction", "prr_position_terms", "min_alt_c_ft", "gate")
    return " ".join("%s=%s" % (k, cfg[k]) for k in keys)


def generate(stream_path, stream_label, design, lin, n_cycles):
    """Return the text of one golden file."""
    _hint, recs = fr.parse_stream(stream_path)
    cfg = fr.default_config()
    n = fr.n_states(design)
    names = fr.STATE_NAMES[design]
    out = [
        "# igi filter golden vectors: numpy reference (tools/reference/filter_ref.py),",
        "# conventional covariance form (Joseph updates), float64.",
        "# regenerate: %s" % REGEN,
        "# stream: %s  design %s  linearization %s  first %d cycles" % (
            stream_label, design, lin, n_cycles),
        "# config: %s" % config_summary(cfg),
        "# format: see the docstring of tools/reference/gen_filter_golden.py",
        "golden 1 %s %s %d %d" % (design, lin, n, n_cycles),
        "states " + " ".join(names),
        "units " + " ".join(fr.STATE_UNITS[s] for s in names),
    ]
    filt = fr.FilterRef(design, lin, cfg)
    cycle = 0

    def state_line(tag):
        s = filt.sigmas()
        return " ".join([tag, str(cycle), g17(filt.t_s)] + [g17(v) for v in filt.x]
                        + [g17(v) for v in s])

    in_cycle = False
    for key, v in recs:
        if key == "init":
            filt.init(*v)
        elif key == "ins":
            if in_cycle:
                out.append(state_line("post"))
                in_cycle = False
                if cycle >= n_cycles:
                    break
            filt.ins(*v)
        elif key == "tu":
            if in_cycle:                     # a tu directly after a tu: close the cycle
                out.append(state_line("post"))
                if cycle >= n_cycles:
                    in_cycle = False
                    break
            filt.time_update()
            cycle += 1
            in_cycle = True
            out.append(state_line("prior"))
            out.append(" ".join(["q", str(cycle)] + [g17(q) for q in filt.last_q]))
        elif key in ("pr", "prr"):
            sat = np.array(v[2:5])
            sid = str(int(v[1]))
            if key == "pr":
                hv, pred = filt.predict_pr(sat)
                z, r_var = v[5], cfg["sigma_pr_ft"] ** 2
            else:
                sat_vel = np.array(v[5:8])
                hv, pred = filt.predict_prr(sat, sat_vel)
                z, r_var = v[8], cfg["sigma_prr_fps"] ** 2
            if cycle in GRAD_CYCLES:
                out.append(" ".join(["grad", str(cycle), key, sid] + [g17(a) for a in hv]))
            s_var, _nu = filt.scalar_update(hv, z - pred, r_var)
            out.append(" ".join(["meas", str(cycle), key, sid, g17(pred), g17(z - pred),
                                 g17(s_var)]))
    if in_cycle:
        out.append(state_line("post"))
    if cycle < n_cycles:
        raise SystemExit("stream %s has only %d cycles (%d wanted)"
                         % (stream_path, cycle, n_cycles))
    return "\n".join(out) + "\n"


def write_all(stream_path, out_dir, n_cycles):
    paths = []
    for design in fr.DESIGNS:
        for lin in fr.LINEARIZATIONS:
            text = generate(stream_path, STREAM_REL, design, lin, n_cycles)
            path = os.path.join(out_dir, golden_name(design, lin))
            with open(path, "w", encoding="ascii") as fh:
                fh.write(text)
            paths.append(path)
    return paths


def check(n_cycles):
    """Regenerate the stream and every golden file in a temporary directory and compare
    them byte for byte with the committed ones.  Returns a process exit status."""
    tmp = tempfile.mkdtemp(prefix="igi_golden_")
    try:
        committed_stream = os.path.join(REPO, STREAM_REL)
        new_stream = os.path.join(tmp, os.path.basename(STREAM_REL))
        make_stream.main(["--out", new_stream])
        bad = []
        if not filecmp.cmp(committed_stream, new_stream, shallow=False):
            bad.append(STREAM_REL)
        # The golden files are regenerated from the committed stream, so that a stream
        # difference is reported once and not as six golden differences.
        for path in write_all(committed_stream, tmp, n_cycles):
            ref = os.path.join(REPO, OUT_REL, os.path.basename(path))
            if not os.path.exists(ref) or not filecmp.cmp(ref, path, shallow=False):
                bad.append(os.path.join(OUT_REL, os.path.basename(path)))
        if bad:
            for b in bad:
                print("regenerated file differs from the committed one: %s" % b)
            print("regenerate with: python3 tools/reference/make_stream.py --out %s && %s"
                  % (STREAM_REL, REGEN))
            return 1
        print("golden files regenerate byte for byte: %s and %d filter files"
              % (STREAM_REL, 2 * len(fr.DESIGNS)))
        return 0
    finally:
        shutil.rmtree(tmp)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--check", action="store_true",
                    help="regenerate into a temporary directory and compare")
    ap.add_argument("--cycles", type=int, default=N_CYCLES)
    args = ap.parse_args(argv)
    if args.check:
        return check(args.cycles)
    for p in write_all(os.path.join(REPO, STREAM_REL), os.path.join(REPO, OUT_REL),
                       args.cycles):
        print("wrote %s" % os.path.relpath(p, REPO))
    return 0


if __name__ == "__main__":
    sys.exit(main())
