#!/usr/bin/env python3
"""Command line of igi.campaign (tools/igi/campaign/): `python3 tools/campaign.py --help`."""
import sys

try:
    from igi.campaign.cli import main
except ImportError as e:  # numpy (and PyYAML for a campaign file) are not standard library
    sys.exit("campaign.py: %s; use the project's venv (make setup, then "
             ".venv/bin/python tools/campaign.py)" % e)

if __name__ == "__main__":
    sys.exit(main())
