#!/usr/bin/env python3
"""MISRA C:2012 gate of the firmware (`make misra`).

Runs Debian's cppcheck with its misra addon on firmware/src/*.c (and through
them every firmware header) once per precision, with the defines the build
uses, then matches every finding against the deviation record docs/misra.md:

- a deviation ("### Rule N.M ..." or "### Dir N.M ..." section with a
  "- Scope:" line of backquoted file globs) covers every finding of that rule
  in the files its globs match;
- an open finding (a row "| N.M | `file` | count | intended fix |" of the
  table under "## Open findings") covers up to `count` findings of that rule
  (or cppcheck check id) in that file: findings known and scheduled for a fix.

Prints a summary per rule and every finding the record does not cover, and
exits 1 if there is any; 2 when cppcheck or the record cannot be used.  Paths
in the output are relative to the repository root (deterministic output).
"""
import argparse
import concurrent.futures
import fnmatch
import os
import re
import shutil
import subprocess
import sys
import tempfile
from collections import Counter, defaultdict
from dataclasses import dataclass, field

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

# One cppcheck run per precision, each on a platform the build ships it on:
# double as host-double / arm-m7 (unix64), float as arm-m4f (32-bit ARM).
# Every run names its defines (the C99 compiler's __STDC_VERSION__ among them)
# so that cppcheck checks that one configuration, not every #if combination.
CONFIGS = (
    ("double", ["__STDC_VERSION__=199901L"], ["IGI_USE_FLOAT"], "unix64"),
    ("float", ["__STDC_VERSION__=199901L", "IGI_USE_FLOAT"], [], "arm32-wchar_t4"),
)
SOURCES_DIR = "firmware/src"
INCLUDE_DIRS = ("firmware/include", "firmware/src")
TEMPLATE = "{file}\t{line}\t{column}\t{severity}\t{id}\t{message}"
MISRA_PREFIX = "misra-c2012-"


class UsageError(Exception):
    """The record or cppcheck cannot be used: message, exit status 2."""


@dataclass(frozen=True)
class Finding:
    file: str
    line: int
    column: int
    rule: str      # "15.5" for a MISRA rule or directive, else cppcheck's check id
    message: str


@dataclass
class Deviation:
    rule: str
    globs: list
    where: str     # docs/misra.md:LINE of its heading


@dataclass
class Open:
    rule: str
    file: str
    count: int
    where: str


@dataclass
class Record:
    deviations: list = field(default_factory=list)
    opens: list = field(default_factory=list)


def shown_path(path):
    """path relative to the repository root when inside it, else as given."""
    rel = os.path.relpath(os.path.abspath(path), ROOT)
    return path if rel.startswith("..") else rel


def parse_record(path):
    """The deviations and open findings of docs/misra.md (UsageError naming FILE:LINE)."""
    rel = shown_path(path)
    try:
        with open(path, encoding="utf-8") as fh:
            lines = fh.read().splitlines()
    except OSError as exc:
        raise UsageError(f"{rel}: cannot read the deviation record: {exc.strerror}") from None
    rec = Record()
    heading = re.compile(r"^### (?:Rule|Dir) (\d+\.\d+)\b")
    scope = re.compile(r"^- Scope: (.*)$")
    row = re.compile(r"^\|\s*([A-Za-z0-9.]+)\s*\|\s*`([^`]+)`\s*\|\s*(\S+)\s*\|(.*)\|\s*$")
    section = None
    pending = None          # a deviation heading waiting for its Scope line
    for no, text in enumerate(lines, start=1):
        where = f"{rel}:{no}"
        if text.startswith("## "):
            if pending is not None:
                raise UsageError(f"{pending.where}: deviation of {pending.rule} has no '- Scope:'")
            section = text[3:].strip().lower()
            continue
        m = heading.match(text)
        if m and section == "deviations":
            if pending is not None:
                raise UsageError(f"{pending.where}: deviation of {pending.rule} has no '- Scope:'")
            pending = Deviation(m.group(1), [], where)
            continue
        m = scope.match(text)
        if m and pending is not None:
            globs = re.findall(r"`([^`]+)`", m.group(1))
            if not globs:
                raise UsageError(f"{where}: '- Scope:' names no `file glob`")
            pending.globs = globs
            rec.deviations.append(pending)
            pending = None
            continue
        m = row.match(text)
        if m and section == "open findings":
            count = m.group(3)
            if not count.isdigit() or int(count) == 0:
                raise UsageError(f"{where}: count '{count}' is not a positive integer")
            rec.opens.append(Open(m.group(1), m.group(2), int(count), where))
    if pending is not None:
        raise UsageError(f"{pending.where}: deviation of {pending.rule} has no '- Scope:'")
    if not rec.deviations and not rec.opens:
        raise UsageError(f"{rel}: no deviation and no open finding found (wrong file?)")
    return rec


def run_cppcheck(cppcheck, name, defines, undefines, platform, sources):
    """The findings of one cppcheck run (UsageError if it fails or prints anything else)."""
    with tempfile.TemporaryDirectory(prefix=f"igi-misra-{name}-") as build_dir:
        cmd = [cppcheck, "--addon=misra", f"--cppcheck-build-dir={build_dir}",
               "--std=c99", "--language=c", f"--platform={platform}", "--quiet",
               f"--template={TEMPLATE}"]
        cmd += [f"-I{d}" for d in INCLUDE_DIRS]
        cmd += [f"-D{d}" for d in defines]
        cmd += [f"-U{u}" for u in undefines]
        cmd += sources
        proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=False)
    findings = []
    bad = []
    for text in (proc.stdout + proc.stderr).splitlines():
        parts = text.split("\t")
        if len(parts) != 6 or not parts[1].isdigit():
            if text.strip():
                bad.append(text)
            continue
        path, line, col, _sev, cid, msg = parts
        path = os.path.relpath(os.path.join(ROOT, path), ROOT)
        rule = cid[len(MISRA_PREFIX):] if cid.startswith(MISRA_PREFIX) else cid
        findings.append(Finding(path, int(line), int(col or 0), rule, msg))
    if proc.returncode != 0 or bad:
        shown = "\n  ".join(bad[:10])
        raise UsageError(f"cppcheck ({name}) exited {proc.returncode}; output not understood:"
                         f"\n  {shown}")
    return findings


