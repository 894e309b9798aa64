#!/usr/bin/env python3
"""igi_need_modules.py -- run a test command only when this Python has its modules.

    python igi_need_modules.py MODULE[,MODULE...] -- COMMAND [ARGS...]

Imports each MODULE; if one is missing, prints why and exits 77, which the test's
SKIP_RETURN_CODE turns into "Skipped" (cmake/IgiTest.cmake, igi_add_python_test).
Otherwise runs COMMAND and exits with its status.  Standard library only.
"""
import importlib
import subprocess
import sys

SKIP = 77


def main(argv):
    if len(argv) < 3 or argv[1] != "--":
        print("usage: igi_need_modules.py MODULE[,MODULE...] -- COMMAND [ARGS...]",
              file=sys.stderr)
        return 2
    missing = []
    for name in argv[0].split(","):
        try:
            importlib.import_module(name)
        except ImportError as e:
            missing.append("%s (%s)" % (name, e))
    if missing:
        print("SKIP: needs the Python module(s) %s, not importable by %s; `make setup` "
              "creates .venv with tools/requirements.txt (CMake then uses it), or "
              "configure with -DIGI_PYTHON=<a Python that has them>"
              % (", ".join(missing), sys.executable))
        sys.stdout.flush()
        return SKIP
    return subprocess.call(argv[2:])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
