"""Footprint, stack and instruction report of the firmware filter on the target.

Builds and runs nothing.  Per arm preset it reads what the build and the
target replay (`make target-run`) left behind:

  flash / RAM   link maps of the footprint ELFs (tests/target_link): the kept
                (--gc-sections) input sections of libigi_firmware.a, plus the
                toolchain library members the firmware library needs, found by
                closing its undefined symbols over `nm -A` of those archives;
                cross-checked with `arm-none-eabi-size` (archive and ELFs).
  stack         worst case of each public call: frames from -fstack-usage (.su)
                and edges from -fcallgraph-info=su (.ci) of the library,
                toolchain functions (sqrtf, memcpy, ...) from their disassembly
                (push / vpush / sub sp); the same bound recomputed from the
                linked ELF's disassembly alone; and the depth measured by stack
                painting on the target (target_<D>.txt).
  instructions  counts_<D>.csv of the target replay (qemu -icount shift=0 and
                the FPGA counter vernier, insn_counter.h), per 5-s cycle: the
                accumulation between updates, the time update, the 8 scalar
                updates and (design D) the baro update; median over the cycles
                that have 8 GPS measurements.
  host/target   compare_<preset>.json from tools/target_run.py.
  cycles        <preset>-trace/trace.json from tools/target_trace.py (the
                executed-instruction trace of the first cycles of each filter
                and the Cortex-M4 cycle model, igi/target/trace.py): per run
                the medians of instructions, estimated cycles and flops per
                part, and the trace's check against the -icount counts.

    python3 tools/target_report.py --preset arm-m4f=build/arm-m4f \\
        [--preset arm-m7=build/arm-m7] [--replay-root build/out/target] \\
        [--json build/out/target_report.json]

The first preset is the primary one: its figures are repeated at the top
level of the JSON under "designs".
"""

import argparse
import csv
import glob
import json
import os
import re
import statistics
import subprocess
import sys

from igi.stream import LINEARIZATIONS

DESIGNS = "ABCD"
# The calls a flight makes (igi_filter_init and igi_filter_default_config are
# macros: their functions are the _abi ones), the checks of its inputs, the
# raw measurement entries with their prediction helpers and the closed loop.
FLIGHT_API = ["igi_filter_default_config_abi", "igi_filter_config_check_abi",
              "igi_filter_init_abi", "igi_filter_nav_check_abi", "igi_filter_ins_check_abi",
              "igi_filter_ins_sample", "igi_filter_time_update", "igi_filter_pseudorange",
              "igi_filter_range_rate", "igi_filter_pseudorange_raw",
              "igi_filter_range_rate_raw", "igi_gps_ecef_from_geodetic",
              "igi_gps_predict_range", "igi_gps_predict_range_rate", "igi_filter_feedback",
              "igi_filter_get_estimate", "igi_filter_baro_altitude"]
MEASURED_API = ["igi_filter_init", "igi_filter_ins_sample", "igi_filter_time_update",
                "igi_filter_pseudorange", "igi_filter_range_rate", "igi_filter_get_estimate",
                "igi_filter_baro_altitude"]
GOALS = dict(filter_struct_bytes=4096, flash_bytes=24 * 1024, stack_per_call_bytes=1024,
             tu_and_updates_instructions=60000)


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


# ---- link maps -------------------------------------------------------------

SEC_RE = re.compile(r"^ (\.[^\s]+|COMMON)\s*$")
SEC_LINE_RE = re.compile(r"^ (\.[^\s]+|COMMON)\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(.+)$")
ADDR_LINE_RE = re.compile(r"^\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(.+)$")


def parse_map(path):
    """Kept input sections: list of (section, size, file) after --gc-sections."""
    out = []
    with open(path) as f:
        lines = f.read().split("\n")
    try:
        start = next(i for i, ln in enumerate(lines)
                     if ln.startswith("Linker script and memory map"))
    except StopIteration:
        raise ValueError(f"{path}: not a GNU ld map") from None
    pending = None
    for ln in lines[start:]:
        m = SEC_LINE_RE.match(ln)
        if m:
            out.append((m.group(1), int(m.group(3), 16), m.group(4).strip()))
            pending = None
            continue
        m = SEC_RE.match(ln)
        if m:
            pending = m.group(1)
            continue
        if pending:
            m = ADDR_LINE_RE.match(ln)
            if m and not m.group(3).strip().startswith(("*", "0x")):
                out.append((pending, int(m.group(2), 16), m.group(3).strip()))
            pending = None
    return [s for s in out if s[1] > 0]


