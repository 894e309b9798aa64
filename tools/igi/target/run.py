"""Compare the host replay with the target replay, value by value.

Builds and runs nothing: it reads the out_<D>.bin files that igi-replay wrote
on the host and under qemu (firmware/target/replay/replay_format.h) and
compares every state estimate and 1-sigma, before and after the update, at
every cycle -- and every other value of the record (the corrected navigation
solution, each measurement's prediction, residual, innovation variance and
normalized innovation, and design D's baro measurement) plus every call's
status.

    python3 tools/target_run.py --host build/out/target/host-float \\
        --target build/out/target/arm-m4f --json build/out/target/compare_arm-m4f.json

Files are out_<design>-<linearization>.bin (e.g. out_A-legacy.bin); every
pair present is compared.

Per design it reports the largest absolute and relative differences, the
largest difference in units in the last place, the number of values whose
bits differ, and bit_identical (every byte of every record equal).  Exit
status 0 when the comparison could be made (whether or not bit-identical;
--require-identical makes a difference an error), 1 on missing or
inconsistent files.
"""

import argparse
import json
import os
import struct
import sys

import numpy as np

from igi.stream import LINEARIZATIONS

MAGIC = b"IGIRPO1\0"
FORMAT_VERSION = 3
STATES = 20
NAME_BYTES = 16
HEADER_BYTES = 64 + STATES * NAME_BYTES
MAX_MEAS = 8
N_REALS = 1 + 4 * STATES + 6 + 4 * MAX_MEAS + 4
NAV_NAMES = ["lat_rad", "lon_rad", "alt_ft", "ve_fps", "vn_fps", "vu_fps"]
MEAS_NAMES = ["predicted", "residual", "innov_var", "norm_innov"]
DESIGNS = {1: "A", 2: "B", 3: "C", 4: "D"}


