#!/usr/bin/env python3
"""Command line of igi.dynamic_range (tools/igi/): `python3 tools/dynamic_range.py --help`."""
import sys

from igi.dynamic_range import main

if __name__ == "__main__":
    sys.exit(main())