def classify(findings, rec):
    """Each finding's class: 'deviated', 'open' or 'undocumented'; notes on the record."""
    cls = {}
    by_open = defaultdict(list)
    for f in findings:
        if any(d.rule == f.rule and any(fnmatch.fnmatchcase(f.file, g) for g in d.globs)
               for d in rec.deviations):
            cls[f] = "deviated"
        else:
            by_open[(f.rule, f.file)].append(f)
    notes = []
    opens = {(o.rule, o.file): o for o in rec.opens}
    for key, group in sorted(by_open.items()):
        o = opens.get(key)
        limit = o.count if o else 0
        for i, f in enumerate(sorted(group, key=lambda x: (x.line, x.column))):
            cls[f] = "open" if i < limit else "undocumented"
        if o and len(group) > o.count:
            notes.append(f"{o.where}: {key[0]} in {key[1]}: {len(group)} findings,"
                         f" the record allows {o.count}")
    for key, o in sorted(opens.items()):
        n = len(by_open.get(key, []))
        if n < o.count:
            notes.append(f"{o.where}: {key[0]} in {key[1]}: {n} findings now, the record"
                         f" says {o.count} (lower it)")
    for d in rec.deviations:
        if not any(cls.get(f) == "deviated" and f.rule == d.rule
                   and any(fnmatch.fnmatchcase(f.file, g) for g in d.globs) for f in findings):
            notes.append(f"{d.where}: deviation of {d.rule} matches no finding")
    return cls, notes


def rule_key(rule):
    """Sort MISRA rules numerically, cppcheck check ids after them."""
    m = re.fullmatch(r"(\d+)\.(\d+)", rule)
    return (0, int(m.group(1)), int(m.group(2)), "") if m else (1, 0, 0, rule)


def report(findings, cls, notes, configs_of, out):
    """The summary per rule, then the undocumented findings; returns their number."""
    per_rule = defaultdict(Counter)
    for f in findings:
        per_rule[f.rule][cls[f]] += 1
    out.write(f"{'rule':<26}{'total':>7}{'deviated':>10}{'open':>7}{'undocumented':>14}\n")
    tot = Counter()
    for rule in sorted(per_rule, key=rule_key):
        c = per_rule[rule]
        n = sum(c.values())
        tot.update(c)
        out.write(f"{rule:<26}{n:>7}{c['deviated']:>10}{c['open']:>7}{c['undocumented']:>14}\n")
    out.write(f"{'all':<26}{sum(tot.values()):>7}{tot['deviated']:>10}{tot['open']:>7}"
              f"{tot['undocumented']:>14}\n")
    for n in notes:
        out.write(f"note: {n}\n")
    undoc = sorted((f for f in findings if cls[f] == "undocumented"),
                   key=lambda f: (f.file, f.line, f.column, rule_key(f.rule)))
    for f in undoc:
        label = f"Rule {f.rule}" if rule_key(f.rule)[0] == 0 else f.rule
        where = ",".join(configs_of[f])
        out.write(f"{f.file}:{f.line}:{f.column}: undocumented: {label} ({where})"
                  f"{'' if f.message.startswith('misra violation') else ': ' + f.message}\n")
    return len(undoc)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cppcheck", default="cppcheck", help="cppcheck executable")
    ap.add_argument("--record", default=os.path.join(ROOT, "docs", "misra.md"),
                    help="the deviation record (default docs/misra.md)")
    ap.add_argument("--jobs", type=int, default=2, help="cppcheck runs at once (default 2)")
    args = ap.parse_args(argv)
    try:
        if shutil.which(args.cppcheck) is None:
            raise UsageError(f"{args.cppcheck} not found (apt-get install cppcheck)")
        rec = parse_record(args.record)
        src = os.path.join(ROOT, SOURCES_DIR)
        sources = sorted(f"{SOURCES_DIR}/{n}" for n in os.listdir(src) if n.endswith(".c"))
        configs_of = defaultdict(list)
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            runs = [(c[0], pool.submit(run_cppcheck, args.cppcheck, *c, sources))
                    for c in CONFIGS]
            for name, fut in runs:
                for f in fut.result():
                    if name not in configs_of[f]:
                        configs_of[f].append(name)
    except UsageError as exc:
        sys.stderr.write(f"misra: {exc}\n")
        return 2
    findings = sorted(configs_of, key=lambda f: (f.file, f.line, f.column, rule_key(f.rule)))
    cls, notes = classify(findings, rec)
    ver = subprocess.run([args.cppcheck, "--version"], capture_output=True, text=True,
                         check=False).stdout.strip()
    sys.stdout.write(f"misra: {ver}, misra addon; {len(sources)} sources of {SOURCES_DIR},"
                     f" configurations {', '.join(c[0] for c in CONFIGS)}\n")
    n = report(findings, cls, notes, configs_of, sys.stdout)
    if n:
        rec_rel = shown_path(args.record)
        sys.stdout.write(f"misra: {n} finding(s) not in the record ({rec_rel}):"
                         " fix them or record them\n")
        return 1
    sys.stdout.write("misra: every finding is in the record\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
