#!/usr/bin/env python3
"""Command line of igi.target.run (tools/igi/): `python3 tools/target_run.py --help`."""
import sys

from igi.target.run import main

if __name__ == "__main__":
    sys.exit(main())