def section_kind(name):
    if name.startswith((".text", ".rodata", ".glue", ".vfp11", ".v4_bx", ".iplt")):
        return "flash"
    if name.startswith(".data"):
        return "data"
    if name.startswith((".bss", "COMMON")):
        return "bss"
    return "other"


MEMBER_RE = re.compile(r"^(.*\.a)\((.*)\)$")


def split_member(fname):
    m = MEMBER_RE.match(fname)
    return (m.group(1), m.group(2)) if m else (fname, None)


class ArchiveSymbols:
    """Defined / undefined symbols per archive member (nm -A), cached."""

    def __init__(self, nm):
        self.nm = nm
        self.cache = {}

    def members(self, archive):
        if archive not in self.cache:
            table = {}
            text = subprocess.run([self.nm, "-A", archive], capture_output=True, text=True).stdout
            for ln in text.split("\n"):
                # "archive:member:00000000 T sym" or "archive:member:         U sym"
                parts = ln.split()
                if len(parts) < 3 or ":" not in parts[0]:
                    continue
                fields = parts[0].split(":")
                mem = fields[1] if len(fields) > 2 else fields[0]
                typ, sym = parts[-2], parts[-1]
                d = table.setdefault(mem, dict(defined=set(), undefined=set()))
                if typ == "U":
                    d["undefined"].add(sym)
                elif typ.upper() in ("T", "D", "B", "R", "W", "V", "C", "A", "I"):
                    d["defined"].add(sym)
            self.cache[archive] = table
        return self.cache[archive]


def footprint(map_path, lib_archive_name, nm, syms):
    """Flash/RAM of the library in one linked ELF (see module docstring)."""
    secs = parse_map(map_path)
    lib = [s for s in secs if split_member(s[2])[0].endswith(lib_archive_name)]
    lib_members = {split_member(s[2])[1] for s in lib}
    # the library's external references, from its kept members
    lib_arch = next((split_member(s[2])[0] for s in lib), None)
    need = set()
    defined_in_lib = set()
    if lib_arch:
        map_dir = os.path.dirname(os.path.abspath(map_path))
        arch_path = os.path.normpath(os.path.join(map_dir, lib_arch))
        table = syms.members(arch_path)
        for m in lib_members:
            need |= table.get(m, dict(undefined=set()))["undefined"]
        for d in table.values():
            defined_in_lib |= d["defined"]
    need -= defined_in_lib
    # toolchain members kept in the ELF
    tool = {}
    for s in secs:
        arch, mem = split_member(s[2])
        if mem is None or arch.endswith(lib_archive_name):
            continue
        tool.setdefault((arch, mem), []).append(s)
    closure = set()
    frontier = set(need)
    seen_syms = set()
    while frontier:
        sym = frontier.pop()
        seen_syms.add(sym)
        for (arch, mem) in tool:
            d = syms.members(arch).get(mem)
            if d and sym in d["defined"] and (arch, mem) not in closure:
                closure.add((arch, mem))
                frontier |= d["undefined"] - seen_syms
    res = dict(lib_text_rodata=0, lib_data=0, lib_bss=0, lib_other=0,
               tool_text_rodata=0, tool_data=0, tool_bss=0, tool_members=[])
    for s in lib:
        k = section_kind(s[0])
        key = {"flash": "lib_text_rodata", "data": "lib_data", "bss": "lib_bss"}.get(k, "lib_other")
        res[key] += s[1]
    for key in sorted(closure):
        size = dict(flash=0, data=0, bss=0, other=0)
        for s in tool[key]:
            size[section_kind(s[0])] += s[1]
        res["tool_text_rodata"] += size["flash"]
        res["tool_data"] += size["data"]
        res["tool_bss"] += size["bss"]
        res["tool_members"].append(dict(member=f"{os.path.basename(key[0])}({key[1]})",
                                        text_rodata=size["flash"], data=size["data"],
                                        bss=size["bss"]))
    res["external_symbols"] = sorted(need)
    res["flash_bytes"] = res["lib_text_rodata"] + res["tool_text_rodata"]
    res["ram_bytes"] = res["lib_data"] + res["lib_bss"] + res["tool_data"] + res["tool_bss"]
    res["flash_data_image_bytes"] = res["lib_data"] + res["tool_data"]
    return res


