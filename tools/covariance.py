#!/usr/bin/env python3
"""Command line of igi.covariance (tools/igi/covariance/): `python3 tools/covariance.py --help`."""
import sys

try:
    from igi.covariance.cli import main
except ImportError as e:  # numpy and matplotlib are not standard library
    sys.exit("covariance.py: %s; use the project's venv (make setup, then "
             ".venv/bin/python tools/covariance.py)" % e)

if __name__ == "__main__":
    sys.exit(main())
