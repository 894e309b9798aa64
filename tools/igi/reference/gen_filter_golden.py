"""Golden vectors of the navigation filter from the numpy reference (filter_ref.py).

Runs designs A, B, C with the legacy and best_estimate linearizations on two filter input
streams, and igi's design D (and design A with the tilt floor and the baro measurement) on a
third, and writes, per design and linearization:

* tests/golden/filter_<D>_<lin>.txt, from the synthetic stream
  tests/golden/filter_stream_synth.txt (make_stream.py), first 40 cycles, full detail:

    golden 1 <design> <linearization> <n_states> <n_cycles>
    states <name_0> ... <name_n-1>
    units <unit_0> ... <unit_n-1>
    prior <cycle> <t_s> <x_0..x_n-1> <sigma_0..sigma_n-1>   after the cycle's time update
    q <cycle> <q_0..q_n-1>                                 its diagonal process noise
    grad <cycle> <pr|prr> <sat_id> <h_0..h_n-1>             gradient (only some cycles)
    meas <cycle> <pr|prr> <sat_id> <z_hat> <residual> <innov_var>   one per scalar
    post <cycle> <t_s> <x> <sigma>                         after the cycle's measurements

* tests/golden/filter_D_<lin>.txt and tests/golden/filter_A_floor_baro_<lin>.txt, from the
  synthetic stream of design D, tests/golden/filter_stream_synth_d.txt (make_stream.py
  --flight d: maneuvers in jamming too, wander angle 0.6 rad, a baro record every cycle),
  first 40 cycles, full detail as above; the baro measurement's lines have the kind
  `baro` and sat_id 0 (`grad <cycle> baro 0 <h>`, `meas <cycle> baro 0 ...`), gradients
  also at a cycle in jamming.  filter_A_floor_baro: design A with the tilt floor
  tilt_q_floor_rad2ps = 4.65e-12 (the documented value) and the baro measurements; the
  files' `# options:` line names the settings that differ from the defaults.

* tests/golden/filter_mission_<D>_<lin>.txt, from the F-4 mission stream
  tests/golden/filter_stream_mission.txt (`igi-sim --dump-inputs` on the default scenario,
  truncated after the time update at 690 s, i.e. 5 s after the start of jamming): every
  cycle, states and sigmas only (the same header, then `prior` and `post` lines; no q,
  grad or meas lines), to keep the committed files small.

* tests/golden/filter_mission_D_<lin>.txt: design D on the mission stream with the baro
  records of tests/golden/filter_stream_mission_baro.txt merged in (each after the
  measurements of the cycle whose time update has its time): the `baro` records of
  `igi-sim --design D --dump-inputs` on the default scenario, whose other records are
  those of the committed mission stream (checked when the file is written), kept apart so
  that the 1.8-MB stream is not committed twice.  States only, as the other mission files.

Report units (rad, ft, ft/s, rad/s, ft/s^2, 1), numbers as %.17g.  `cycle` counts time
updates from 1.  Cycles without measurements (jamming) have post = prior.

    PYTHONPATH=tools python3 -m igi.reference.gen_filter_golden            # write all golden files
    PYTHONPATH=tools python3 -m igi.reference.gen_filter_golden --check  # regenerate the synthetic
                      # stream and every golden file (the mission ones from the committed
                      # mission stream) in a temporary directory, compare bytes
    PYTHONPATH=tools python3 -m igi.reference.gen_filter_golden --stream DUMP  # an igi-sim dump:
                      # truncate it to t <= 690 s into tests/golden/filter_stream_mission.txt,
                      # then write all golden files
The mission stream is regenerated with (host-double build):

    build/host-double/igi-sim --scenario tools/scenarios/f4_mission.yaml --design none \
        --quiet --out /tmp/igi_mission --dump-inputs /tmp/igi_mission/stream.txt
    PYTHONPATH=tools python3 -m igi.reference.gen_filter_golden --stream /tmp/igi_mission/stream.txt

and its baro records with

    build/host-double/igi-sim --scenario tools/scenarios/f4_mission.yaml --design D \
        --quiet --out /tmp/igi_mission_d --dump-inputs /tmp/igi_mission_d/stream.txt
    PYTHONPATH=tools python3 -m igi.reference.gen_filter_golden \
        --stream-d /tmp/igi_mission_d/stream.txt

(`--check --igi-sim build/host-double/igi-sim` also reruns both and compares the mission
stream and the baro file.)
"""

import argparse
import filecmp
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