def size_berkeley(size_tool, path, total=False):
    args = [size_tool] + (["-t"] if total else []) + [path]
    lines = [ln.split() for ln in run(args).strip().split("\n")[1:]]
    if total:
        lines = [ln for ln in lines if "(TOTALS)" in ln]
    t, d, b = (int(x) for x in lines[-1][:3])
    return dict(text=t, data=d, bss=b)


# ---- stack -----------------------------------------------------------------

CI_NODE_RE = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"(.*)\}')
CI_EDGE_RE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
SU_RE = re.compile(r"^(.*):(\d+):(\d+):(\S+)\s+(\d+)\s+(\S+)$")


def parse_callgraph(obj_dir):
    """Frames and edges of the library from its .su and .ci files."""
    frames, quals, edges, externals = {}, {}, {}, set()
    ci_files = sorted(glob.glob(os.path.join(obj_dir, "**", "*.ci"), recursive=True))
    for ci in ci_files:
        with open(ci) as f:
            for ln in f:
                m = CI_NODE_RE.search(ln)
                if m:
                    title, label, rest = m.groups()
                    fm = re.search(r"\\n(\d+) bytes \(([^)]*)\)", label)
                    if fm:
                        frames[title] = int(fm.group(1))
                        quals[title] = fm.group(2)
                    elif "ellipse" in rest:
                        externals.add(title)
                    continue
                m = CI_EDGE_RE.search(ln)
                if m:
                    edges.setdefault(m.group(1), []).append(m.group(2))
    return frames, quals, edges, externals, len(ci_files)


OBJ_FUNC_RE = re.compile(r"^([0-9a-f]+) <([^>]+)>:$")
OBJ_INSN_RE = re.compile(r"^\s*([0-9a-f]+):\s+(\S+)(?:\s+(.*))?$")


def reglist_count(s):
    regs = 0
    for part in s.strip("{} ").split(","):
        part = part.strip()
        if "-" in part:
            a, b = part.split("-")
            regs += int(re.sub(r"\D", "", b)) - int(re.sub(r"\D", "", a)) + 1
        elif part:
            regs += 1
    return regs


def parse_objdump(objdump, elf):
    """Per function of a linked ELF: frame bytes (every SP decrement), direct
    callees (bl/blx/b to another function) and indirect branches."""
    text = run([objdump, "-d", "--no-show-raw-insn", elf])
    funcs = {}
    cur = None
    for ln in text.split("\n"):
        m = OBJ_FUNC_RE.match(ln)
        if m:
            cur = m.group(2)
            funcs[cur] = dict(frame=0, calls=set(), indirect=[])
            continue
        if cur is None:
            continue
        m = OBJ_INSN_RE.match(ln)
        if not m:
            continue
        op, args = m.group(2), (m.group(3) or "")
        args = args.split(";")[0].strip()
        f = funcs[cur]
        opb = op.split(".")[0]
        if opb == "push" or (opb == "stmdb" and args.startswith("sp!")):
            f["frame"] += 4 * reglist_count(args[args.index("{"):])
        elif opb == "vpush" or (opb == "vstmdb" and args.startswith("sp!")):
            lst = args[args.index("{"):]
            f["frame"] += (8 if "d" in lst else 4) * reglist_count(lst)
        elif opb in ("sub", "subw") and re.match(r"sp,\s*(sp,\s*)?#", args):
            f["frame"] += int(re.search(r"#(\d+)", args).group(1))
        elif opb in ("str", "strd") and re.search(r"\[sp, #-(\d+)\]!", args):
            f["frame"] += int(re.search(r"\[sp, #-(\d+)\]!", args).group(1))
        if opb in ("bl", "blx", "b") and "<" in args:
            tgt = re.search(r"<([^>+]+)(\+0x[0-9a-f]+)?>", args)
            if tgt and tgt.group(1) != cur and not tgt.group(2):
                f["calls"].add(tgt.group(1))
        elif opb in ("blx", "bx") and re.match(r"^r\d+$|^ip$", args):
            f["indirect"].append(f"{op} {args}")
        elif opb in ("bx",) and args != "lr":
            f["indirect"].append(f"{op} {args}")
    return funcs


