"""Estimated Cortex-M4 cycles from an executed-instruction trace of the replay.

qemu-system-arm 7.2 has no TCG plugins in Debian, so the trace is its log:
`-d in_asm,exec,nochain` prints every translated block's instructions once
(in_asm) and a line before every execution of a block (exec; `nochain` makes
every execution go through the main loop, so none is hidden by block
chaining).  `-dfilter` keeps the log to the library's code, the toolchain
functions it calls and the replay's call thunks (ranges from the link map).
Combining the two gives the executed instruction stream of each filter call:

  call      from the entry of a thunk of rp_call.c (th_tu, ...; empty_thunk
            for the measured empty call) to the entry of ic_end (the end
            probe of insn_counter.c, which rp_measure calls right after)
  function  each instruction's ELF symbol (nm)
  cycles    the Cortex-M4 TRM timings (ARM DDI 0439, "Processor instruction
            timings" and the FPU's cycle table), CycleModel below

The per-call instruction totals are checked against the same run's -icount
counts (counts_<tag>.csv): the replay's count of a call is the thunk's and the
library's instructions minus the empty call's, to within the counter's
resolution (insn_counter.h).

Taken or not taken: the next executed block's address.  A block whose
execution qemu abandoned before its first instruction (icount budget, exit
request) is logged as "Stopped execution of TB chain before ..." and not
counted.
"""

import bisect
import re
import statistics
import subprocess

# ---- the cycle model -----------------------------------------------------------

CONDS = "eq|ne|cs|hs|cc|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le|al"
_C = f"(?:{CONDS})?"
RE_B = re.compile(rf"^b{_C}$")
RE_BX = re.compile(rf"^(bx|blx){_C}$")
RE_CB = re.compile(r"^cbn?z$")
RE_TB = re.compile(rf"^tb[bh]{_C}$")
RE_LDR = re.compile(rf"^ldr(b|h|sb|sh|ex|exb|exh|t|bt|ht|sbt|sht)?{_C}$")
RE_STR = re.compile(rf"^str(b|h|ex|exb|exh|t|bt|ht)?{_C}$")
RE_LDRD = re.compile(rf"^ldrd{_C}$")
RE_STRD = re.compile(rf"^strd{_C}$")
RE_LDM = re.compile(rf"^(ldm(ia|db|fd|ea)?|pop){_C}$")
RE_STM = re.compile(rf"^(stm(ia|db|fd|ea)?|push){_C}$")
RE_IT = re.compile(r"^it[te]{0,3}$")
RE_MUL = re.compile(rf"^(mul|mla|mls|smull|umull|smlal|umlal|smul\w\w|smla\w\w|smmul|smmla|"
                    rf"smmls|smuad|smusd|smlad|smlsd|umaal)s?{_C}$")
RE_DIV = re.compile(rf"^[su]div{_C}$")
RE_NOP = re.compile(rf"^nop{_C}$")
RE_CMP = re.compile(rf"^(cmp|cmn|tst|teq){_C}$")
FP_1 = {"vadd", "vsub", "vmul", "vnmul", "vabs", "vneg", "vcmp", "vcmpe", "vcvt", "vcvtr",
        "vcvtb", "vcvtt", "vmrs", "vmsr"}
FP_MAC = {"vmla", "vmls", "vnmla", "vnmls", "vfma", "vfms", "vfnma", "vfnms"}
FP_DIV = {"vdiv", "vsqrt"}
FP_LDM = {"vldmia", "vldmdb", "vldm", "vpop"}
FP_STM = {"vstmia", "vstmdb", "vstm", "vpush"}
FP_OTHER = {"vldr", "vstr", "vmov"}
FP_ALL = FP_1 | FP_MAC | FP_DIV | FP_LDM | FP_STM | FP_OTHER
CONDSET = set(CONDS.split("|"))
RE_BLC = re.compile(rf"^bl{_C}$")
FLOP_1 = {"vadd", "vsub", "vmul", "vnmul", "vdiv", "vsqrt"}
REG_RE = re.compile(r"\b(r\d+|sb|sl|fp|ip|sp|lr|pc)\b")
REG_ALIAS = {"sb": "r9", "sl": "r10", "fp": "r11", "ip": "r12"}
NO_DEST = {"cmp", "cmn", "tst", "teq"}


