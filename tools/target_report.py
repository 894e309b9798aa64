#!/usr/bin/env python3
"""Command line of igi.target.report (tools/igi/): `python3 tools/target_report.py --help`."""
import sys

from igi.target.report import main

if __name__ == "__main__":
    sys.exit(main())
