#!/usr/bin/env python3
"""Static analysis gate (`make analyze`): gcc -fanalyzer, clang, cppcheck.

gcc: every C file of firmware/src, stream/src, firmware/target/replay and
host_sim is compiled once per precision with the exact command of the build
(the compile database of build/host-double and build/host-float) plus
-fanalyzer, its object to /dev/null.  clang: the same files and commands
with clang instead of gcc, once with --analyze (the core, unix, deadcode and
security checkers) and once through clang-tidy with the checks of
tools/analyze/clang-tidy.yaml.  cppcheck: the same directories, one run
per precision, with --enable=warning,style,performance,portability and
--inline-suppr; then unusedFunction, a whole-program check, over those
directories together with their users (tests, examples, benchmarks), reported
for the analysed directories only.

Prints the tool versions, the count of findings per tool and configuration,
every finding, and exits 1 if there is any; 2 when a tool cannot be used.
A false positive is restructured so the tool can see it, or suppressed at its
line with the reason (docs/verification.md); clang --analyze has no line
suppression, so its false positives are restructured.
"""
import argparse
import concurrent.futures
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

# The analysed code, relative to ROOT: the firmware and the host code.
DIRS = ("firmware/src", "stream/src", "firmware/target/replay", "host_sim")
PRESETS = (("double", "build/host-double"), ("float", "build/host-float"))

# cppcheck per precision, on the platform the build ships it on (as make misra).
CPPCHECK_CONFIGS = (
    ("double", ["__STDC_VERSION__=199901L"], ["IGI_USE_FLOAT"], "unix64"),
    ("float", ["__STDC_VERSION__=199901L", "IGI_USE_FLOAT"], [], "arm32-wchar_t4"),
)
INCLUDE_DIRS = ("firmware/include", "firmware/src", "stream/include", "host_sim",
                "firmware/target/replay")
CHECKS = "warning,style,performance,portability"
# variableScope is off: the code declares its variables at the top of the
# block on purpose (one place to see a function's state); not a defect.
SUPPRESS = ("variableScope",)
# The users of the analysed code, for unusedFunction (the public API is used
# by them, not by the library itself).  bench/legacy is the frozen 0.2.0.
USER_DIRS = ("tests", "examples", "bench")
USER_SKIP = ("tests/unity/", "bench/legacy/")
TEMPLATE = "{file}\t{line}\t{column}\t{severity}\t{id}\t{message}"
CLANG_CHECKERS = "core,unix,deadcode,security"
TIDY_CONFIG = "tools/analyze/clang-tidy.yaml"
# gcc's analyzer pragmas name warning groups clang does not know.
CLANG_EXTRA = ("-Wno-unknown-warning-option",)
CLANG_DIAG = re.compile(r"^(?P<file>[^:\s][^:]*):(?P<line>\d+):(?P<col>\d+): "
                        r"(?P<sev>warning|error): (?P<msg>.*) \[(?P<id>[^\]]+)\]$")
GCC_DIAG = re.compile(r"^(?P<file>[^:\s][^:]*):(?P<line>\d+):(?P<col>\d+): warning: "
                      r"(?P<msg>.*) \[(?P<id>-Wanalyzer-[a-z0-9-]+)\]$")


class UsageError(Exception):
    """A tool cannot be used: message, exit status 2."""


def rel(path):
    return os.path.relpath(os.path.join(ROOT, path), ROOT)


def in_scope(path):
    r = rel(path)
    return r.endswith(".c") and any(r.startswith(d + "/") for d in DIRS)


def compile_commands(build):
    """(file, (directory, argv without -o and -Werror)) of every analysed file
    in BUILD's compile database."""
    db = os.path.join(ROOT, build, "compile_commands.json")
    try:
        with open(db, encoding="utf-8") as fh:
            entries = json.load(fh)
    except OSError as exc:
        raise UsageError(f"{rel(db)}: {exc.strerror} (configure the preset first)") from None
    seen = {}
    for e in entries:
        if not in_scope(e["file"]) or e["file"] in seen:
            continue
        argv = e.get("arguments") or shlex.split(e["command"])
        out = []
        skip = False
        for a in argv:
            if skip:
                skip = False
                continue
            if a == "-o":
                skip = True
                continue
            if a == "-Werror":     # the analyzer's reports stay warnings, counted here
                continue
            out.append(a)
        seen[e["file"]] = (e["directory"], out)
    return sorted(seen.items())


def gcc_commands(build):
    """(file, argv) of every analysed file: its build command plus -fanalyzer."""
    return [(f, (cwd, argv + ["-fanalyzer", "-fdiagnostics-path-format=none",
                              "-fno-diagnostics-show-caret", "-o", os.devnull]))
            for f, (cwd, argv) in compile_commands(build)]


