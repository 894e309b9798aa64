#!/usr/bin/env python3
"""The MISRA gate's logic (tools/misra/misra_check.py) against a stand-in cppcheck.

The stand-in prints the findings a test gives it, in the gate's template, so that
matching, counting, the exit status and the messages are checked exactly; the real
cppcheck run is `make misra`.  Usage: test_misra_check.py [CASE ...] (default: all).
"""
import os
import stat
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
GATE = os.path.join(HERE, "..", "..", "tools", "misra", "misra_check.py")

# The stand-in: findings from $FAKE_FINDINGS, lines "double|float|both<TAB>finding".
FAKE = '''#!/usr/bin/env python3
import os, sys
if "--version" in sys.argv:
    print("Cppcheck 0.0-stand-in")
    sys.exit(0)
cfg = "float" if "-DIGI_USE_FLOAT" in sys.argv else "double"
with open(os.environ["FAKE_FINDINGS"]) as fh:
    for line in filter(None, fh.read().splitlines()):
        which, text = line.split("\\t", 1)
        if which in (cfg, "both"):
            print(text.replace("|", "\\t"))
sys.exit(int(os.environ.get("FAKE_RC", "0")))
'''

RECORD = """# test record

## Deviations

### Rule 15.5 (advisory): one exit
- Scope: `firmware/src/*.c`

## Open findings

| Rule | File | Count | Intended fix |
|---|---|---|---|
| 12.1 | `firmware/src/a.c` | 2 | parentheses |
"""

M = "misra violation (use --rule-texts=<file> to get proper output)"


def finding(path, line, rule):
    rid = f"misra-c2012-{rule}" if rule[0].isdigit() else rule
    return f"{path}|{line}|5|style|{rid}|{M}"


def run(tmp, findings, record=RECORD, rc=0, cppcheck=None):
    fake = os.path.join(tmp, "cppcheck")
    with open(fake, "w") as fh:
        fh.write(FAKE)
    os.chmod(fake, os.stat(fake).st_mode | stat.S_IXUSR)
    fpath = os.path.join(tmp, "findings.txt")
    with open(fpath, "w") as fh:
        fh.write("\n".join(findings) + "\n")
    rpath = os.path.join(tmp, "misra.md")
    with open(rpath, "w") as fh:
        fh.write(record)
    env = dict(os.environ, FAKE_FINDINGS=fpath, FAKE_RC=str(rc))
    proc = subprocess.run([sys.executable, GATE, "--cppcheck", cppcheck or fake,
                           "--record", rpath, "--jobs", "1"],
                          capture_output=True, text=True, env=env, check=False)
    return proc.returncode, proc.stdout, proc.stderr


def expect(cond, what, out):
    if not cond:
        raise AssertionError(f"{what}\n--- output ---\n{out}")


def case_recorded_findings_pass(tmp):
    rc, out, err = run(tmp, ["both\t" + finding("firmware/src/a.c", 3, "15.5"),
                             "both\t" + finding("firmware/src/a.c", 4, "12.1"),
                             "double\t" + finding("firmware/src/a.c", 9, "12.1")])
    expect(rc == 0, f"exit 0 expected, got {rc}", out + err)
    expect("misra: every finding is in the record" in out, "success line", out)
    expect("15.5                            1         1      0             0" in out,
           "15.5 counted as deviated", out)
    expect("12.1                            2         0      2             0" in out,
           "12.1 counted as open", out)


def case_undocumented_finding_fails_and_is_named(tmp):
    rc, out, _ = run(tmp, ["float\t" + finding("firmware/src/b.c", 7, "10.4")])
    expect(rc == 1, f"exit 1 expected, got {rc}", out)
    expect("firmware/src/b.c:7:5: undocumented: Rule 10.4 (float)" in out,
           "the finding with its place and configuration", out)
    expect("misra: 1 finding(s) not in the record" in out, "the count line", out)


def case_deviation_scope_is_by_file(tmp):
    rc, out, _ = run(tmp, ["both\t" + finding("firmware/include/igi/x.h", 2, "15.5")])
    expect(rc == 1, "15.5 outside the deviation's scope must fail", out)
    expect("firmware/include/igi/x.h:2:5: undocumented: Rule 15.5 (double,float)" in out,
           "the out-of-scope finding", out)


def case_open_count_is_a_ceiling(tmp):
    rows = ["both\t" + finding("firmware/src/a.c", n, "12.1") for n in (1, 2, 3)]
    rc, out, _ = run(tmp, rows)
    expect(rc == 1, f"exit 1 expected, got {rc}", out)
    expect("misra.md:12: 12.1 in firmware/src/a.c: 3 findings, the record allows 2" in out,
           "the note naming the record's row", out)
    expect("firmware/src/a.c:3:5: undocumented: Rule 12.1" in out, "the third finding", out)


def case_open_count_above_findings_is_noted(tmp):
    rc, out, _ = run(tmp, ["both\t" + finding("firmware/src/a.c", 1, "12.1")])
    expect(rc == 0, f"exit 0 expected, got {rc}", out)
    expect("12.1 in firmware/src/a.c: 1 findings now, the record says 2 (lower it)" in out,
           "the lower-it note", out)


def case_cppcheck_check_ids_are_findings(tmp):
    rc, out, _ = run(tmp, ["both\tfirmware/src/a.c|5|9|error|nullPointer|Null pointer"])
    expect(rc == 1, f"exit 1 expected, got {rc}", out)
    expect("firmware/src/a.c:5:9: undocumented: nullPointer (double,float): Null pointer"
           in out, "the cppcheck finding with its message", out)


def case_record_without_scope_is_refused(tmp):
    rec = RECORD.replace("- Scope: `firmware/src/*.c`\n", "")
    rc, out, err = run(tmp, [], record=rec)
    expect(rc == 2, f"exit 2 expected, got {rc}", out + err)
    expect("misra.md:5: deviation of 15.5 has no '- Scope:'" in err, "file:line", err)
    expect(out == "", "nothing on stdout", out)


def case_record_bad_count_is_refused(tmp):
    rc, _, err = run(tmp, [], record=RECORD.replace("| 2 |", "| two |"))
    expect(rc == 2, f"exit 2 expected, got {rc}", err)
    expect("misra.md:12: count 'two' is not a positive integer" in err, "file:line", err)


def case_unreadable_cppcheck_output_is_refused(tmp):
    rc, _, err = run(tmp, ["both\tBailing out from analysis"])
    expect(rc == 2, f"exit 2 expected, got {rc}", err)
    expect("output not understood" in err and "Bailing out" in err, "the line shown", err)


def case_cppcheck_failure_is_refused(tmp):
    rc, _, err = run(tmp, [], rc=3)
    expect(rc == 2, f"exit 2 expected, got {rc}", err)
    expect("exited 3" in err, "cppcheck's status", err)


def case_missing_cppcheck_is_refused(tmp):
    rc, _, err = run(tmp, [], cppcheck=os.path.join(tmp, "no-such-cppcheck"))
    expect(rc == 2, f"exit 2 expected, got {rc}", err)
    expect("not found (apt-get install cppcheck)" in err, "the install hint", err)


CASES = {name[5:]: fn for name, fn in sorted(globals().items()) if name.startswith("case_")}


def main(argv):
    names = argv or list(CASES)
    failed = 0
    for name in names:
        with tempfile.TemporaryDirectory(prefix="igi-misra-test-") as tmp:
            try:
                CASES[name](tmp)
                print(f"PASS {name}")
            except AssertionError as exc:
                failed += 1
                print(f"FAIL {name}: {exc}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
