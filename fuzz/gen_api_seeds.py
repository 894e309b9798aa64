#!/usr/bin/env python3
"""Write the hand-made seed inputs of the filter API harness.

fuzz/fuzz_filter_api.c reads an input as a sequence of operations, each an
operation byte (its value modulo 11 picks the call) followed by the bytes
of its arguments.  Every argument value starts with a tag byte: 0 the
nominal value, 1 nominal + step * (next byte - 128), 2 nominal scaled by
2^((next byte - 128) / 8), 3 the raw bytes of the type.  These seeds are
the flights the decoder was made for -- configure, init, 10 Hz INS steps,
time updates every 0.5 s, measurements (design D's baro altitude too),
feedback, readouts -- for each design and linearization, plus a few
sequences out of order, so that the
fuzzer starts from deep states instead of having to find them.

    python3 fuzz/gen_api_seeds.py fuzz/corpus/filter_api
"""
import pathlib
import sys

OP_INIT, OP_CONFIG, OP_INS, OP_TU, OP_PR, OP_PRR, OP_PR_RAW, OP_PRR_RAW = range(8)
OP_FEEDBACK, OP_READOUT, OP_BARO = 8, 9, 10
NOMINAL = 0
STEP = 1


def config(design, legacy):
    """Default configuration of design 0..3 (A, B, C, D), one linearization."""
    return [OP_CONFIG, 0, 1, design, 1 if legacy else 0]


def init():
    """Init at the nominal navigation state, t = 0."""
    return [OP_INIT] + [NOMINAL] * 7 + [0]


def ins(step_code=9):
    """One INS step of (1 + step_code) * 10 ms at the filter's own state."""
    return [OP_INS, step_code] + [NOMINAL] * 7 + [NOMINAL] + [NOMINAL] * 3


def meas(op, resid=140):
    """A measurement of the nominal satellite, residual (resid - 128) steps."""
    return [op, 0] + [NOMINAL] * 6 + [STEP, resid]


def readout():
    return [OP_READOUT, 17] + [NOMINAL] * 6


def flight(design, legacy, cycles=6):
    out = config(design, legacy) + init()
    for c in range(cycles):
        for _ in range(5):
            out += ins()
        out += [OP_TU]
        out += meas(OP_PR, 120 + c) + meas(OP_PRR, 130) + meas(OP_PR_RAW, 125)
        out += meas(OP_PRR_RAW, 131)
        if design == 3:
            out += [OP_BARO, 0, STEP, 120 + 3 * c]
        if c % 2:
            out += [OP_FEEDBACK, 0x1F]
        out += readout()
    return out


def seeds():
    """(name, bytes) of every seed."""
    out = []
    for d, letter in enumerate("ABCD"):
        for legacy in (False, True):
            lin = "legacy" if legacy else "best_estimate"
            out.append((f"flight_{letter}_{lin}", flight(d, legacy)))
    out.append(("calls_before_init", [OP_INS, 9] + [0] * 11 + [OP_TU] + meas(OP_PR)
                + readout() + [OP_FEEDBACK, 0x1F]))
    out.append(("measurement_pending", config(0, False) + init() + ins() + meas(OP_PR)
                + [OP_FEEDBACK, 0x3F]))
    out.append(("baro_out_of_order", config(3, False) + init() + ins() + [OP_BARO, 0, STEP, 140]
                + [OP_TU, OP_BARO, 0xF9, STEP, 140, OP_BARO, 0, 3, 0, 0, 0xC0, 0x7F, 0, 0, 0, 0]
                + readout()))
    out.append(("config_edits", config(2, False) + [OP_CONFIG, 3, 0, 0, 5, STEP, 200, 0, 40,
                                                    3, 0, 0, 0xC0, 0x7F, 0, 0, 0, 0]
                + init() + ins() + [OP_TU] + readout()))
    return out


def main(argv=None):
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1:
        sys.stderr.write("usage: gen_api_seeds.py OUT_DIR\n")
        return 2
    d = pathlib.Path(args[0])
    d.mkdir(parents=True, exist_ok=True)
    for name, data in seeds():
        (d / name).write_bytes(bytes(data))
    return 0


if __name__ == "__main__":
    sys.exit(main())