def clang_commands(build, clang):
    """(file, argv) of every analysed file: its build command with CLANG as
    the compiler, plus --analyze with CLANG_CHECKERS."""
    return [(f, (cwd, [clang] + argv[1:] + list(CLANG_EXTRA)
                 + ["--analyze", "-Xclang", f"-analyzer-checker={CLANG_CHECKERS}",
                    "-fno-caret-diagnostics", "-o", os.devnull]))
            for f, (cwd, argv) in compile_commands(build)]


def clang_findings(path, proc, tool):
    """The findings in a clang or clang-tidy run's output; UsageError when the
    tool failed without one."""
    found = []
    for text in (proc.stdout + proc.stderr).splitlines():
        m = CLANG_DIAG.match(text)
        if m:
            found.append(f"{rel(m['file'])}:{m['line']}:{m['col']}: {m['id']}: {m['msg']}")
    if proc.returncode != 0 and not found:
        raise UsageError(f"{tool} failed on {rel(path)}:\n{(proc.stdout + proc.stderr)[-2000:]}")
    return found


def run_clang(item):
    path, (cwd, argv) = item
    proc = subprocess.run(argv, cwd=cwd, capture_output=True, text=True, check=False)
    return clang_findings(path, proc, "clang --analyze")


def run_tidy(item):
    """clang-tidy on one file with its own command (from BUILD's database)."""
    path, (tidy, build) = item
    config = os.path.join(ROOT, TIDY_CONFIG)
    argv = [tidy, "-p", os.path.join(ROOT, build), f"--config-file={config}", "--quiet"]
    argv += [f"--extra-arg={a}" for a in CLANG_EXTRA] + [path]
    proc = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True, check=False)
    return clang_findings(path, proc, "clang-tidy")


def run_gcc(item):
    path, (cwd, argv) = item
    proc = subprocess.run(argv, cwd=cwd, capture_output=True, text=True, check=False)
    found = []
    for text in proc.stderr.splitlines():
        m = GCC_DIAG.match(text)
        if m:
            found.append(f"{rel(m['file'])}:{m['line']}:{m['col']}: {m['id'][2:]}: {m['msg']}")
    if proc.returncode != 0 and not found:
        raise UsageError(f"gcc failed on {rel(path)}:\n{proc.stderr[-2000:]}")
    return found


def cppcheck_sources():
    out = []
    for d in DIRS:
        out += sorted(f"{d}/{n}" for n in os.listdir(os.path.join(ROOT, d)) if n.endswith(".c"))
    return out


def user_sources():
    out = []
    for d in USER_DIRS:
        for top, dirs, files in os.walk(os.path.join(ROOT, d)):
            dirs.sort()
            for n in sorted(files):
                r = rel(os.path.join(top, n))
                if n.endswith(".c") and not r.startswith(USER_SKIP):
                    out.append(r)
    return out


def run_cppcheck(cppcheck, name, defines, undefines, platform, sources, enable):
    """Findings of one run; for unusedFunction only those ids, in the analysed dirs."""
    unused = enable == "unusedFunction"
    with tempfile.TemporaryDirectory(prefix=f"igi-analyze-{name}-") as build_dir:
        cmd = [cppcheck, f"--enable={enable}", "--inline-suppr", "--error-exitcode=0",
               "--std=c99", "--language=c",
               f"--platform={platform}", "--quiet", f"--template={TEMPLATE}"]
        if not unused:
            cmd.append(f"--cppcheck-build-dir={build_dir}")
        cmd += [f"--suppress={s}" for s in SUPPRESS]
        cmd += [f"-I{d}" for d in INCLUDE_DIRS]
        cmd += [f"-D{d}" for d in defines]
        cmd += [f"-U{u}" for u in undefines]
        cmd += sources
        proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=False)
    found, bad = [], []
    for text in (proc.stdout + proc.stderr).splitlines():
        parts = text.split("\t")
        if len(parts) != 6 or not parts[1].isdigit():
            if text.strip():
                bad.append(text)
            continue
        path, line, col, _sev, cid, msg = parts
        if cid == "missingIncludeSystem":
            continue
        if unused and (cid != "unusedFunction" or not in_scope(path)):
            continue    # the users' own findings are not this gate's
        found.append(f"{rel(path)}:{line}:{col}: {cid}: {msg}")
    if proc.returncode != 0 or bad:
        raise UsageError(f"cppcheck ({name}) exited {proc.returncode}:\n  " + "\n  ".join(bad[:10]))
    return found


