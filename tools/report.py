#!/usr/bin/env python3
"""Command line of igi.report.cli (tools/igi/): `python3 tools/report.py --help`."""
import sys

from igi.report.cli import main

if __name__ == "__main__":
    sys.exit(main())
