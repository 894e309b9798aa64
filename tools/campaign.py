#!/usr/bin/env python3
"""Command line of igi.campaign (tools/igi/campaign/): `python3 tools/campaign.py --help`."""
import sys

from igi.campaign.cli import main

if __name__ == "__main__":
    sys.exit(main())