def suppressions():
    """(gcc pragmas, cppcheck comments, NOLINT comments) suppressing a finding
    in the analysed code."""
    gcc = cpp = tidy = 0
    for d in DIRS:
        for n in sorted(os.listdir(os.path.join(ROOT, d))):
            if n.endswith((".c", ".h")):
                with open(os.path.join(ROOT, d, n), encoding="utf-8") as fh:
                    text = fh.read()
                gcc += len(re.findall(r'#pragma GCC diagnostic ignored "-Wanalyzer-', text))
                cpp += len(re.findall(r"cppcheck-suppress ", text))
                tidy += len(re.findall(r"NOLINT(?:NEXTLINE)?\(", text))
    return gcc, cpp, tidy


def version(argv):
    return subprocess.run(argv, capture_output=True, text=True, check=False).stdout.splitlines()[0]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", choices=("gcc", "clang", "cppcheck"),
                    help="run one tool (clang: --analyze and clang-tidy)")
    ap.add_argument("--gcc-only", action="store_const", const="gcc", dest="only")
    ap.add_argument("--cppcheck-only", action="store_const", const="cppcheck", dest="only")
    ap.add_argument("--cppcheck", default="cppcheck")
    ap.add_argument("--clang", default="clang")
    ap.add_argument("--clang-tidy", default="clang-tidy")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args(argv)
    results = []   # (tool, config, files, findings)
    t0 = time.monotonic()
    spent = {}   # tool -> wall seconds
    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            if args.only in (None, "gcc"):
                gcc_ver = None
                for name, build in PRESETS:
                    items = gcc_commands(build)
                    gcc_ver = gcc_ver or version([items[0][1][1][0], "--version"])
                    found = [f for r in pool.map(run_gcc, items) for f in r]
                    results.append((f"gcc -fanalyzer ({gcc_ver})", name, len(items), found))
                spent["gcc"] = time.monotonic() - t0
            if args.only in (None, "clang"):
                t1 = time.monotonic()
                for tool in (args.clang, args.clang_tidy):
                    if shutil.which(tool) is None:
                        raise UsageError(f"{tool} not found (apt-get install clang clang-tidy)")
                clang_ver = version([args.clang, "--version"])
                tidy_ver = [t.strip() for t in subprocess.run(
                    [args.clang_tidy, "--version"], capture_output=True, text=True,
                    check=False).stdout.splitlines() if "version" in t][0]
                for name, build in PRESETS:
                    items = clang_commands(build, args.clang)
                    found = [f for r in pool.map(run_clang, items) for f in r]
                    results.append((f"clang --analyze -analyzer-checker={CLANG_CHECKERS}"
                                    f" ({clang_ver})", name, len(items), found))
                    items = [(f, (args.clang_tidy, build)) for f, _ in compile_commands(build)]
                    found = [f for r in pool.map(run_tidy, items) for f in r]
                    results.append((f"clang-tidy ({tidy_ver}, {TIDY_CONFIG})", name,
                                    len(items), found))
                spent["clang"] = time.monotonic() - t1
            if args.only in (None, "cppcheck"):
                t1 = time.monotonic()
                if shutil.which(args.cppcheck) is None:
                    raise UsageError(f"{args.cppcheck} not found (apt-get install cppcheck)")
                ver = version([args.cppcheck, "--version"])
                sources = cppcheck_sources()
                futs = [(f"{ver} --enable={CHECKS}", c[0], len(sources),
                         pool.submit(run_cppcheck, args.cppcheck, *c, sources, CHECKS))
                        for c in CPPCHECK_CONFIGS]
                users = sources + user_sources()
                futs += [(f"{ver} --enable=unusedFunction", c[0], len(users),
                          pool.submit(run_cppcheck, args.cppcheck, *c, users, "unusedFunction"))
                         for c in CPPCHECK_CONFIGS]
                for tool, name, n, fut in futs:
                    results.append((tool, name, n, fut.result()))
                spent["cppcheck"] = time.monotonic() - t1
    except UsageError as exc:
        sys.stderr.write(f"analyze: {exc}\n")
        return 2
    total = 0
    sys.stdout.write(f"analyze: {len(results)} runs in {time.monotonic() - t0:.0f} s ("
                     + ", ".join(f"{k} {v:.0f} s" for k, v in spent.items()) + ")\n")
    for tool, name, n, found in results:
        sys.stdout.write(f"analyze: {tool}, {name}: {n} files, {len(found)} finding(s)\n")
        for f in sorted(set(found)):
            sys.stdout.write(f"  {f}\n")
        total += len(found)
    gcc_n, cpp_n, tidy_n = suppressions()
    sys.stdout.write(f"analyze: suppressed at their lines, each with its reason: {gcc_n} gcc"
                     f" analyzer region(s), {cpp_n} cppcheck finding(s), {tidy_n} clang-tidy"
                     f" finding(s); cppcheck checks off: {', '.join(SUPPRESS)}\n")
    if total:
        sys.stdout.write(f"analyze: {total} finding(s): fix them, or suppress each at its line"
                         " with the reason (docs/verification.md)\n")
        return 1
    sys.stdout.write("analyze: no finding\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
