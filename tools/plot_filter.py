#!/usr/bin/env python3
"""Command line of igi.plots.filter (tools/igi/): `python3 tools/plot_filter.py --help`."""
import sys

from igi.plots.filter import main

if __name__ == "__main__":
    sys.exit(main())