def worst_depth(entry, frame_of, callees_of, extra_frame=None):
    """Worst-case stack depth from entry (frame + deepest callee chain).
    Returns (bytes, path, unknown functions, recursion cycles)."""
    memo, unknown, cycles = {}, set(), []

    def visit(fn, stack):
        if fn in stack:
            cycles.append(stack[stack.index(fn):] + [fn])
            return 0, [fn]
        if fn in memo:
            return memo[fn]
        fr = frame_of(fn)
        if fr is None:
            unknown.add(fn)
            fr = 0
        best, best_path = 0, []
        for c in callees_of(fn):
            d, p = visit(c, stack + [fn])
            if d > best:
                best, best_path = d, p
        memo[fn] = (fr + best, [fn] + best_path)
        return memo[fn]

    d, p = visit(entry, [])
    return d, p, sorted(unknown), cycles


def stack_analysis(obj_dir, elf, objdump):
    frames, quals, edges, externals, n_ci = parse_callgraph(obj_dir)
    dis = parse_objdump(objdump, elf)
    # name lookup for .ci titles: statics are "file:name"
    def ci_frame(fn):
        if fn in frames:
            return frames[fn]
        base = fn.split(":")[-1]
        if base in dis:  # toolchain function: from its disassembly
            return dis[base]["frame"]
        return None

    def ci_callees(fn):
        if fn in frames:
            return edges.get(fn, [])
        base = fn.split(":")[-1]
        return sorted(dis[base]["calls"]) if base in dis else []

    def od_frame(fn):
        return dis[fn]["frame"] if fn in dis else None

    def od_callees(fn):
        return sorted(dis[fn]["calls"]) if fn in dis else []

    dynamic = sorted(f for f, q in quals.items() if q != "static")
    indirect_ci = sorted({s for s, ts in edges.items() for t in ts if "indirect" in t})
    lib_funcs = {f.split(":")[-1] for f in frames}
    indirect_od = {f: dis[f]["indirect"] for f in lib_funcs if f in dis and dis[f]["indirect"]}
    out = dict(ci_files=n_ci, dynamic_frames=dynamic, indirect_calls_ci=indirect_ci,
               indirect_branches_objdump=indirect_od, calls={})
    lib_api = {f for f in frames if f.startswith(("igi_filter_", "igi_ud_", "igi_gps_"))
               and ":" not in f}
    for api in sorted(set(FLIGHT_API) | lib_api | {"igi_status_name"}):
        if api not in frames:
            continue
        d1, p1, unk1, cyc1 = worst_depth(api, ci_frame, ci_callees)
        d2, p2, unk2, cyc2 = (worst_depth(api, od_frame, od_callees) if api in dis
                              else (None, [], [], []))
        out["calls"][api] = dict(
            static_bytes=d1, path=[p.split(":")[-1] for p in p1], unresolved=unk1,
            recursion=[" -> ".join(c) for c in cyc1 + cyc2],
            objdump_bytes=d2, objdump_path=p2, objdump_unresolved=unk2)
    return out


# ---- instructions ------------------------------------------------------------

def instruction_stats(counts_csv):
    with open(counts_csv) as f:
        rows = list(csv.DictReader(f))
    full = [r for r in rows if int(r["n_meas"]) == 8]
    jam = [r for r in rows if int(r["n_meas"]) == 0]

    def med(xs):
        return int(statistics.median(xs)) if xs else None

    def mx(xs):
        return max(xs) if xs else None

    acc = [int(r["ins_insns"]) for r in full]
    tu = [int(r["tu_insns"]) for r in full]
    upd = [sum(int(r[f"m{i}"]) for i in range(1, 9)) for r in full]
    pr, prr = [], []
    for r in full:
        bits = int(r["prr_bits"])
        for i in range(8):
            (prr if bits >> i & 1 else pr).append(int(r[f"m{i + 1}"]))
    # the baro update (design D; 0 for the others and in older counts files)
    baro = [int(r.get("baro_insns") or 0) for r in full]
    upd = [u + b for u, b in zip(upd, baro, strict=True)]
    n_ins = [int(r["n_ins"]) for r in full]
    per_step = [int(r["ins_insns"]) / int(r["n_ins"]) for r in rows if int(r["n_ins"])]
    tot = [a + b + c for a, b, c in zip(acc, tu, upd, strict=True)]
    return dict(
        cycles=len(rows), cycles_with_8_measurements=len(full),
        cycles_without_measurements=len(jam),
        ins_steps_per_cycle=med(n_ins),
        instructions_accumulation=med(acc), instructions_accumulation_max=mx(acc),
        instructions_per_ins_step=int(statistics.median(per_step)) if per_step else None,
        instructions_time_update=med(tu), instructions_time_update_max=mx(tu),
        instructions_scalar_updates=med(upd), instructions_scalar_updates_max=mx(upd),
        instructions_pseudorange=med(pr), instructions_range_rate=med(prr),
        instructions_baro=med([b for b in baro if b]) if any(baro) else None,
        instructions_tu_and_updates=med([a + b for a, b in zip(tu, upd, strict=True)]),
        instructions_tu_and_updates_max=mx([a + b for a, b in zip(tu, upd, strict=True)]),
        instructions_per_cycle=med(tot), instructions_per_cycle_max=mx(tot),
        instructions_time_update_jamming=med([int(r["tu_insns"]) for r in jam]),
        instructions_get_estimate=med([int(r["estimate_insns"]) for r in rows]))


