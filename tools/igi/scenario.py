"""A scenario file as igi-sim's reader reads it: `igi-sim --scenario FILE
--dump-scenario-json -` (host_sim/scenario_json.h) parsed as JSON.  There is one scenario
reader, the C one; Python never parses the YAML itself.

    from igi import scenario
    sc = scenario.load("tools/scenarios/f4_mission.yaml")   # raises ScenarioError
    sc["error_sources"]["XAy"]["x0"]          # -30 arc sec, in rad
    sc["trajectory"]["maneuvers"][1]["type"]  # "figure_eight"

Values are in the report's units, each key naming its unit (docs/scenario.md).

Command line (PYTHONPATH=tools python3 -m igi.scenario):
    FILE... [--igi-sim EXE]   check files, print OK or igi-sim's error ("FILE:LINE: ...")
                              with the reader's checks alone (scenario_load, as the dump
                              runs it): the mission's own checks (satellites in view, the
                              trajectory, the filter's limits) run only in a flight, so a
                              file reported OK here can still be refused when flown
    --epo-table               print the prescribed e_po table of f4_mission.yaml
"""
import argparse
import json
import subprocess
import sys

from igi.common import default_exe


class ScenarioError(Exception):
    """A scenario file that igi-sim refuses; str() is its 'FILE:LINE: field ...: ...'."""


def load(path, igi_sim=None):
    """What igi-sim's reader read from the scenario at path (a dict, scenario_json.h).
    Raises ScenarioError with igi-sim's message when it refuses the file (exit 2), and
    RuntimeError when igi-sim is missing or fails otherwise."""
    exe = igi_sim or default_exe()
    if exe is None:
        raise RuntimeError("no igi-sim to read %s with (build it: make build-host-double)"
                           % path)
    p = subprocess.run([exe, "--scenario", path, "--dump-scenario-json", "-"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode == 2:
        msg = p.stderr.strip().splitlines()[0] if p.stderr.strip() else "exit status 2"
        raise ScenarioError(msg[len("igi-sim: "):] if msg.startswith("igi-sim: ") else msg)
    if p.returncode != 0:
        raise RuntimeError("%s --dump-scenario-json failed (exit %d): %s"
                           % (exe, p.returncode, p.stderr.strip()))
    return json.loads(p.stdout)


def initial_state(sc):
    """The 54 initial values (dict name -> value) under the file's rules (Eqs. 2-15 to
    2-18), as igi-sim computes them.  Raises ValueError when a source is drawn with the
    seed (the mission draws it; the dump has none)."""
    if sc["initial_state"] is None:
        drawn = [n for n, s in sc["error_sources"].items() if s["draw_x0"]]
        raise ValueError("drawn values needed for %s" % drawn[0])
    return sc["initial_state"]


# --- the report's e_po realization (docs/spec/results.md section 2) ------------------------

EPO_KNOTS = [(0, 500.0), (685, 770.0), (700, 785.0), (800, 914.0), (900, 1084.0),
             (950, 1150.0), (1000, 1067.0), (1100, 989.0), (1300, 940.0), (1500, 920.0)]
EPO_TIMES = (list(range(0, 651, 50)) + [685] + list(range(700, 851, 25))
             + list(range(860, 1051, 10)) + [1075] + list(range(1100, 1501, 50)))


def pchip(knots, t):
    """Shape-preserving piecewise-cubic Hermite (Fritsch-Carlson) through knots."""
    x = [float(k[0]) for k in knots]
    y = [float(k[1]) for k in knots]
    n = len(x)
    h = [x[i + 1] - x[i] for i in range(n - 1)]
    d = [(y[i + 1] - y[i]) / h[i] for i in range(n - 1)]
    m = [0.0] * n
    for k in range(1, n - 1):
        if d[k - 1] * d[k] > 0.0:
            w1, w2 = 2 * h[k] + h[k - 1], h[k] + 2 * h[k - 1]
            m[k] = (w1 + w2) / (w1 / d[k - 1] + w2 / d[k])

    def end(h0, h1, d0, d1):
        s = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1)
        if s * d0 <= 0.0:
            return 0.0
        if d0 * d1 < 0.0 and abs(s) > abs(3 * d0):
            return 3 * d0
        return s
    m[0] = end(h[0], h[1], d[0], d[1])
    m[-1] = end(h[-1], h[-2], d[-1], d[-2])
    k = 0
    while k < n - 2 and t >= x[k + 1]:
        k += 1
    s = (t - x[k]) / h[k]
    return ((2 * s ** 3 - 3 * s ** 2 + 1) * y[k] + (s ** 3 - 2 * s ** 2 + s) * h[k] * m[k]
            + (-2 * s ** 3 + 3 * s ** 2) * y[k + 1] + (s ** 3 - s ** 2) * h[k] * m[k + 1])


def epo_table():
    return [(t, round(pchip(EPO_KNOTS, t), 1)) for t in EPO_TIMES]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="*", metavar="FILE")
    ap.add_argument("--igi-sim", metavar="EXE", help="default build/host-double/igi-sim")
    ap.add_argument("--epo-table", action="store_true")
    a = ap.parse_args(argv)
    if a.epo_table:
        print(", ".join("[%d, %.1f]" % tv for tv in epo_table()))
        return 0
    if not a.files:
        ap.print_usage()
        return 2
    rc = 0
    for path in a.files:
        try:
            load(path, a.igi_sim)
            print("OK    %s" % path)
        except ScenarioError as e:
            print("ERROR %s" % e)
            rc = 1
    return rc


if __name__ == "__main__":
    sys.exit(main())
