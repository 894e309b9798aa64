"""The covariance-analysis file (version 2): what igi-covariance writes.

The framing is the campaign block's (igi.campaign.blockfile.parse_container): line 1
"IGICOV 1\\n", line 2 one JSON header object, then little-endian binary64 arrays
concatenated at the header's offsets, row-major.  Header keys: format "igi-covariance",
version 2, software_version, scenario, sets, linearization, designs (a subset of A, B, C, D
in order; D is igi's design, not the report's), n_cycles K, windows {pre_jam_start_s, jam:
[[start_s, end_s], ...]}, states {D: [names]}, groups {D: {group: [state indices]}} (the
campaign block's, version 2: position, velocity, attitude, clock, altimeter, and for D
accelerometer), sources [{name, group, kind}] (S of them; the measurement noises "pr
noise", "rr noise", "baro noise", the last D's alone), arrays.

Arrays (K the after-update rows of the 5-s cycles; n a design's states):
    cycle_t_s, cycle_jammed, cycle_ft_per_rad_e, cycle_ft_per_rad_n      [K]
    D.mean_err [K][n]      mean estimation error (deterministic inputs, non-drawn values)
    D.var_src [K][S][n]    each source's contribution to each state's error variance
    D.var_total [K][n]     their sum, as the engine added it
    D.filter_var [K][n]    the filter's own P_ii
    D.nees_pred [K][G]     E[e_g^T P_g^-1 e_g] per group of the design (G of them, in
                           the header's order), mean included
    none.mean_err [K][6], none.var_src [K][S][6]   the unaided INS (dlon .. dvz)
and optionally the before-update rows of any per-cycle array as <name>_before and
none.var_total [K][6].

read_cov checks the framing, the header, every shape, and that the contributions add up
to the totals (sum over sources of var_src = var_total within SUM_RTOL); it raises
CovError naming the file and what is wrong.  write_cov is the inverse (the synthetic
generator, the tests).
"""

import numpy as np

from igi.campaign import blockfile

MAGIC = b"IGICOV 1\n"
FORMAT = "igi-covariance"
VERSION = 2
DESIGNS = blockfile.DESIGNS
GROUP_NAMES = blockfile.GROUP_NAMES
NONE_STATES = blockfile.NONE_STATES
# The budget's source groups (Table 2-5's grouping), in the order the tables list them.
SOURCE_GROUPS = ("initial navigation", "gyro", "accelerometer", "gravity", "altimeter e_po",
                 "altimeter e_hsf", "altimeter c_sp", "altimeter tau_b", "clock",
                 "measurement noise")
KINDS = {0: "initial", 1: "noise", 2: "measurement", "initial": "initial", "noise": "noise",
         "measurement": "measurement"}
# Contributions must add to the total within this relative tolerance (of the total, plus
# an absolute floor relative to the largest total of the state): the engine adds the same
# numbers, only the order of the additions differs.
SUM_RTOL = 1e-9

_HEADER_TYPES = {
    "format": str, "version": int, "software_version": str, "scenario": str, "sets": list,
    "linearization": str, "designs": list, "n_cycles": int, "windows": dict,
    "states": dict, "groups": dict, "sources": list,
}
_CYCLE = ("cycle_t_s", "cycle_jammed", "cycle_ft_per_rad_e", "cycle_ft_per_rad_n")


class CovError(Exception):
    """A covariance file that does not follow the format or whose contributions do not add
    up; the message names the file."""


def _fail(where, msg):
    raise CovError("%s: %s" % (where, msg))


def _check_header(h, where):
    for key, typ in _HEADER_TYPES.items():
        if key not in h:
            _fail(where, "header has no key '%s'" % key)
        v = h[key]
        if typ is int and (isinstance(v, bool) or not isinstance(v, int)):
            _fail(where, "header key '%s' must be an integer, got %r" % (key, v))
        if typ is not int and not isinstance(v, typ):
            _fail(where, "header key '%s' must be a %s" % (key, typ.__name__))
    if h["format"] != FORMAT:
        _fail(where, "header format is %r, not %r" % (h["format"], FORMAT))
    if h["version"] != VERSION:
        _fail(where, "file version %r, this reader knows version %d" % (h["version"], VERSION))
    d = h["designs"]
    if not d or any(x not in DESIGNS for x in d) or list(d) != sorted(set(d)):
        _fail(where, "header designs %r is not a non-empty subset of A,B,C,D in order" % (d,))
    if h["n_cycles"] < 1:
        _fail(where, "header n_cycles %r is not positive" % h["n_cycles"])
    for x in d:
        st = h["states"].get(x)
        if not isinstance(st, list) or not st or not all(isinstance(s, str) for s in st):
            _fail(where, "header states has no list of names for design %s" % x)
    for x in d:
        blockfile.check_groups(h["groups"].get(x), len(h["states"][x]), x, where, CovError)
    if not h["sources"]:
        _fail(where, "header sources is empty")
    names = set()
    for i, s in enumerate(h["sources"]):
        if (not isinstance(s, dict) or not isinstance(s.get("name"), str)
                or not isinstance(s.get("group"), str) or s.get("kind") not in KINDS):
            _fail(where, "header sources[%d] is not {name, group, kind}" % i)
        if s["group"] not in SOURCE_GROUPS:
            _fail(where, "header sources[%d] (%s) has the unknown group %r"
                  % (i, s["name"], s["group"]))
        if s["name"] in names:
            _fail(where, "header sources[%d]: the name %r is listed twice" % (i, s["name"]))
        names.add(s["name"])
    w = h["windows"]
    if "pre_jam_start_s" not in w or not isinstance(w.get("jam"), list):
        _fail(where, "header windows needs pre_jam_start_s and jam")
    for j in w["jam"]:
        if not (isinstance(j, list) and len(j) == 2 and all(isinstance(v, (int, float))
                                                            for v in j)):
            _fail(where, "header windows.jam entries must be [start_s, end_s]")