def read_kv(path):
    out = {}
    with open(path) as f:
        for ln in f:
            if "=" in ln:
                k, v = ln.strip().split("=", 1)
                out[k] = v
    return out



# ---- report ------------------------------------------------------------------

def run_report(tag, d, rdir, fp, stack, cmp):
    """Figures of one replayed filter (design d, one linearization)."""
    r = dict()
    kvp = os.path.join(rdir, f"target_{tag}.txt")
    kv = read_kv(kvp) if os.path.exists(kvp) else {}
    cp = os.path.join(rdir, f"counts_{tag}.csv")
    if not kv and tag not in cmp and not os.path.exists(cp):
        return None
    if kv:
        r["platform"] = kv.get("platform")
        r["real_bytes"] = int(kv["real_bytes"])
        r["filter_struct_bytes"] = int(kv["sizeof_igi_filter"])
        # The caller-owned scratch (igi_filter_scratch, given to igi_filter_init);
        # filters that never run concurrently may share one.
        r["workspace_bytes"] = int(kv.get("sizeof_igi_filter_scratch",
                                          kv["sizeof_igi_ud_work"]))
        r["workspace_inside_filter_struct"] = "sizeof_igi_filter_scratch" not in kv
        r["config_bytes"] = int(kv["sizeof_igi_filter_config"])
        r["estimate_bytes"] = int(kv["sizeof_igi_filter_estimate"])
        r["stack_measured_bytes"] = {a: kv.get(f"stack_measured.{a}") for a in MEASURED_API}
        r["call_errors"] = int(kv.get("call_errors", 0))
        r["method"] = {k: int(v) for k, v in kv.items()
                       if k.startswith(("validation_", "probe_", "empty_", "ns_per", "icount"))}
    if d in fp:
        f = fp[d]
        r["flash_bytes"] = f["flash_bytes"]
        r["ram_bytes"] = f["ram_bytes"]
        r["flash_detail"] = f
    if stack:
        calls = stack["calls"]
        flight = {a: calls[a]["static_bytes"] for a in FLIGHT_API if a in calls}
        r["stack_static_bytes"] = flight
        r["max_stack_bytes"] = max(flight.values()) if flight else None
        r["max_stack_call"] = max(flight, key=flight.get) if flight else None
    if os.path.exists(cp):
        r.update(instruction_stats(cp))
    if tag in cmp:
        c = cmp[tag]
        r["max_abs_diff_vs_host"] = c["max_abs_diff_vs_host"]
        r["max_rel_diff_vs_host"] = c["max_rel_diff_vs_host"]
        r["differing_values_vs_host"] = c["differing_values"]
        r["values_compared"] = c["all_values"]["values"]
        r["bit_identical"] = c["bit_identical"]
        r["host_platform"] = c["host_platform"]
    return r