from igi.reference import detmath as dm
from igi.reference import filter_ref as fr
from igi.reference import make_stream

HERE = os.path.dirname(os.path.abspath(__file__))

REPO = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
STREAM_REL = "tests/golden/filter_stream_synth.txt"
STREAM_D_REL = "tests/golden/filter_stream_synth_d.txt"
MISSION_REL = "tests/golden/filter_stream_mission.txt"
OUT_REL = "tests/golden"
N_CYCLES = 40
GRAD_CYCLES = (1, 2, 12, 22)      # first cycles, mid-turn, mid-descent
GRAD_CYCLES_D = (1, 2, 12, 22, 36)   # ... and one in jamming (baro only)
TILT_FLOOR_DOC = 4.65e-12         # rad^2/s, the tilt floor documented for users
# The golden files of the D stream: (file stem, design, config overrides, baro for A-C).
D_STREAM_JOBS = (("D", "D", {}, False),
                 ("A_floor_baro", "A", {"tilt_q_floor_rad2ps": TILT_FLOOR_DOC}, True))
# Settings named in the `# options:` line of the D stream's files.
D_OPTION_KEYS = ("sigma_baro_ft", "tilt_q_floor_rad2ps", "sigma0_abh_fps2", "n_abh_fps2sq_ps",
                 "sigma_mis_v_rad", "sigma_mis_h_rad", "sigma_gz_fps2", "d_gz_ft",
                 "sigma0_csp", "sigma_ge_fps2", "sigma_gn_fps2", "d_gh_ft")
MISSION_UNTIL_S = 690.0           # jamming starts at 685 s: one more cycle without GPS
MISSION_SCENARIO = "tools/scenarios/f4_mission.yaml"
REGEN = "PYTHONPATH=tools python3 -m igi.reference.gen_filter_golden"
MISSION_SIM_CMD = ("build/host-double/igi-sim --scenario %s --design none --quiet "
                   "--out /tmp/igi_mission --dump-inputs /tmp/igi_mission/stream.txt"
                   % MISSION_SCENARIO)
MISSION_REGEN = "%s && %s --stream /tmp/igi_mission/stream.txt" % (MISSION_SIM_CMD, REGEN)
# Design D's mission golden: the committed mission stream with the baro records of a
# `--design D` dump, kept apart (its other records equal the committed stream's).
MISSION_BARO_REL = "tests/golden/filter_stream_mission_baro.txt"
MISSION_D_SIM_CMD = ("build/host-double/igi-sim --scenario %s --design D --quiet "
                     "--out /tmp/igi_mission_d --dump-inputs /tmp/igi_mission_d/stream.txt"
                     % MISSION_SCENARIO)
MISSION_D_REGEN = "%s && %s --stream-d /tmp/igi_mission_d/stream.txt" % (MISSION_D_SIM_CMD,
                                                                        REGEN)


def g17(v):
    return "%.17g" % v


def golden_name(design, lin, mission=False):
    """File name of a golden file; design is a design letter or a file stem (A_floor_baro)."""
    return "filter_%s%s_%s.txt" % ("mission_" if mission else "", design, lin)


def config_summary(cfg):
    keys = ("f_eval", "phi_order", "speed", "r_earth_ft", "legacy_radius", "legacy_r_ft",
            "legacy_r_plus_h", "best_prediction", "prr_position_terms", "min_alt_c_ft", "gate")
    return " ".join("%s=%s" % (k, cfg[k]) for k in keys)


def merge_baro(recs, baro_recs):
    """recs with each baro record (t_s, z_ft) of baro_recs placed after the measurements
    of the cycle whose time update is at t_s, the stream's order."""
    pending = {v[0]: v for _key, v in baro_recs}
    out = []
    due = None
    for key, v in recs:
        if due is not None and key in ("ins", "tu"):
            out.append(("baro", due))
            due = None
        out.append((key, v))
        if key == "tu" and v[0] in pending:
            due = pending.pop(v[0])
    if due is not None:
        out.append(("baro", due))
    if pending:
        raise SystemExit("baro records without a time update at their time: %s"
                         % ", ".join(g17(t) for t in sorted(pending)))
    return out