def _regs(text):
    return {REG_ALIAS.get(r, r) for r in REG_RE.findall(text)}


def _reglist(ops):
    """Registers in a {...} list, D registers counting two words."""
    m = re.search(r"\{([^}]*)\}", ops)
    if not m:
        return 0, False
    n, pc = 0, False
    for part in m.group(1).split(","):
        part = part.strip()
        if not part:
            continue
        words = 2 if part.startswith("d") else 1
        if "-" in part:
            a, b = (int(re.sub(r"\D", "", x)) for x in part.split("-"))
            n += (b - a + 1) * words
        else:
            n += words
            pc = pc or part == "pc"
    return n, pc


class Insn:
    """One decoded instruction with its static cost in the model."""
    __slots__ = ("addr", "size", "mn", "ops", "base", "kind", "refill", "flops", "fpops",
                 "load_dest", "addr_regs", "alu_dest", "pipelinable", "cls")

    def __init__(self, addr, size, mn, ops):
        self.addr, self.size, self.mn, self.ops = addr, size, mn, ops
        self.kind = "other"     # branch kinds: "call", "jump" (always taken), "cond"
        self.refill = 0         # refills when the instruction is a taken branch
        self.flops = 0
        self.fpops = 0
        self.load_dest = None   # destination of a load single (pipelining)
        self.addr_regs = set()  # registers forming a load/store address
        self.alu_dest = None    # destination of a data-processing instruction
        self.pipelinable = False  # a load/store single that can pipeline after a load
        self.cls = "alu"
        self.base = self._decode()

    def _decode(self):
        full = self.mn.lower()
        parts = full.split(".")
        m = parts[0]
        dts = [p for p in parts[1:] if p not in ("w", "n")]
        ops = self.ops.lower()
        bracket = re.search(r"\[([^\]]*)\]", ops)
        if bracket:
            self.addr_regs = _regs(bracket.group(1)) - {"pc"}
        first = ops.split(",")[0].strip()
        if m.startswith("v"):
            if m not in FP_ALL and m[-2:] in CONDSET:    # in an IT block
                m = m[:-2]
            return self._decode_fp(m, dts, ops, first)
        if RE_B.match(m):
            self.kind, self.refill, self.cls = ("jump" if m in ("b", "bal") else "cond"), 1, \
                "branch"
            return 1
        if RE_BLC.match(m) or RE_BX.match(m) and m.startswith("blx"):
            self.kind, self.refill, self.cls = "call", 1, "branch"
            return 1
        if RE_BX.match(m):
            self.kind, self.refill, self.cls = ("jump" if len(m) == 2 else "cond"), 1, "branch"
            return 1
        if RE_CB.match(m):
            self.kind, self.refill, self.cls = "cond", 1, "branch"
            return 1
        if RE_TB.match(m):   # table branch: 2 + P
            self.kind, self.refill, self.cls = "jump", 1, "branch"
            return 2
        if RE_LDRD.match(m) or RE_STRD.match(m):   # 1 + N, never pipelined
            self.cls = "ldst_double"
            return 3
        if RE_LDM.match(m):
            n, pc = _reglist(ops)
            self.cls = "ldm"
            if pc:
                self.kind, self.refill = "jump", 1
            return 1 + n
        if RE_STM.match(m):
            n, _ = _reglist(ops)
            self.cls = "stm"
            return 1 + n
        if RE_LDR.match(m):
            self.cls = "load"
            if first == "pc":
                self.kind, self.refill = "jump", 1
                return 2
            self.load_dest = REG_ALIAS.get(first, first)
            self.pipelinable = True
            return 2
        if RE_STR.match(m):
            self.cls = "store"
            reg_offset = bracket is not None and len(_regs(bracket.group(1))) > 1
            if not reg_offset:      # STR Rx, [Ry, #imm] is always one cycle
                return 1
            self.pipelinable = True
            self.cls = "store_reg"
            return 2
        if RE_IT.match(m):
            self.cls = "it"
            return 1
        if RE_DIV.match(m):
            self.cls = "div"
            return 12
        if RE_MUL.match(m):
            self.cls = "mul"
            return 1
        if RE_NOP.match(m):
            return 1
        if RE_CMP.match(m):
            return 1
        # data processing: the first operand is the destination
        dest = REG_ALIAS.get(first, first)
        if dest == "pc":
            self.kind, self.refill = "jump", 1
        elif re.match(r"^r\d+$|^sp$|^lr$", dest):
            self.alu_dest = dest
        return 1

    def _decode_fp(self, m, dts, ops, first):
        self.cls = "fp"
        if m in FP_MAC:
            self.fpops, self.flops = 1, 2
            return 3
        if m in FP_DIV:
            self.fpops, self.flops = 1, 1
            return 14
        if m in FP_1:
            if m in FLOP_1:
                self.fpops, self.flops = 1, 1
            return 1
        if m == "vldr":
            self.cls = "load"
            if first.startswith("d"):
                self.cls = "ldst_double"
                return 3
            self.load_dest = first
            self.pipelinable = True
            return 2
        if m == "vstr":
            self.cls = "store"
            if first.startswith("d"):
                self.cls = "ldst_double"
                return 3
            self.pipelinable = True
            return 2
        if m in FP_LDM or m in FP_STM:
            n, _ = _reglist(ops)
            self.cls = "ldm" if m in FP_LDM else "stm"
            return 1 + n
        if m == "vmov":
            core = _regs(ops) - {"pc", "sp", "lr"}
            if len(core) >= 2 or (core and re.search(r"\bd\d+\b", ops)):
                return 2       # two core registers <-> two S / one D
            if core:
                return 2       # one core register <-> one S (the TRM's table)
            return 1           # register or immediate into an FP register
        return 1


