"""How much the filter's per-step transition series departs from the matrix exponential.

The firmware (docs/filter.md) and the reference accumulate Phi over a cycle as the product
of Phi_k = I + F dt + (F dt)^2 / 2 over the INS steps.  This script runs the reference on a
stream twice, with that series and with expm(F dt) per step, and prints for each design:
  * the largest element of |Phi_series - Phi_expm| (i, j) * sigma_j / sigma_i over the
    cycles: the error in state i, in its own sigmas, that a 1-sigma error in state j
    maps into through one cycle's transition;
  * the largest |x_series - x_expm| / sigma and |sigma_series - sigma_expm| / sigma of
    the filter over the run.

    PYTHONPATH=tools python3 -m igi.reference.phi_vs_expm [STREAM] [--cycles N]
"""
import argparse
import os
import sys

import numpy as np

from igi.reference import filter_ref as fr

HERE = os.path.dirname(os.path.abspath(__file__))


def run(recs, design, lin, order, cycles):
    cfg = fr.default_config()
    cfg["phi_order"] = order
    hist = []

    def cb(k, t, f, phase):
        hist.append((k, phase, f.x.copy(), f.sigmas(), f.last_phi.copy()))
    fr.run(recs, design, lin, cfg, max_cycles=cycles, on_cycle=cb)
    return hist


def main(argv=None):
    ap = argparse.ArgumentParser(description="series transition against expm")
    ap.add_argument("stream", nargs="?",
                    default=os.path.join(HERE, "..", "..", "..", "tests", "golden",
                                         "filter_stream_synth.txt"))
    ap.add_argument("--cycles", type=int, default=40)
    ap.add_argument("--linearization", default="legacy", choices=fr.LINEARIZATIONS)
    args = ap.parse_args(argv)
    _hint, recs = fr.parse_stream(args.stream)
    for design in fr.DESIGNS:
        a = run(recs, design, args.linearization, 2, args.cycles)
        b = run(recs, design, args.linearization, "expm", args.cycles)
        phi_worst, x_worst, s_worst = (0.0, None), (0.0, None), (0.0, None)
        names = fr.STATE_NAMES[design]
        prev_sig = None
        for (k, ph, xa, sa, pa), (_k, _ph, xb, sb, pb) in zip(a, b, strict=True):
            if ph == "prior" and prev_sig is not None:
                scaled = np.abs(pa - pb) * prev_sig[None, :] / sb[:, None]
                i, j = np.unravel_index(int(np.argmax(scaled)), scaled.shape)
                if scaled[i, j] > phi_worst[0]:
                    phi_worst = (float(scaled[i, j]), (k, names[i], names[j]))
            if ph == "post":
                prev_sig = sb
            dx = np.abs(xa - xb) / sb
            ds = np.abs(sa - sb) / sb
            if dx.max() > x_worst[0]:
                x_worst = (float(dx.max()), (k, ph, names[int(np.argmax(dx))]))
            if ds.max() > s_worst[0]:
                s_worst = (float(ds.max()), (k, ph, names[int(np.argmax(ds))]))
        print("design %s %s, %d cycles: Phi %.2e sigma_i per sigma_j %s; "
              "x %.2e sigma %s; sigma %.2e %s"
              % (design, args.linearization, args.cycles, phi_worst[0], phi_worst[1],
                 x_worst[0], x_worst[1], s_worst[0], s_worst[1]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