def required_arrays(h):
    """[(name, shape)] every file with this header must hold, in the writer's order."""
    k = h["n_cycles"]
    s = len(h["sources"])
    out = [(name, (k,)) for name in _CYCLE]
    for d in h["designs"]:
        n = len(h["states"][d])
        out += [(d + ".mean_err", (k, n)), (d + ".var_src", (k, s, n)),
                (d + ".var_total", (k, n)), (d + ".filter_var", (k, n)),
                (d + ".nees_pred", (k, len(h["groups"][d])))]
    out += [("none.mean_err", (k, len(NONE_STATES))),
            ("none.var_src", (k, s, len(NONE_STATES)))]
    return out


def _expected(h):
    """The required arrays and the optional ones the header lists (*_before rows of any
    per-cycle array of the same shape; none.var_total)."""
    req = required_arrays(h)
    listed = {a.get("name") for a in h.get("arrays", []) if isinstance(a, dict)}
    opt = []
    for name, shape in req:
        if name + "_before" in listed:
            opt.append((name + "_before", shape))
    if "none.var_total" in listed:
        opt.append(("none.var_total", (h["n_cycles"], len(NONE_STATES))))
    return req + opt


class CovFile:
    """A covariance file read and checked: .header (dict), .arrays (name -> ndarray),
    .path; item access by array name."""

    def __init__(self, header, arrays, path="<covariance>"):
        self.header = header
        self.arrays = arrays
        self.path = path

    def __getitem__(self, name):
        return self.arrays[name]

    @property
    def designs(self):
        return list(self.header["designs"])

    @property
    def sources(self):
        return self.header["sources"]

    def states(self, d):
        return list(self.header["states"][d])

    def group_indices(self, d):
        """[(group name, [state indices])] of design d in the header's (GROUP_NAMES) order:
        the columns of D.nees_pred."""
        return [(name, list(idx)) for name, idx in self.header["groups"][d].items()]


def check_sums(header, arrays, where):
    """CovError unless, for every design (and the INS when it carries none.var_total), the
    sum over sources of var_src equals var_total within SUM_RTOL."""
    pairs = [(d + ".var_src", d + ".var_total") for d in header["designs"]]
    if "none.var_total" in arrays:
        pairs.append(("none.var_src", "none.var_total"))
    for src, tot in pairs:
        vs, vt = arrays[src], arrays[tot]
        if not (np.all(np.isfinite(vs)) and np.all(np.isfinite(vt))):
            _fail(where, "%s or %s holds a NaN or an infinity" % (src, tot))
        neg = vs < -SUM_RTOL * np.max(np.abs(vt), axis=0, keepdims=True)[:, None, :]
        if np.any(neg):
            k, s, i = np.argwhere(neg)[0]
            _fail(where, "%s[%d][%d][%d] = %r: a variance contribution is negative"
                  % (src, k, s, i, float(vs[k, s, i])))
        total = np.sum(vs, axis=1)
        floor = SUM_RTOL * np.max(np.abs(vt), axis=0, keepdims=True)
        bad = np.abs(total - vt) > SUM_RTOL * np.abs(vt) + floor
        if np.any(bad):
            k, i = np.argwhere(bad)[0]
            _fail(where, "the contributions do not add up: sum over sources of %s[%d][.][%d] "
                  "= %.17g but %s[%d][%d] = %.17g (relative difference %.3g, tolerance %g)"
                  % (src, k, i, total[k, i], tot, k, i, vt[k, i],
                     abs(total[k, i] - vt[k, i]) / max(abs(vt[k, i]), 1e-300), SUM_RTOL))


def parse_cov(data, where="<covariance>"):
    """A CovFile from the bytes of a covariance file (CovError when they are not one or the
    contributions do not add up)."""
    try:
        h, arrays = blockfile.parse_container(data, where, MAGIC, "a covariance file",
                                              _check_header, _expected)
    except blockfile.BlockError as e:
        raise CovError(str(e)) from e
    check_sums(h, arrays, where)
    return CovFile(h, arrays, where)


def read_cov(path):
    """The CovFile in path (CovError naming path when it cannot be read or is not valid)."""
    try:
        with open(path, "rb") as fh:
            data = fh.read()
    except OSError as e:
        raise CovError("%s: cannot read: %s" % (path, e.strerror)) from e
    return parse_cov(data, path)


def write_cov(header, arrays):
    """The bytes of a covariance file: header without "arrays" and arrays (name -> array)
    holding the required arrays and any optional ones (named as _expected names them)."""
    h = dict(header)
    names = [n for n, _ in required_arrays(h)]
    h["arrays"] = [{"name": n} for n in names] + [{"name": n} for n in sorted(arrays)
                                                  if n not in names]
    exp = _expected(h)
    del h["arrays"]
    return blockfile.write_container(MAGIC, h, arrays, lambda _h: exp)