class CycleModel:
    """The cost of an executed instruction stream (docs/target.md, "cycle model").

    Per instruction the TRM's cycle count with P (pipeline refill of a taken
    branch) left symbolic; the estimate is base + P * refills.  Dynamic rules:
      - a load single (LDR*, VLDR.32) or a register-offset store single right
        after a load single costs one cycle less, unless the previous load's
        destination register forms its address;
      - a load or store whose address register is the destination of the
        immediately preceding data-processing instruction costs one more
        (no forwarding path to the address generation);
      - a branch at the end of a block is taken when the next executed block
        does not start right after it.
    """

    def __init__(self, refill_cycles=2):
        self.refill_cycles = refill_cycles

    @staticmethod
    def adjust(prev, cur):
        """Cycle adjustment of cur for the instruction executed before it."""
        if prev is None:
            return 0
        if cur.cls in ("load", "store", "store_reg", "ldst_double", "ldm", "stm") and \
                prev.alu_dest is not None and prev.alu_dest in cur.addr_regs:
            return 1
        if cur.pipelinable and prev.load_dest is not None and \
                prev.load_dest not in cur.addr_regs:
            return -1
        return 0


class Block:
    """A translated block: its instructions and their cost with the adjustments
    between neighbours inside it."""
    __slots__ = ("pc", "insns", "n", "base", "flops", "fpops", "last", "fallthrough",
                 "funcs")

    def __init__(self, insns, func_of):
        self.insns = insns
        self.pc = insns[0].addr
        self.n = len(insns)
        base = 0
        prev = None
        for i in insns:
            base += i.base + CycleModel.adjust(prev, i)
            prev = i
        self.base = base
        self.flops = sum(i.flops for i in insns)
        self.fpops = sum(i.fpops for i in insns)
        self.last = insns[-1]
        self.fallthrough = self.last.addr + self.last.size
        funcs = {}
        prev = None
        for i in insns:
            f = func_of(i.addr)
            c = i.base + CycleModel.adjust(prev, i)
            prev = i
            n, cy = funcs.get(f, (0, 0))
            funcs[f] = (n + 1, cy + c)
        self.funcs = funcs


class Call:
    """Totals of one filter call (or the empty call)."""
    __slots__ = ("api", "insns", "base", "refills", "flops", "fpops", "funcs")

    def __init__(self, api):
        self.api = api
        self.insns = self.base = self.refills = self.flops = self.fpops = 0
        self.funcs = {}

    def cycles(self, refill):
        return self.base + refill * self.refills