def preset_report(name, build, replay_root, tools):
    rep = dict(build_dir=build, designs={})
    tl = os.path.join(build, "tests", "target_link")
    lib = os.path.join(build, "firmware", "libigi_firmware.a")
    obj_dir = os.path.join(build, "firmware", "CMakeFiles", "igi_firmware.dir")
    syms = ArchiveSymbols(tools["nm"])
    rep["archive_size"] = size_berkeley(tools["size"], lib, total=True)
    fp = {}
    for key in list(DESIGNS) + ["all", "raw"]:
        m = os.path.join(tl, f"footprint_{key}.elf.map")
        if os.path.exists(m):
            fp[key] = footprint(m, "libigi_firmware.a", tools["nm"], syms)
            fp[key]["elf_size"] = size_berkeley(tools["size"], m[:-4])
    base = os.path.join(tl, "footprint_base.elf")
    if os.path.exists(base):
        rep["baseline_elf_size"] = size_berkeley(tools["size"], base)
    rep["footprint_all_api"] = fp.get("all")
    # design A's flight calls with the raw measurement entries
    rep["footprint_raw_entries"] = fp.get("raw")
    elf_for_stack = os.path.join(tl, "footprint_all.elf")
    rep["stack"] = stack_analysis(obj_dir, elf_for_stack, tools["objdump"]) \
        if os.path.exists(elf_for_stack) else None
    cmp_path = os.path.join(replay_root, f"compare_{name}.json")
    cmp = json.load(open(cmp_path))["designs"] if os.path.exists(cmp_path) else {}
    rdir = os.path.join(replay_root, name)
    tpath = os.path.join(replay_root, f"{name}-trace", "trace.json")
    trace = json.load(open(tpath)) if os.path.exists(tpath) else None
    if trace:
        rep["cycle_model"] = dict(source=tpath, refill_cycles=trace["refill_cycles"],
                                  cycles_per_run=trace["cycles_per_run"],
                                  seconds=trace["seconds"])
    rep["runs"] = {}
    for d in DESIGNS:
        for lin in LINEARIZATIONS:
            tag = f"{d}-{lin}"
            r = run_report(tag, d, rdir, fp, rep["stack"], cmp)
            if r is not None and trace and tag in trace["runs"]:
                t = trace["runs"][tag]
                r["trace"] = dict(parts=t["parts"], check_vs_icount=t["check_vs_icount"],
                                  cycles_traced=t["cycles_traced"],
                                  cycles_with_8_measurements=t["cycles_with_8_measurements"],
                                  refill_cycles=t["refill_cycles"], profile=t["profile"])
            if r is not None:
                rep["runs"][tag] = r
        tags = [t for t in rep["runs"] if t.startswith(d + "-")]
        if not tags:
            continue
        # a design's figures: the report's (legacy) linearization first; the
        # host/target comparison over every linearization replayed
        r = dict(rep["runs"][tags[0]])
        r["linearization"] = tags[0].split("-", 1)[1]
        r["linearizations_replayed"] = [t.split("-", 1)[1] for t in tags]
        # each figure over the linearizations: None when one of them lacks it
        for key, combine in (("bit_identical", all), ("max_abs_diff_vs_host", max),
                             ("max_rel_diff_vs_host", max), ("differing_values_vs_host", sum),
                             ("values_compared", sum)):
            vals = [rep["runs"][t].get(key) for t in tags]
            r[key] = None if None in vals else combine(vals)
        rep["designs"][d] = r
    return rep


def fmt(v, w, unit=""):
    if v is None:
        return f"{'-':>{w}}"
    return f"{v:>{w},}{unit}" if isinstance(v, int) else f"{v:>{w}}"


