#!/usr/bin/env python3
"""Command line of igi.plots.ins (tools/igi/): `python3 tools/plot_ins.py --help`."""
import sys

from igi.plots.ins import main

if __name__ == "__main__":
    sys.exit(main())