# ---- the log -----------------------------------------------------------------

STOP_RE = re.compile(r"^Stopped execution of TB chain before (0x[0-9a-f]+) \[([0-9a-f]+)\]")
IN_RE = re.compile(r"^0x([0-9a-f]+):\s+([0-9a-f]{4})(?: ([0-9a-f]{4}))?\s+(\S+)\s*(.*)$")


def executed_blocks(lines, func_of):
    """Every block execution in a qemu log, in order (the Block objects)."""
    blocks = {}          # host pointer -> Block
    fresh = {}           # guest pc -> instructions translated, not yet executed
    pending = None       # instructions of the IN: being read
    last = None          # the execution not yet committed (it may be Stopped)
    for ln in lines:
        if ln.startswith("Trace"):
            # "Trace 0: 0x7f.. [00800400/000015d4/00000010/ff020200] symbol"
            i = ln.find(" [")
            j = ln.find(" 0x")
            if i < 0 or j < 0:
                continue
            ptr = ln[j + 1:i]
            k = ln.find("/", i)
            pc = int(ln[k + 1:ln.find("/", k + 1)], 16)
            if pending:
                fresh[pending[0].addr] = pending
                pending = None
            if last is not None:
                yield last
            # a block translated since its pointer was last seen is the new one
            new = fresh.pop(pc, None)
            if new is not None:
                blocks[ptr] = Block(new, func_of)
            b = blocks.get(ptr)
            if b is None or b.pc != pc:
                raise ValueError(f"trace: block at 0x{pc:x} executed without its instructions")
            last = b
            continue
        if ln.startswith("IN:"):
            if pending:
                fresh[pending[0].addr] = pending
            pending = []
            continue
        if ln.startswith("Stopped"):
            m = STOP_RE.match(ln)
            if m and last is not None and last.pc == int(m.group(2), 16):
                last = None
            continue
        if pending is not None and ln.startswith("0x"):
            m = IN_RE.match(ln)
            if m:
                size = 4 if m.group(3) else 2
                pending.append(Insn(int(m.group(1), 16), size, m.group(4), m.group(5)))
    if last is not None:
        yield last


def calls_from_blocks(blocks, starts, end_pc):
    """Split the executed blocks into calls.  starts: {pc: api} of the call
    entries (thunks), end_pc the end probe's entry.  Blocks outside a call
    are ignored.  Returns the list of Call."""
    out = []
    counts = None        # block -> executions in the current call
    api = None
    prev = None
    refills = adj = 0
    pairs = {}           # (prev block, block) -> (refills, cycle adjustment)
    for b in blocks:
        pc = b.pc
        if pc in starts or pc == end_pc:
            if counts is not None:
                out.append(_finish_call(api, counts, refills + _return_refill(prev), adj))
            api = starts.get(pc)
            counts = {} if api is not None else None
            prev = None
            refills = adj = 0
            if counts is None:
                continue
        if counts is None:
            continue
        if prev is not None:
            key = (prev, b)
            ra = pairs.get(key)
            if ra is None:
                last = prev.last
                r = last.refill if (last.kind != "other" and pc != prev.fallthrough) else 0
                ra = pairs[key] = (r, CycleModel.adjust(last, b.insns[0]))
            refills += ra[0]
            adj += ra[1]
        counts[b] = counts.get(b, 0) + 1
        prev = b
    if counts is not None:
        out.append(_finish_call(api, counts, refills + _return_refill(prev), adj))
    return out


def _return_refill(block):
    """The refill of the call's last block: its final branch was taken (it
    returned to the replay, which is not traced)."""
    if block is None or block.last.kind == "other":
        return 0
    return block.last.refill


def _finish_call(api, counts, refills, adj):
    c = Call(api)
    c.refills = refills
    c.base = adj
    for b, k in counts.items():
        c.insns += b.n * k
        c.base += b.base * k
        c.flops += b.flops * k
        c.fpops += b.fpops * k
        for f, (n, cy) in b.funcs.items():
            a = c.funcs.get(f)
            c.funcs[f] = (n * k, cy * k) if a is None else (a[0] + n * k, a[1] + cy * k)
    return c