def generate(stream_path, stream_label, design, lin, n_cycles, states_only=False,
             overrides=None, use_baro=False, grad_cycles=GRAD_CYCLES, baro_path=None):
    """Return the text of one golden file (n_cycles None: every cycle of the stream;
    states_only: prior/post lines only; overrides: config entries that differ from the
    defaults; use_baro: designs A, B, C process the baro records too, which D always
    does; baro_path: a file of baro records merged into the stream, merge_baro)."""
    _hint, recs = fr.parse_stream(stream_path)
    if baro_path is not None:
        recs = merge_baro(recs, fr.parse_stream(baro_path)[1])
        stream_label += " + " + MISSION_BARO_REL
    if n_cycles is None:
        n_cycles = sum(1 for key, _v in recs if key == "tu")
    cfg = fr.default_config()
    cfg.update(overrides or {})
    baro = use_baro or design == "D"
    n = fr.n_states(design)
    names = fr.STATE_NAMES[design]
    out = [
        "# igi filter golden vectors: numpy reference (tools/igi/reference/filter_ref.py),",
        "# conventional covariance form (Joseph updates), float64.",
        "# regenerate: %s" % REGEN,
        "# stream: %s  design %s  linearization %s  first %d cycles%s" % (
            stream_label, design, lin, n_cycles,
            "  (states and sigmas only)" if states_only else ""),
        "# config: %s" % config_summary(cfg),
    ]
    if baro or overrides:
        out.append("# options: baro=%d %s" % (int(baro), " ".join(
            "%s=%s" % (k, g17(cfg[k])) for k in D_OPTION_KEYS)))
    out += [
        "# format: see the docstring of tools/igi/reference/gen_filter_golden.py",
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
            if not states_only:
                out.append(" ".join(["q", str(cycle)] + [g17(q) for q in filt.last_q]))
        elif key in ("pr", "prr", "baro"):
            if key == "baro":
                if not baro:             # A, B, C ignore baro records unless told
                    continue
                sid = "0"
                hv, pred = filt.predict_baro()
                z, r_var = v[1], dm.sq(cfg["sigma_baro_ft"])
            elif key == "pr":
                sid = str(int(v[1]))
                hv, pred = filt.predict_pr(np.array(v[2:5]))
                z, r_var = v[5], dm.sq(cfg["sigma_pr_ft"])
            else:
                sid = str(int(v[1]))
                hv, pred = filt.predict_prr(np.array(v[2:5]), np.array(v[5:8]))
                z, r_var = v[8], dm.sq(cfg["sigma_prr_fps"])
            if cycle in grad_cycles and not states_only:
                out.append(" ".join(["grad", str(cycle), key, sid] + [g17(a) for a in hv]))
            s_var, _nu = filt.scalar_update(hv, z - pred, r_var)
            if not states_only:
                out.append(" ".join(["meas", str(cycle), key, sid, g17(pred), g17(z - pred),
                                     g17(s_var)]))
    if in_cycle:
        out.append(state_line("post"))
    if cycle < n_cycles:
        raise SystemExit("stream %s has only %d cycles (%d wanted)"
                         % (stream_path, cycle, n_cycles))
    return "\n".join(out) + "\n"


def write_all(stream_path, out_dir, n_cycles, mission_stream_path=None, d_stream_path=None,
              mission_baro_path=None):
    """Write the synthetic golden files of A, B, C (from stream_path), of the D stream
    (d_stream_path: design D, and A with the tilt floor and baro) and, when
    mission_stream_path is given, the mission golden files (every cycle, states only),
    D's too when mission_baro_path is given.  Returns the paths."""
    paths = []
    jobs = [(stream_path, STREAM_REL, n_cycles, False)]
    if mission_stream_path is not None:
        jobs.append((mission_stream_path, MISSION_REL, None, True))
    for path_in, label, cycles, mission in jobs:
        for design in ("A", "B", "C"):
            for lin in fr.LINEARIZATIONS:
                text = generate(path_in, label, design, lin, cycles, states_only=mission)
                path = os.path.join(out_dir, golden_name(design, lin, mission))
                with open(path, "w", encoding="ascii") as fh:
                    fh.write(text)
                paths.append(path)
    if d_stream_path is not None:
        for stem, design, overrides, use_baro in D_STREAM_JOBS:
            for lin in fr.LINEARIZATIONS:
                text = generate(d_stream_path, STREAM_D_REL, design, lin, n_cycles,
                                overrides=overrides, use_baro=use_baro,
                                grad_cycles=GRAD_CYCLES_D)
                path = os.path.join(out_dir, golden_name(stem, lin))
                with open(path, "w", encoding="ascii") as fh:
                    fh.write(text)
                paths.append(path)
    if mission_stream_path is not None and mission_baro_path is not None:
        for lin in fr.LINEARIZATIONS:
            text = generate(mission_stream_path, MISSION_REL, "D", lin, None,
                            states_only=True, baro_path=mission_baro_path)
            path = os.path.join(out_dir, golden_name("D", lin, True))
            with open(path, "w", encoding="ascii") as fh:
                fh.write(text)
            paths.append(path)
    return paths


def _record_time(line):
    """Time field of a stream record line (None for comments and header records)."""
    fields = line.split("#", 1)[0].split()
    if not fields or fields[0] not in ("init", "ins", "tu", "pr", "prr", "baro"):
        return None
    return float(fields[1])


def truncate_stream(dump_path, until_s):
    """Text of an igi-sim dump cut after its last record with t <= until_s (which must
    be a time update), with a header naming the regeneration command.  The records are
    copied verbatim."""
    out = [
        "# F-4 mission filter input stream for the golden tests: the first %g s of" % until_s,
        "# `igi-sim --dump-inputs` on %s (jamming from 685 s)," % MISSION_SCENARIO,
        "# records copied verbatim up to the time update at %g s.  Regenerate:" % until_s,
        "#   %s" % MISSION_SIM_CMD,
        "#   %s --stream /tmp/igi_mission/stream.txt" % REGEN,
    ]
    last_key = None
    with open(dump_path, "r", encoding="ascii") as fh:
        for line in fh:
            t = _record_time(line)
            if t is not None and t > until_s:
                break
            out.append(line.rstrip("\n"))
            if t is not None:
                last_key = line.split()[0]
    if last_key != "tu":
        raise SystemExit("%s: the last record with t <= %g is not a time update"
                         % (dump_path, until_s))
    return "\n".join(out) + "\n"


def _record_lines(path, until_s, keep_baro):
    """The record lines (comments, blank lines and the design record, a hint that names
    the run's designs, dropped) of a stream with t <= until_s, with or without
    (keep_baro) its baro records."""
    out = []
    with open(path, "r", encoding="ascii") as fh:
        for line in fh:
            body = line.split("#", 1)[0].strip()
            if not body or body.split()[0] == "design":
                continue
            t = _record_time(body)
            if t is not None and t > until_s:
                break
            if (body.split()[0] == "baro") == keep_baro:
                out.append(body)
    return out


def split_baro(dump_path, mission_path, until_s):
    """Text of the mission baro file from an igi-sim `--design D` dump: its baro records
    with t <= until_s, after a check that its other records are those of the committed
    mission stream (the designs do not change the flight)."""
    if _record_lines(dump_path, until_s, False) != _record_lines(mission_path, until_s, False):
        raise SystemExit("%s: records other than baro differ from %s" % (dump_path,
                                                                          MISSION_REL))
    out = [
        "# Baro records of the F-4 mission stream for design D's mission golden files:",
        "# the `baro` records with t <= %g s of `igi-sim --dump-inputs` on %s with" % (
            until_s, MISSION_SCENARIO),
        "# design D, whose other records are those of %s." % MISSION_REL,
        "# Each follows the measurements of the cycle whose time update has its time.",
        "# Regenerate:",
        "#   %s" % MISSION_D_SIM_CMD,
        "#   %s --stream-d /tmp/igi_mission_d/stream.txt" % REGEN,
        "stream 1",
    ]
    out += _record_lines(dump_path, until_s, True)
    return "\n".join(out) + "\n"


def check(n_cycles, igi_sim=None):
    """Regenerate the synthetic stream and every golden file in a temporary directory and
    compare them byte for byte with the committed ones (with igi_sim, also rerun the
    simulator and compare the mission stream).  Returns a process exit status."""
    tmp = tempfile.mkdtemp(prefix="igi_golden_")
    try:
        committed_stream = os.path.join(REPO, STREAM_REL)
        committed_d = os.path.join(REPO, STREAM_D_REL)
        committed_mission = os.path.join(REPO, MISSION_REL)
        committed_baro = os.path.join(REPO, MISSION_BARO_REL)
        if not os.path.exists(committed_baro):
            committed_baro = None
        bad = []
        for rel, extra in ((STREAM_REL, []), (STREAM_D_REL, ["--flight", "d"])):
            new_stream = os.path.join(tmp, os.path.basename(rel))
            make_stream.main(extra + ["--out", new_stream])
            if not filecmp.cmp(os.path.join(REPO, rel), new_stream, shallow=False):
                bad.append(rel)
        if igi_sim is not None:
            dump = os.path.join(tmp, "mission_dump.txt")
            subprocess.run([os.path.abspath(igi_sim), "--scenario", MISSION_SCENARIO,
                            "--design", "none", "--quiet", "--out",
                            os.path.join(tmp, "sim"), "--dump-inputs", dump],
                           check=True, cwd=REPO)
            with open(committed_mission, "r", encoding="ascii") as fh:
                if fh.read() != truncate_stream(dump, MISSION_UNTIL_S):
                    bad.append(MISSION_REL)
            if committed_baro is not None:
                dump_d = os.path.join(tmp, "mission_dump_d.txt")
                subprocess.run([os.path.abspath(igi_sim), "--scenario", MISSION_SCENARIO,
                                "--design", "D", "--quiet", "--out",
                                os.path.join(tmp, "sim_d"), "--dump-inputs", dump_d],
                               check=True, cwd=REPO)
                with open(committed_baro, "r", encoding="ascii") as fh:
                    if fh.read() != split_baro(dump_d, committed_mission, MISSION_UNTIL_S):
                        bad.append(MISSION_BARO_REL)
        # The golden files are regenerated from the committed streams, so that a stream
        # difference is reported once and not as six golden differences.
        paths = write_all(committed_stream, tmp, n_cycles, committed_mission, committed_d,
                          committed_baro)
        for path in paths:
            ref = os.path.join(REPO, OUT_REL, os.path.basename(path))
            if not os.path.exists(ref) or not filecmp.cmp(ref, path, shallow=False):
                bad.append(os.path.join(OUT_REL, os.path.basename(path)))
        if bad:
            for b in bad:
                print("regenerated file differs from the committed one: %s" % b)
            print("regenerate with: PYTHONPATH=tools python3 -m igi.reference.make_stream "
                  "--out %s && PYTHONPATH=tools python3 -m igi.reference.make_stream "
                  "--flight d --out %s && %s" % (STREAM_REL, STREAM_D_REL, REGEN))
            print("  (mission stream: %s)" % MISSION_REGEN)
            print("  (its baro records: %s)" % MISSION_D_REGEN)
            return 1
        print("golden files regenerate byte for byte: %s, %s%s and %d filter files"
              % (STREAM_REL, STREAM_D_REL, " and " + MISSION_REL if igi_sim else "",
                 len(paths)))
        return 0
    finally:
        shutil.rmtree(tmp)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--check", action="store_true",
                    help="regenerate into a temporary directory and compare")
    ap.add_argument("--cycles", type=int, default=N_CYCLES,
                    help="cycles of the synthetic golden files")
    ap.add_argument("--stream", metavar="DUMP",
                    help="an `igi-sim --dump-inputs` file of the default scenario: "
                         "truncate it into %s, then write the golden files" % MISSION_REL)
    ap.add_argument("--stream-d", metavar="DUMP",
                    help="an `igi-sim --dump-inputs` file of the default scenario with "
                         "design D: its baro records into %s, then write the golden files"
                    % MISSION_BARO_REL)
    ap.add_argument("--until", type=float, default=MISSION_UNTIL_S,
                    help="with --stream: last time kept, s (default %(default)g)")
    ap.add_argument("--igi-sim", metavar="EXE",
                    help="with --check: rerun this igi-sim and compare the mission stream")
    args = ap.parse_args(argv)
    if args.check:
        return check(args.cycles, args.igi_sim)
    mission = os.path.join(REPO, MISSION_REL)
    if args.stream is not None:
        text = truncate_stream(args.stream, args.until)
        with open(mission, "w", encoding="ascii") as fh:
            fh.write(text)
        print("wrote %s" % MISSION_REL)
    if not os.path.exists(mission):
        mission = None
        print("no %s: mission golden files not written (use --stream)" % MISSION_REL)
    baro = os.path.join(REPO, MISSION_BARO_REL)
    if args.stream_d is not None and mission is not None:
        text = split_baro(args.stream_d, mission, args.until)
        with open(baro, "w", encoding="ascii") as fh:
            fh.write(text)
        print("wrote %s" % MISSION_BARO_REL)
    if not os.path.exists(baro):
        baro = None
        print("no %s: design D's mission golden files not written (use --stream-d)"
              % MISSION_BARO_REL)
    for p in write_all(os.path.join(REPO, STREAM_REL), os.path.join(REPO, OUT_REL),
                       args.cycles, mission, os.path.join(REPO, STREAM_D_REL), baro):
        print("wrote %s" % os.path.relpath(p, REPO))
    return 0


if __name__ == "__main__":
    sys.exit(main())
