#!/usr/bin/env python3
"""Command line of igi.seed_study (tools/igi/): `python3 tools/seed_study.py --help`."""
import sys

from igi.seed_study import main

if __name__ == "__main__":
    sys.exit(main())