# ---- the ELF and its map -----------------------------------------------------

THUNKS = {"th_init": "igi_filter_init", "th_ins": "igi_filter_ins_sample",
          "th_tu": "igi_filter_time_update", "th_pr": "igi_filter_pseudorange",
          "th_prr": "igi_filter_range_rate", "th_est": "igi_filter_get_estimate",
          "th_baro": "igi_filter_baro_altitude", "empty_thunk": "empty"}
END_PROBE = "ic_end"
MAP_ONE_RE = re.compile(r"^ (\.text[^\s]*)\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(.+)$")
MAP_NAME_RE = re.compile(r"^ (\.text[^\s]*)\s*$")
MAP_ADDR_RE = re.compile(r"^\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(.+)$")


def map_text_sections(map_path):
    """(address, size, section, file) of every kept .text input section."""
    out = []
    pending = None
    started = False
    with open(map_path) as f:
        for ln in f:
            if not started:
                started = ln.startswith("Linker script and memory map")
                continue
            m = MAP_ONE_RE.match(ln)
            if m:
                out.append((int(m.group(2), 16), int(m.group(3), 16), m.group(1),
                            m.group(4).strip()))
                pending = None
                continue
            m = MAP_NAME_RE.match(ln)
            if m:
                pending = m.group(1)
                continue
            if pending:
                m = MAP_ADDR_RE.match(ln)
                if m:
                    out.append((int(m.group(1), 16), int(m.group(2), 16), pending,
                                m.group(3).strip()))
                pending = None
    return sorted(s for s in out if s[1] > 0 and s[0] > 0)


def is_traced_file(fname):
    """The library's members and the toolchain's (what a filter call runs)."""
    return ("libigi_firmware.a(" in fname or re.search(r"lib(c|c_nano|g|m|gcc)\.a\(", fname)
            is not None)


class Layout:
    """Symbols, the traced ranges and the call markers of one replay ELF."""

    def __init__(self, elf, map_path, nm="arm-none-eabi-nm"):
        syms = []
        text = subprocess.run([nm, "-n", "-S", "--defined-only", elf], check=True,
                              capture_output=True, text=True).stdout
        for ln in text.split("\n"):
            parts = ln.split()
            if len(parts) == 4 and parts[2] in "tTwW":
                syms.append((int(parts[0], 16), int(parts[1], 16), parts[3]))
        syms.sort()
        self.syms = syms
        self.starts_sorted = [a for a, _, _ in syms]
        by_name = {}
        for a, s, n in syms:
            by_name.setdefault(n, (a & ~1, s))
        missing = [n for n in list(THUNKS) + [END_PROBE] if n not in by_name]
        if missing:
            raise ValueError(f"{elf}: no symbol {', '.join(missing)}")
        self.starts = {by_name[n][0]: api for n, api in THUNKS.items()}
        self.end_pc = by_name[END_PROBE][0]
        secs = map_text_sections(map_path)
        ranges = []
        for i, (a, s, _name, fname) in enumerate(secs):
            if not is_traced_file(fname):
                continue
            if ranges and ranges[-1][2] == i - 1:
                ranges[-1] = (ranges[-1][0], a + s, i)
            else:
                ranges.append((a, a + s, i))
        ranges = [(a, b) for a, b, _ in ranges]
        for n in THUNKS:
            a, s = by_name[n]
            ranges.append((a, a + max(s, 2)))
        ranges.append((self.end_pc, self.end_pc + 2))   # only its first block
        self.ranges = sorted(ranges)

    def dfilter(self):
        return ",".join(f"0x{a:x}..0x{b - 1:x}" for a, b in self.ranges)

    def func_of(self, addr):
        i = bisect.bisect_right(self.starts_sorted, addr) - 1
        if i >= 0:
            a, s, n = self.syms[i]
            if addr < a + max(s, 2):
                return n
        return "?"


# ---- cycles of the replay, as the counts CSV groups them -----------------------