def print_table(report):
    for name, rep in report["presets"].items():
        print(f"\n== {name}  (build {rep['build_dir']})")
        hdr = (f"{'run':15} {'struct':>7} {'flash':>7} {'RAM':>6} {'stack':>6} {'meas.':>6} "
               f"{'accum':>10} {'TU':>8} {'8 upd':>8} {'TU+8upd':>8} {'cycle':>10} "
               f"{'max|diff|':>9} {'bit-id':>6}")
        print(hdr)
        print("-" * len(hdr))
        for d, r in rep["runs"].items():
            meas = r.get("stack_measured_bytes") or {}
            mvals = [int(str(v).rstrip("+")) for v in meas.values() if v not in (None, "")]
            diff = r.get("max_abs_diff_vs_host")
            same = r.get("bit_identical")
            print(f"{d:15} {fmt(r.get('filter_struct_bytes'), 7)} {fmt(r.get('flash_bytes'), 7)} "
                  f"{fmt(r.get('ram_bytes'), 6)} {fmt(r.get('max_stack_bytes'), 6)} "
                  f"{fmt(max(mvals) if mvals else None, 6)} "
                  f"{fmt(r.get('instructions_accumulation'), 10)} "
                  f"{fmt(r.get('instructions_time_update'), 8)} "
                  f"{fmt(r.get('instructions_scalar_updates'), 8)} "
                  f"{fmt(r.get('instructions_tu_and_updates'), 8)} "
                  f"{fmt(r.get('instructions_per_cycle'), 10)} "
                  f"{('-' if diff is None else f'{diff:.3g}'):>9} "
                  f"{('-' if same is None else ('yes' if same else 'NO')):>6}")
        st = rep.get("stack")
        if st:
            print("  worst-case stack per public call (static .su+.ci | objdump-only | measured):")
            meas = {}
            for rr in rep["runs"].values():
                for k, v in (rr.get("stack_measured_bytes") or {}).items():
                    if v not in (None, ""):
                        meas[k] = max(meas.get(k, 0), int(str(v).rstrip("+")))
            for api, c in st["calls"].items():
                m = meas.get(api.removesuffix("_abi"), "-")   # the replay names the macro
                print(f"    {api:28} {c['static_bytes']:6d} | {str(c['objdump_bytes']):>6} | "
                      f"{str(m):>6}   via {' > '.join(c['path'][:6])}")
            rec = any(c['recursion'] for c in st['calls'].values())
            print(f"  recursion: {'FOUND' if rec else 'none'}; "
                  f"indirect calls: .ci {st['indirect_calls_ci'] or 'none'}, "
                  f"objdump {st['indirect_branches_objdump'] or 'none'}; "
                  f"dynamic frames: {st['dynamic_frames'] or 'none'}")
        print_cycle_table(rep)
        a = next(iter(rep["designs"].values()), {})
        if a.get("method"):
            m = a["method"]
            mean_err = m.get('validation_sum_abs_err', 0) / max(1, m.get('validation_regions', 1))
            print(f"  instruction counter: {m.get('validation_regions')} known-length regions, "
                  f"max |error| {m.get('validation_max_abs_err')} instr, mean "
                  f"{mean_err:.2f}; "
                  f"FPU loop {m.get('validation_fp_diff')} vs {m.get('validation_fp_expected')}")
        if a.get("flash_detail"):
            f = a["flash_detail"]
            print(f"  flash = library {f['lib_text_rodata']} + toolchain {f['tool_text_rodata']} "
                  f"({', '.join(x['member'] for x in f['tool_members'])}); RAM = library "
                  f"{f['lib_data'] + f['lib_bss']} + toolchain {f['tool_data'] + f['tool_bss']}; "
                  f"external symbols {', '.join(f['external_symbols'])}")
        if a.get("ins_steps_per_cycle"):
            print(f"  INS steps per 5-s cycle: {a['ins_steps_per_cycle']} "
                  f"({a['instructions_per_ins_step']:,} instructions each); cycles measured "
                  f"{a['cycles_with_8_measurements']} with 8 measurements, "
                  f"{a['cycles_without_measurements']} without (jamming)")


PARTS = [("ins_step", "INS step"), ("time_update", "TU"), ("pseudorange", "pr"),
         ("range_rate", "prr"), ("baro", "baro"), ("tu_and_updates", "TU+8 upd"),
         ("whole_cycle", "cycle")]


def print_cycle_table(rep):
    """Instructions and estimated cycles per part (the trace), per run."""
    runs = {k: r["trace"] for k, r in rep["runs"].items() if r.get("trace")}
    if not runs:
        return
    cm = rep.get("cycle_model", {})
    print(f"  estimated Cortex-M4 cycles (trace of the first {cm.get('cycles_per_run')} cycles "
          f"per run, medians over those with 8 measurements; taken branch 1+P, "
          f"P = {cm.get('refill_cycles')}; docs/target.md):")
    hdr = "    " + f"{'run':20}" + "".join(f"{lab + ' instr':>15}{'cycles':>11}{'CPI':>6}"
                                           for _, lab in PARTS)
    print(hdr)
    for tag, t in runs.items():
        line = f"    {tag:20}"
        for key, _ in PARTS:
            p = t["parts"].get(key)
            if p is None:
                line += f"{'-':>15}{'-':>11}{'-':>6}"
            else:
                cpi = p["cycles_per_instruction"]
                line += f"{p['instructions']:>15,}{p['cycles']:>11,}{cpi:>6.2f}"
        print(line)
    print("    flops (FP arithmetic executed, multiply-add 2) and the issue's flop floor "
          "(design A legacy figures):")
    for tag, t in runs.items():
        cells = []
        for key, lab in PARTS:
            p = t["parts"].get(key)
            if p:
                fl = f"{lab} {p['flops']:,}"
                if p.get("flop_floor"):
                    fl += (f" (floor {p['flop_floor']:,}: {p['instructions_per_floor_flop']} "
                           f"instr, {p['cycles_per_floor_flop']} cycles per floor flop)")
                cells.append(fl)
        print(f"    {tag:20} " + "; ".join(cells))
    first = next(iter(runs))
    prof = runs[first].get("profile") or {}
    if prof:
        print(f"    where the instructions go ({first}, per call kind, the heaviest functions, "
              f"share of the call's instructions):")
        for api, rows in prof.items():
            cells = ", ".join(f"{r['function']} {100 * r['share']:.0f}%" for r in rows[:5])
            print(f"      {api}: {cells}")
    checks = [t["check_vs_icount"] for t in runs.values()]
    n = sum(c["calls_compared"] for c in checks)
    ex = sum(c["exact"] for c in checks)
    worst = max(c["max_abs_diff"] for c in checks)
    ok = all(c["within_tolerance"] for c in checks)
    print(f"    trace vs -icount per call: {n} calls, {ex} equal, max |diff| {worst} "
          f"(counter resolution 4 per call): {'consistent' if ok else 'MISMATCH'}")


