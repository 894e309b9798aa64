"""What the campaign studies (tools/campaign_study.py, tools/design_d_study.py) share.

A study flies a set of named campaigns through the campaign runner, each into its own
directory under --out, then writes a Markdown page from their stats.json.  This module
holds their common part: the common options (--out, --exe, --workers | --scheduler,
--only, --seeds, then --no-run, --fragment, --date) and their checks, the run of one
campaign, the reading of its stats.json, the command and the date the page names, the
atomic write of a file and the paste of a text between two markers of a document.
"""

import argparse
import datetime
import json
import os
import shlex

from . import report

# The repository root (tools/igi/campaign/study.py).
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))


# ---------------------------------------------------------------- command line

def add_run_options(ap, out_default, campaigns):
    """--out (default out_default), --exe, --workers | --scheduler, --only (a list of
    campaigns, default all) and --seeds (default 500)."""
    ap.add_argument("--out", default=out_default)
    ap.add_argument("--exe", default=None, help="igi-campaign-block (default: the runner's)")
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--workers", type=int, default=None)
    g.add_argument("--scheduler", default=None, help="Dask scheduler ADDRESS")
    ap.add_argument("--only", default=",".join(campaigns))
    ap.add_argument("--seeds", type=int, default=500)


def add_no_run_option(ap):
    ap.add_argument("--no-run", action="store_true")


def add_fragment_option(ap):
    ap.add_argument("--fragment", default=None)


def add_date_option(ap):
    """The page's date (hidden: for tests and reproducible pages)."""
    ap.add_argument("--date", default=None, help=argparse.SUPPRESS)


def check_only(ap, a, campaigns):
    """a.only as the list of campaigns it names (an option error if it is not one)."""
    only = [x for x in a.only.split(",") if x]
    bad = [x for x in only if x not in campaigns]
    if bad or not only:
        ap.error("--only: '%s' is not a list of %s" % (a.only, ",".join(campaigns)))
    a.only = only


def check_seeds(ap, counts):
    """Each (option, count) of counts in 1..100000 (an option error if not)."""
    for opt, v in counts:
        if not 1 <= v <= 100000:
            ap.error("%s: %d is outside 1..100000" % (opt, v))


def check_workers(ap, a):
    if a.workers is not None and a.workers < 1:
        ap.error("--workers: %d is not a positive count" % a.workers)


def absolute_paths(a, attrs):
    """The path options attrs of a made absolute (before the study changes directory)."""
    for attr in attrs:
        if getattr(a, attr):
            setattr(a, attr, os.path.abspath(getattr(a, attr)))


def shown_command(argv, script):
    """The command as given (python3 script argv...), without the hidden --date."""
    shown, skip = [], False
    for x in argv:
        if skip or x.startswith("--date="):
            skip = False
            continue
        if x == "--date":
            skip = True
            continue
        shown.append(shlex.quote(x))
    return " ".join(["python3", script] + shown)


def page_date(date):
    """date (--date) or today's, UTC, YYYY-MM-DD."""
    return date or datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")


# ---------------------------------------------------------------- campaigns

def run(a, name, defn, prog, draw=True):
    """Run (or resume) one campaign into a.out/name (prog names the study in the progress
    line; draw=False writes summary.md without figures); its stats."""
    from . import runner

    d = os.path.join(a.out, name)
    print("%s: %s -> %s" % (prog, defn["name"], d), flush=True)
    stats = runner.run_campaign(defn, d, workers=a.workers, scheduler=a.scheduler,
                                exe=a.exe, progress=True, report=draw)
    if not draw or not os.path.exists(os.path.join(d, "summary.md")):
        report.write_outputs(d, stats, draw=draw)
    return stats


def load_stats(out, name, show=None):
    """(stats, None) of out/name/stats.json, or (None, why not); show(path) is the path
    as the reason names it (default the path itself)."""
    path = os.path.join(out, name, "stats.json")
    shown = path if show is None else show(path)
    try:
        with open(path, encoding="utf-8") as fh:
            return json.load(fh), None
    except OSError as e:
        return None, "%s: %s" % (shown, e.strerror)
    except ValueError as e:
        return None, "%s: not JSON (%s)" % (shown, e)


def shown_dir(path):
    """A directory as the page names it: relative to the repository when inside it."""
    rel = os.path.relpath(os.path.abspath(path), ROOT)
    return path if rel.startswith("..") else rel


# ---------------------------------------------------------------- files

def paste(doc, text, begin, end):
    """doc's text with the part between the markers begin and end replaced by text."""
    b, e = doc.find(begin), doc.find(end)
    if b < 0 or e < b:
        raise ValueError("no %s ... %s markers" % (begin, end))
    return doc[:b + len(begin)] + "\n" + text + doc[e:]


def write_atomic(path, text):
    """text into path (UTF-8) through path.tmp and a rename."""
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as fh:
        fh.write(text)
    os.replace(tmp, path)