def group_cycles(calls):
    """Per replayed 5-s cycle (rp_cycle.c: a cycle is its time update, its
    measurements and the INS steps before its time update): dict of lists."""
    cycles = []
    ins = []
    cur = None
    empty = [c for c in calls if c.api == "empty"]
    for c in calls:
        if c.api == "igi_filter_ins_sample":
            if cur is not None:
                cycles.append(cur)
                cur = None
            ins.append(c)
        elif c.api == "igi_filter_time_update":
            if cur is not None:
                cycles.append(cur)
            cur = dict(ins=ins, tu=c, meas=[], baro=[], est=[])
            ins = []
        elif c.api in ("igi_filter_pseudorange", "igi_filter_range_rate") and cur is not None:
            cur["meas"].append(c)
        elif c.api == "igi_filter_baro_altitude" and cur is not None:
            cur["baro"].append(c)     # design D's, after the GPS measurements
        elif c.api == "igi_filter_get_estimate" and cur is not None:
            cur["est"].append(c)
    if cur is not None:
        cycles.append(cur)
    return cycles, empty


def check_against_counts(cycles, empty, rows, tolerance):
    """The trace's per-call instructions (minus the empty call's) against the
    replay's -icount counts of the same calls (rows: counts CSV dicts): the
    time update, each measurement, the largest INS step and the closing
    estimate of every cycle one by one, and the sum of the cycle's INS steps.
    The counter is good to `tolerance` per call (insn_counter.h)."""
    e = empty[0].insns if empty else 0
    diffs, sums = [], []
    for cyc, row in zip(cycles, rows, strict=False):
        diffs.append(cyc["tu"].insns - e - int(row["tu_insns"]))
        for i, m in enumerate(cyc["meas"]):
            diffs.append(m.insns - e - int(row[f"m{i + 1}"]))
        if cyc["ins"]:
            diffs.append(max(c.insns for c in cyc["ins"]) - e - int(row["ins_insns_max"]))
            sums.append((sum(c.insns - e for c in cyc["ins"]) - int(row["ins_insns"]),
                         tolerance * len(cyc["ins"])))
        if cyc["baro"]:
            diffs.append(cyc["baro"][-1].insns - e - int(row["baro_insns"]))
        if cyc["est"]:
            diffs.append(cyc["est"][-1].insns - e - int(row["estimate_insns"]))
    n = len(diffs)
    within = all(abs(d) <= tolerance for d in diffs) and all(abs(d) <= t for d, t in sums)
    return dict(calls_compared=n, exact=sum(1 for d in diffs if d == 0),
                max_abs_diff=max((abs(d) for d in diffs), default=0),
                mean_abs_diff=round(sum(abs(d) for d in diffs) / n, 2) if n else None,
                ins_sums_compared=len(sums),
                ins_sum_max_abs_diff=max((abs(d) for d, _ in sums), default=0),
                tolerance_per_call=tolerance, within_tolerance=within,
                empty_call_instructions=e, cycles_compared=min(len(cycles), len(rows)),
                cycles_in_counts=len(rows))


