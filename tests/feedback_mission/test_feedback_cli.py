"""igi-sim --feedback on the command line: the values it takes, what it
refuses (exit 2, the option named), the open loop by default, and a
closed-loop run whose outputs have the open loop's columns."""
import argparse
import filecmp
import os
import shutil
import subprocess
import sys

SCN = "tests/cli/data/short_mission.yaml"


def run(exe, *args):
    p = subprocess.run([exe, "--scenario", SCN, "--quiet", *args],
                       capture_output=True, text=True, check=False)
    return p.returncode, p.stderr


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def case_refused(exe, work):
    out = os.path.join(work, "refused")
    for bad in ["", "sideways", "all,clock", "position,", "position,position", "Position"]:
        rc, err = run(exe, "--out", out, "--feedback=" + bad)
        if rc != 2 or "--feedback needs none, all or a comma list" not in err:
            fail(f"--feedback={bad!r}: exit {rc}, {err!r}")
    rc, err = run(exe, "--out", out, "--feedback", "all", "--dump-inputs",
                  os.path.join(work, "s.txt"))
    if rc != 2 or "--dump-inputs does not go with --feedback" not in err:
        fail(f"--feedback with --dump-inputs: exit {rc}, {err!r}")
    if os.path.exists(out) and os.listdir(out):
        fail("a refused command line wrote outputs")


def case_none_is_the_open_loop(exe, work):
    a, b = os.path.join(work, "default"), os.path.join(work, "none")
    for d, extra in ((a, []), (b, ["--feedback", "none"])):
        rc, err = run(exe, "--out", d, *extra)
        if rc != 0:
            fail(f"run {extra}: exit {rc}, {err}")
    for name in sorted(os.listdir(a)):
        if not filecmp.cmp(os.path.join(a, name), os.path.join(b, name), shallow=False):
            fail(f"--feedback none changed {name}")


def case_closed_loop_runs(exe, work):
    a, b = os.path.join(work, "open"), os.path.join(work, "closed")
    for d, extra in ((a, []), (b, ["--feedback", "position,velocity,attitude,clock,altimeter"])):
        rc, err = run(exe, "--out", d, *extra)
        if rc != 0:
            fail(f"run {extra}: exit {rc}, {err}")
    for name in ("run_A.csv", "run_B.csv", "run_C.csv", "nav_none.csv"):
        la = open(os.path.join(a, name)).read().splitlines()
        lb = open(os.path.join(b, name)).read().splitlines()
        if len(la) != len(lb) or la[:2] != lb[:2]:
            fail(f"{name}: the closed loop's rows or header differ")
        if name == "nav_none.csv" and la != lb:
            fail("nav_none.csv (the free INS) changed with --feedback")
        if name != "nav_none.csv" and la == lb:
            fail(f"{name}: --feedback changed nothing")


CASES = {"refused": case_refused, "none_is_the_open_loop": case_none_is_the_open_loop,
         "closed_loop_runs": case_closed_loop_runs}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exe", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("case", choices=sorted(CASES))
    a = ap.parse_args()
    work = os.path.join(a.work, a.case)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    CASES[a.case](a.exe, work)
    print("PASS")


if __name__ == "__main__":
    main()
