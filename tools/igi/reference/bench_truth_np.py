"""bench_truth_np.py -- time per step of the truth propagation in numpy.

    PYTHONPATH=tools python3 -m igi.reference.bench_truth_np [--steps N] [--runs R]

The same scheme as host_sim/truth_model.c (disc_error.scheme_step: exact
source discretization with noise, RK4 on the navigation block), F built
once per sample by truth_ref.build_F, on truth_ref.synthetic_segment at
10 Hz (the cost per step does not depend on the path).  Prints
"ms_per_step <median over the runs>" for bench/sim/bench_sim.c.
"""
import argparse
import sys
import time

import numpy as np

from igi.reference import disc_error as de
from igi.reference import truth_ref as tr


def run(seg, p, src, rng):
    nw = de.n_noise(src)
    x = tr.initial_state(seg[0], p, src)
    F0 = tr.build_F(seg[0], p, src)
    for k in range(1, len(seg)):
        F1 = tr.build_F(seg[k], p, src)
        x = de.scheme_step(x, seg[k - 1], seg[k], p, src, w=rng.standard_normal(nw), F0=F0, F1=F1)
        F0 = F1
    return x


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=1500)
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args()
    p, src = tr.default_params(), tr.default_sources()
    seg = tr.synthetic_segment(a.steps / 10.0, 10.0)
    rng = np.random.default_rng(77208)
    times = []
    for _ in range(a.runs):
        t0 = time.perf_counter()
        run(seg, p, src, rng)
        times.append((time.perf_counter() - t0) * 1e3 / (len(seg) - 1))
    print("ms_per_step %.6f" % float(np.median(times)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