def summarize(cycles, empty, refill, flop_floor=None):
    """Medians over the traced cycles with 8 measurements: instructions,
    estimated cycles, flops (FP arithmetic, multiply-add 2) per part.  An INS
    step's figures are its cycle's INS steps over their number (as the
    report's instructions_per_ins_step)."""
    e_ins = empty[0].insns if empty else 0
    e_base = empty[0].base if empty else 0
    e_ref = empty[0].refills if empty else 0

    def part(calls):
        ins = sum(c.insns - e_ins for c in calls)
        cyc = sum(c.base - e_base + refill * (c.refills - e_ref) for c in calls)
        cyc_lo = sum(c.base - e_base + 1 * (c.refills - e_ref) for c in calls)
        cyc_hi = sum(c.base - e_base + 3 * (c.refills - e_ref) for c in calls)
        return ins, cyc, cyc_lo, cyc_hi, sum(c.flops for c in calls), \
            sum(c.fpops for c in calls)

    full = [c for c in cycles if len(c["meas"]) == 8]
    rows = {"ins_step": [], "time_update": [], "pseudorange": [], "range_rate": [],
            "baro": [], "tu_and_updates": [], "whole_cycle": []}
    for c in full:
        if c["ins"]:      # per step: the cycle's INS steps over their number
            n = len(c["ins"])
            rows["ins_step"].append(tuple(v / n for v in part(c["ins"])))
        rows["time_update"].append(part([c["tu"]]))
        for m in c["meas"]:
            key = "pseudorange" if m.api == "igi_filter_pseudorange" else "range_rate"
            rows[key].append(part([m]))
        if c["baro"]:
            rows["baro"].append(part(c["baro"]))
        # D's baro update is one of the cycle's updates
        rows["tu_and_updates"].append(part([c["tu"]] + c["meas"] + c["baro"]))
        rows["whole_cycle"].append(part(c["ins"] + [c["tu"]] + c["meas"] + c["baro"]))
    out = dict(cycles_traced=len(cycles), cycles_with_8_measurements=len(full),
               refill_cycles=refill, parts={})
    for k, vals in rows.items():
        if not vals:
            continue
        ins = int(statistics.median(v[0] for v in vals))
        cyc = int(statistics.median(v[1] for v in vals))
        d = dict(samples=len(vals), instructions=ins, cycles=cyc,
                 cycles_refill_1=int(statistics.median(v[2] for v in vals)),
                 cycles_refill_3=int(statistics.median(v[3] for v in vals)),
                 cycles_per_instruction=round(cyc / ins, 3) if ins else None,
                 flops=int(statistics.median(v[4] for v in vals)),
                 fp_arith_instructions=int(statistics.median(v[5] for v in vals)))
        if flop_floor and k in flop_floor:
            d["flop_floor"] = flop_floor[k]
            d["instructions_per_floor_flop"] = round(ins / flop_floor[k], 2)
            d["cycles_per_floor_flop"] = round(cyc / flop_floor[k], 2)
        out["parts"][k] = d
    return out


def function_profile(cycles, top=12):
    """Instructions and base cycles per function, per call kind, summed over
    the traced cycles with 8 measurements (the heaviest first)."""
    full = [c for c in cycles if len(c["meas"]) == 8]
    prof = {}
    for c in full:
        for call in c["ins"] + [c["tu"]] + c["meas"]:
            p = prof.setdefault(call.api, {})
            for f, (n, cy) in call.funcs.items():
                a = p.get(f, (0, 0))
                p[f] = (a[0] + n, a[1] + cy)
    out = {}
    for api, p in prof.items():
        tot = sum(n for n, _ in p.values()) or 1
        out[api] = [dict(function=f, instructions=n, base_cycles=cy,
                         share=round(n / tot, 3))
                    for f, (n, cy) in sorted(p.items(), key=lambda kv: -kv[1][0])[:top]]
    return out


# ---- running it ----------------------------------------------------------------

FLOP_FLOOR_A_LEGACY = dict(ins_step=2724, time_update=13191, pseudorange=839, range_rate=909,
                           tu_and_updates=20183)


def read_cache(build):
    """IGI_QEMU, IGI_QEMU_MACHINE, IGI_QEMU_CPU of a cross build's CMakeCache."""
    out = {}
    with open(f"{build}/CMakeCache.txt") as f:
        for ln in f:
            m = re.match(r"^(IGI_QEMU\w*):\w+=(.*)$", ln.strip())
            if m:
                out[m.group(1)] = m.group(2)
    return out


def trace_run(build, pack, out_dir, design, lin, cycles, refill=2, keep_log=False):
    """Replay `cycles` cycles of one filter under qemu with the trace on; the
    figures of trace_report()."""
    import csv
    import os

    elf = os.path.join(build, "firmware", "target", "replay", "igi-replay.elf")
    layout = Layout(elf, elf + ".map")
    cache = read_cache(build)
    os.makedirs(out_dir, exist_ok=True)
    tag = f"{design}-{lin}"
    log = os.path.join(out_dir, f"trace_{tag}.log")
    sh = ",".join(["enable=on", "target=native"] + [
        f"arg={a}" for a in ["igi-replay", "--in", pack, "--out", out_dir, "--designs", design,
                             "--linearization", lin, "--cycles", str(cycles)]])
    cmd = [cache.get("IGI_QEMU", "qemu-system-arm"), "-machine",
           cache.get("IGI_QEMU_MACHINE", "mps2-an386"), "-cpu",
           cache.get("IGI_QEMU_CPU", "cortex-m4"), "-nographic", "-monitor", "none",
           "-serial", "none", "-icount", "shift=0", "-semihosting-config", sh,
           "-kernel", elf, "-d", "in_asm,exec,nochain", "-dfilter", layout.dfilter(),
           "-D", log]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"trace run {tag} failed ({r.returncode}): {r.stdout}{r.stderr}")
    with open(log, errors="replace") as f:
        calls = calls_from_blocks(executed_blocks(f, layout.func_of), layout.starts,
                                  layout.end_pc)
    if not keep_log:
        os.remove(log)
    with open(os.path.join(out_dir, f"counts_{tag}.csv")) as f:
        rows = list(csv.DictReader(f))
    return trace_report(calls, rows, refill, design, lin, cycles)


