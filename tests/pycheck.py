"""pycheck.py -- shared by the Python case runners of tests/: one case's exit status.

A case returns SKIP (77, CTest's skip code) or anything else; the checks it failed are
in the runner's list of failures.  case_status prints the verdict ("N check(s) failed"
or "ok") and returns the exit status: SKIP, 1 on a failed check, else 0.
"""

SKIP = 77


def case_status(rc, failures):
    if rc == SKIP:
        return SKIP
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("ok")
    return 0