def d_vs_a(designs):
    """Design D's cost beside A's (the primary preset): instructions of a
    cycle and of its parts, struct, stack, flash; {} without both."""
    if "A" not in designs or "D" not in designs:
        return {}
    out = {}
    for key in ("instructions_per_cycle", "instructions_time_update",
                "instructions_scalar_updates", "instructions_accumulation", "instructions_baro",
                "filter_struct_bytes", "max_stack_bytes", "flash_bytes"):
        a, d = designs["A"].get(key), designs["D"].get(key)
        ratio = d / a if isinstance(a, (int, float)) and isinstance(d, (int, float)) and a \
            else None
        out[key] = dict(A=a, D=d, ratio=ratio)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--preset", action="append", required=True, metavar="NAME=BUILD_DIR")
    ap.add_argument("--replay-root", default="build/out/target")
    ap.add_argument("--json", default="build/out/target_report.json")
    ap.add_argument("--size", default="arm-none-eabi-size")
    ap.add_argument("--nm", default="arm-none-eabi-nm")
    ap.add_argument("--objdump", default="arm-none-eabi-objdump")
    args = ap.parse_args()
    tools = dict(size=args.size, nm=args.nm, objdump=args.objdump)

    report = dict(goals=GOALS, presets={}, designs={})
    for p in args.preset:
        if "=" not in p:
            ap.error("--preset takes NAME=BUILD_DIR")
        name, build = p.split("=", 1)
        if not os.path.isdir(build):
            print(f"target_report: {build} does not exist", file=sys.stderr)
            return 1
        report["presets"][name] = preset_report(name, build, args.replay_root, tools)
    primary = next(iter(report["presets"]))
    report["primary_preset"] = primary
    keys = ["filter_struct_bytes", "workspace_bytes", "flash_bytes", "ram_bytes", "max_stack_bytes",
            "max_stack_call", "instructions_per_cycle", "instructions_accumulation",
            "instructions_time_update", "instructions_scalar_updates",
            "instructions_tu_and_updates", "instructions_baro",
            "ins_steps_per_cycle", "max_abs_diff_vs_host", "max_rel_diff_vs_host",
            "differing_values_vs_host", "values_compared", "bit_identical"]
    for d, r in report["presets"][primary]["designs"].items():
        report["designs"][d] = {k: r.get(k) for k in keys}
        report["designs"][d]["preset"] = primary
        report["designs"][d]["linearization"] = r.get("linearization")
        report["designs"][d]["linearizations_compared"] = r.get("linearizations_replayed")
        # the estimated cycles of the design's first linearization (trace)
        report["designs"][d]["cycles_estimate"] = (r.get("trace") or {}).get("parts")
    report["d_vs_a"] = d_vs_a(report["designs"])
    print_table(report)
    if report["d_vs_a"]:
        print("\ndesign D (igi's design, not the report's) beside A, " + primary + ":")
        for k, v in report["d_vs_a"].items():
            print(f"  {k:32} A {fmt(v['A'], 10)}  D {fmt(v['D'], 10)}  D/A "
                  f"{'-' if v['ratio'] is None else format(v['ratio'], '.2f')}")
    os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
    with open(args.json, "w") as f:
        json.dump(report, f, indent=2, default=sorted)
        f.write("\n")
    print(f"\nwritten {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