def trace_report(calls, rows, refill, design, lin, cycles_asked):
    cycles, empty = group_cycles(calls)
    rep = dict(design=design, linearization=lin, cycles_asked=cycles_asked)
    rep["check_vs_icount"] = check_against_counts(cycles, empty, rows, tolerance=4)
    floor = FLOP_FLOOR_A_LEGACY if design == "A" else None
    rep.update(summarize(cycles, empty, refill, floor))
    rep["profile"] = function_profile(cycles)
    return rep


def _timed_run(*args):
    import time
    t = time.time()
    rep = trace_run(*args)
    rep["seconds"] = round(time.time() - t, 1)
    return rep


def main(argv=None):
    import argparse
    import json
    import os
    import time

    ap = argparse.ArgumentParser(description="Estimated M4 cycles from a qemu trace of the "
                                 "replay (first N cycles of every design and linearization)")
    ap.add_argument("--build", default="build/arm-m4f")
    ap.add_argument("--pack", default="build/out/target/f4_stream.bin")
    ap.add_argument("--out", default="build/out/target/arm-m4f-trace")
    ap.add_argument("--cycles", type=int, default=5, help="cycles traced per run")
    ap.add_argument("--designs", default="ABCD")
    ap.add_argument("--linearizations", default="legacy,best_estimate")
    ap.add_argument("--refill", type=int, default=2, help="pipeline refill P of a taken branch")
    ap.add_argument("--keep-log", action="store_true")
    ap.add_argument("--jobs", type=int, default=2, help="runs traced at once")
    ap.add_argument("--json", default=None, help="default: OUT/trace.json")
    a = ap.parse_args(argv)
    t0 = time.time()
    from concurrent.futures import ProcessPoolExecutor

    todo = [(d, lin) for d in a.designs for lin in a.linearizations.split(",")]
    with ProcessPoolExecutor(max_workers=max(1, a.jobs)) as ex:
        futs = [ex.submit(_timed_run, a.build, a.pack, a.out, d, lin, a.cycles, a.refill,
                          a.keep_log) for d, lin in todo]
        reps = [f.result() for f in futs]
    runs = {}
    for (d, lin), rep in zip(todo, reps, strict=True):
        runs[f"{d}-{lin}"] = rep
        c = rep["check_vs_icount"]
        p = rep["parts"]
        print(f"trace {d}-{lin}: {rep['cycles_traced']} cycles, "
              f"TU+8 {p['tu_and_updates']['instructions']:,} instr / "
              f"{p['tu_and_updates']['cycles']:,} cycles, INS step "
              f"{p['ins_step']['instructions']:,} / {p['ins_step']['cycles']:,}; vs icount: "
              f"{c['calls_compared']} calls, max |diff| {c['max_abs_diff']} "
              f"({'ok' if c['within_tolerance'] else 'MISMATCH'}) [{rep['seconds']} s]")
    out = dict(tool="igi.target.trace", refill_cycles=a.refill, cycles_per_run=a.cycles,
               seconds=round(time.time() - t0, 1), runs=runs)
    path = a.json or os.path.join(a.out, "trace.json")
    with open(path, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print(f"written {path} ({out['seconds']} s)")
    bad = [k for k, r in runs.items() if not r["check_vs_icount"]["within_tolerance"]]
    return 1 if bad else 0


if __name__ == "__main__":
    import sys
    sys.exit(main())