def read_out(path):
    """Header dict and (heads uint32[n, 8], values real[n, N_REALS], raw bytes)."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < HEADER_BYTES or data[:8] != MAGIC:
        raise ValueError(f"{path}: not an igi-replay output file")
    (version, real_bytes, design, n_states, lin, rec_bytes, sz_filter, sz_work,
     sz_cfg, sz_est) = struct.unpack_from("<10I", data, 8)
    platform = data[48:64].split(b"\0")[0].decode()
    names = [data[64 + NAME_BYTES * i:64 + NAME_BYTES * (i + 1)].split(b"\0")[0].decode()
             for i in range(STATES)]
    if (version != FORMAT_VERSION or real_bytes not in (4, 8)
            or rec_bytes != 32 + real_bytes * N_REALS):
        raise ValueError(f"{path}: unsupported format (version {version}, real {real_bytes})")
    body = data[HEADER_BYTES:]
    if len(body) % rec_bytes:
        raise ValueError(f"{path}: truncated record")
    n = len(body) // rec_bytes
    rec = np.frombuffer(body, dtype=np.uint8).reshape(n, rec_bytes)
    heads = rec[:, :32].copy().view("<u4").reshape(n, 8)
    dt = "<f4" if real_bytes == 4 else "<f8"
    values = rec[:, 32:].copy().view(dt).reshape(n, N_REALS)
    head = dict(version=version, real_bytes=real_bytes, design=DESIGNS.get(design, "?"),
                n_states=n_states, linearization=lin, sizeof_igi_filter=sz_filter,
                sizeof_igi_ud_work=sz_work, sizeof_igi_filter_config=sz_cfg,
                sizeof_igi_filter_estimate=sz_est, platform=platform,
                state_names=names[:n_states], records=n)
    return head, heads, values, body


def value_names(state_names):
    names = ["t_s"]
    pad = state_names + [f"unused{i}" for i in range(len(state_names), STATES)]
    for block in ("x_pre", "sigma_pre", "x_post", "sigma_post"):
        names += [f"{block}.{s}" for s in pad]
    names += [f"corrected.{s}" for s in NAV_NAMES]
    for i in range(MAX_MEAS):
        names += [f"meas{i + 1}.{s}" for s in MEAS_NAMES]
    names += [f"baro.{s}" for s in MEAS_NAMES]
    return names


def ulp_distance(a, b):
    """Units in the last place between two equal-typed arrays: the distance of
    their bit patterns on the monotone integer line of IEEE-754 values."""
    nb = 8 * a.dtype.itemsize
    ut = "u%d" % a.dtype.itemsize

    def line(x):
        u = x.view(ut).astype(np.uint64)
        mag = (u & np.uint64((1 << (nb - 1)) - 1)).astype(np.int64)
        neg = (u >> np.uint64(nb - 1)) != 0
        return np.where(neg, -mag, mag)

    return np.abs(line(a) - line(b))


def stats(h, t, mask, names):
    """Difference statistics over the masked columns of two value arrays."""
    hv = h[:, mask]
    tv = t[:, mask]
    bits_h = hv.copy().view("u%d" % hv.dtype.itemsize)
    bits_t = tv.copy().view("u%d" % tv.dtype.itemsize)
    differ = bits_h != bits_t
    hd = hv.astype(np.float64)
    td = tv.astype(np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):
        absd = np.abs(hd - td)
        scale = np.maximum(np.abs(hd), np.abs(td))
        reld = np.where(scale > 0, absd / np.where(scale > 0, scale, 1.0), 0.0)
    absd = np.where(differ, absd, 0.0)
    reld = np.where(differ, reld, 0.0)
    ulps = np.where(differ, ulp_distance(hv.copy(), tv.copy()), 0)
    out = dict(values=int(hv.size), differing=int(differ.sum()),
               max_abs_diff=float(np.nanmax(absd)) if absd.size else 0.0,
               max_rel_diff=float(np.nanmax(reld)) if reld.size else 0.0,
               max_ulp_diff=int(ulps.max()) if ulps.size else 0)
    if out["differing"]:
        col_names = [n for n, m in zip(names, mask, strict=True) if m]
        r, c = np.unravel_index(int(np.nanargmax(absd)), absd.shape)
        out["max_abs_at"] = dict(cycle=int(r + 1), value=col_names[c],
                                 host=float(hd[r, c]), target=float(td[r, c]))
        r, c = np.unravel_index(int(np.nanargmax(reld)), reld.shape)
        out["max_rel_at"] = dict(cycle=int(r + 1), value=col_names[c],
                                 host=float(hd[r, c]), target=float(td[r, c]))
        first = np.argwhere(differ)[0]
        out["first_difference"] = dict(cycle=int(first[0] + 1), value=col_names[first[1]])
    return out


def compare(host_path, target_path):
    hh, hheads, hvals, hbody = read_out(host_path)
    th, theads, tvals, tbody = read_out(target_path)
    problems = []
    for key in ("real_bytes", "design", "n_states", "linearization", "records"):
        if hh[key] != th[key]:
            problems.append(f"{key}: host {hh[key]} target {th[key]}")
    if problems:
        raise ValueError(f"{host_path} vs {target_path}: " + "; ".join(problems))
    n = hh["n_states"]
    names = value_names(hh["state_names"])
    state_mask = np.zeros(N_REALS, dtype=bool)
    for base in (1, 1 + STATES, 1 + 2 * STATES, 1 + 3 * STATES):
        state_mask[base:base + n] = True
    est_mask = state_mask.copy()
    est_mask[1:1 + STATES] = False
    est_mask[1 + 2 * STATES:1 + 3 * STATES] = False
    sig_mask = state_mask & ~est_mask
    all_mask = np.ones(N_REALS, dtype=bool)
    res = dict(design=hh["design"], host_platform=hh["platform"],
               target_platform=th["platform"], real_bytes=hh["real_bytes"],
               cycles=hh["records"], n_states=n,
               sizeof_igi_filter_host=hh["sizeof_igi_filter"],
               sizeof_igi_filter_target=th["sizeof_igi_filter"])
    res["states_and_sigmas"] = stats(hvals, tvals, state_mask, names)
    res["estimates"] = stats(hvals, tvals, est_mask & state_mask, names)
    res["sigmas"] = stats(hvals, tvals, sig_mask, names)
    res["all_values"] = stats(hvals, tvals, all_mask, names)
    res["status_words_equal"] = bool(np.array_equal(hheads, theads))
    res["bit_identical"] = hbody == tbody
    res["max_abs_diff_vs_host"] = res["states_and_sigmas"]["max_abs_diff"]
    res["max_rel_diff_vs_host"] = res["states_and_sigmas"]["max_rel_diff"]
    res["differing_values"] = res["all_values"]["differing"]
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--host", required=True, help="directory of the host replay's out_<D>.bin")
    ap.add_argument("--target", required=True, help="directory of the target replay's out_<D>.bin")
    ap.add_argument("--designs", default="ABCD")
    ap.add_argument("--json", help="write the comparison here")
    ap.add_argument("--label", default="", help="name of the comparison (e.g. arm-m4f)")
    ap.add_argument("--require-identical", action="store_true",
                    help="exit 2 unless every design is bit-identical")
    args = ap.parse_args()

    results = {}
    for d in args.designs:
        for lin in LINEARIZATIONS:
            tag = f"{d}-{lin}"
            hp = os.path.join(args.host, f"out_{tag}.bin")
            tp = os.path.join(args.target, f"out_{tag}.bin")
            if not os.path.exists(hp) and not os.path.exists(tp):
                continue
            try:
                results[tag] = compare(hp, tp)
            except (OSError, ValueError) as e:
                print(f"target_run: {e}", file=sys.stderr)
                return 1
            results[tag]["linearization"] = lin
    if not results:
        print(f"target_run: no out_<design>-<linearization>.bin in {args.host}", file=sys.stderr)
        return 1

    label = args.label or os.path.basename(os.path.normpath(args.target))
    if args.json:
        os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
        with open(args.json, "w") as f:
            json.dump(dict(label=label, host_dir=args.host, target_dir=args.target,
                           designs=results), f, indent=2)
            f.write("\n")
    first = next(iter(results.values()))
    print(f"host ({first['host_platform']}) vs target ({first['target_platform']}), "
          f"{8 * first['real_bytes']}-bit reals, {label}")
    hdr = (f"{'design':16} {'cycles':>6} {'values':>7} {'differ':>7} {'max |diff|':>11} "
           f"{'max rel':>9} {'max ulp':>7} {'status':>6} {'bit-identical':>13}")
    print(hdr)
    print("-" * len(hdr))
    for d, r in results.items():
        s = r["all_values"]
        print(f"{d:16} {r['cycles']:6d} {s['values']:7d} {s['differing']:7d} "
              f"{s['max_abs_diff']:11.3g} {s['max_rel_diff']:9.3g} {s['max_ulp_diff']:7d} "
              f"{'same' if r['status_words_equal'] else 'DIFF':>6} "
              f"{'yes' if r['bit_identical'] else 'NO':>13}")
        ss = r["states_and_sigmas"]
        print(f"{'':16} states+sigmas: {ss['values']} values, {ss['differing']} differ, "
              f"max |diff| {ss['max_abs_diff']:.3g}, max rel {ss['max_rel_diff']:.3g}")
        if ss.get("max_abs_at"):
            a = ss["max_abs_at"]
            print(f"{'':16} largest at cycle {a['cycle']} {a['value']}: host {a['host']:.9g} "
                  f"target {a['target']:.9g}; first difference cycle "
                  f"{ss['first_difference']['cycle']} {ss['first_difference']['value']}")
    if args.require_identical and not all(r["bit_identical"] for r in results.values()):
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
