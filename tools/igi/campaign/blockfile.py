"""The campaign block file (version 2): what one igi-campaign-block process writes.

    line 1: "IGICAMP 1\\n"
    line 2: the header, one JSON object on one line, then "\\n"
    then the arrays: raw IEEE-754 binary64, little-endian, concatenated in the order of the
    header's "arrays" list; each array's "offset" counts bytes from the first byte after
    line 2; row-major.

read_block checks everything the reduction relies on (magic, version, the header's keys and
types, each array's name, shape and offset, the total size) and raises BlockError naming the
file and what is wrong; write_block is the inverse (the tests' synthetic blocks, the fake
worker).  The format is the one docs/campaign.md and host_sim/campaign_block.h describe;
the C writer is host_sim/campaign_block.c.

Version 2 (design D): the header's "groups" is per design ({design: {group: [state
indices]}}, the groups of GROUP_NAMES the design has, in that order: D alone has
"accelerometer"), each design's sum_nees_group has one column per group of its own, and
every design carries the baro measurement's NIS sums (sum_nis_baro, n_baro; zeros for a
design the host feeds no baro).  A version-1 reader refuses a version-2 block by its
version, and this reader a version-1 block.
"""

import json

import numpy as np

MAGIC = b"IGICAMP 1\n"
FORMAT = "igi-campaign-block"
VERSION = 2
DESIGNS = ("A", "B", "C", "D")
GROUP_NAMES = ("position", "velocity", "attitude", "clock", "altimeter", "accelerometer")
MEASUREMENTS = ("pr", "prr", "baro")
N_NONE = 6
NONE_STATES = ("dlon", "dlat", "dh", "dve", "dvn", "dvz")

_HEADER_TYPES = {
    "format": str, "version": int, "software_version": str, "precision": str,
    "scenario": str, "sets": list, "linearization": str, "designs": list,
    "seed_first": int, "seed_count": int, "n_ok": int, "runs": list, "n_cycles": int,
    "windows": dict, "states": dict, "groups": dict, "run_fields": list, "arrays": list,
}


class BlockError(Exception):
    """A block file that does not follow the format; the message names the file."""


def expected_arrays(header):
    """[(name, shape)] of every array a block with this header must hold, in a fixed order
    (the order the writer uses; the reader accepts any order the header lists)."""
    k = header["n_cycles"]
    out = [("cycle_t_s", (k,)), ("cycle_jammed", (k,)), ("cycle_ft_per_rad_e", (k,)),
           ("cycle_ft_per_rad_n", (k,))]
    for d in header["designs"]:
        n = len(header["states"][d])
        for what in ("sum_err", "sum_err2", "sum_var", "sum_nees1"):
            out.append(("%s.%s" % (d, what), (k, n)))
        out.append(("%s.sum_nees_group" % d, (k, len(header["groups"][d]))))
        for m in MEASUREMENTS:
            out.append(("%s.sum_nis_%s" % (d, m), (k,)))
            out.append(("%s.n_%s" % (d, m), (k,)))
    out.append(("none.sum_err", (k, N_NONE)))
    out.append(("none.sum_err2", (k, N_NONE)))
    out.append(("runs", (header["seed_count"], len(header["run_fields"]))))
    return out


class Block:
    """A block read from a file: .header (dict), .arrays (name -> float64 ndarray)."""

    def __init__(self, header, arrays):
        self.header = header
        self.arrays = arrays

    def __getitem__(self, name):
        return self.arrays[name]


def _fail(where, msg):
    raise BlockError("%s: %s" % (where, msg))


def check_groups(g, n_states, design, where, error=None):
    """A design's groups: {name: [indices]} with names of GROUP_NAMES in that order, the
    first five always there, indices distinct states of the design; error (BlockError by
    default; the covariance file's reader passes its own) naming where, otherwise."""
    def _fail(where, msg):
        raise (error or BlockError)("%s: %s" % (where, msg))

    if not isinstance(g, dict):
        _fail(where, "header groups has no object for design %s" % design)
    names = list(g)
    if (names[:5] != list(GROUP_NAMES[:5]) or any(x not in GROUP_NAMES for x in names)
            or names != [x for x in GROUP_NAMES if x in g]):
        _fail(where, "header groups of design %s are %s, not the groups %s in order"
              % (design, names, ", ".join(GROUP_NAMES)))
    for name, idx in g.items():
        if (not isinstance(idx, list) or not idx or len(idx) > 3
                or any(isinstance(i, bool) or not isinstance(i, int) or not 0 <= i < n_states
                       for i in idx) or len(set(idx)) != len(idx)):
            _fail(where, "header groups.%s.%s is not 1 to 3 distinct state indices of %d"
                  % (design, name, n_states))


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
        _fail(where, "block version %r, this reader knows version %d" % (h["version"], VERSION))
    if h["precision"] not in ("double", "float"):
        _fail(where, "header precision %r is not double or float" % h["precision"])
    d = h["designs"]
    if not d or any(x not in DESIGNS for x in d) or list(d) != sorted(set(d)):
        _fail(where, "header designs %r is not a non-empty subset of A,B,C,D in order" % (d,))
    if h["seed_count"] < 1 or h["seed_first"] < 0:
        _fail(where, "header seed_first %r / seed_count %r out of range"
              % (h["seed_first"], h["seed_count"]))
    if h["n_cycles"] < 0:
        _fail(where, "header n_cycles %r is negative" % h["n_cycles"])
    runs = h["runs"]
    if len(runs) != h["seed_count"]:
        _fail(where, "header has %d runs for seed_count %d" % (len(runs), h["seed_count"]))
    n_ok = 0
    for i, r in enumerate(runs):
        if (not isinstance(r, dict) or r.get("seed") != h["seed_first"] + i
                or r.get("status") not in ("ok", "failed")):
            _fail(where, "header runs[%d] is not {seed: %d, status: ok|failed, error}"
                  % (i, h["seed_first"] + i))
        if r["status"] == "ok":
            n_ok += 1
        elif not isinstance(r.get("error"), str):
            _fail(where, "header runs[%d] failed without an error message" % i)
    if n_ok != h["n_ok"]:
        _fail(where, "header n_ok %d but %d runs are ok" % (h["n_ok"], n_ok))
    for x in d:
        if not isinstance(h["states"].get(x), list) or not h["states"][x]:
            _fail(where, "header states has no list for design %s" % x)
        check_groups(h["groups"].get(x), len(h["states"][x]), x, where)
    if not all(isinstance(f, str) for f in h["run_fields"]) or "seed" not in h["run_fields"]:
        _fail(where, "header run_fields must be names and include 'seed'")
    w = h["windows"]
    if "pre_jam_start_s" not in w or not isinstance(w.get("jam"), list):
        _fail(where, "header windows needs pre_jam_start_s and jam")
    for j in w["jam"]:
        if not (isinstance(j, list) and len(j) == 2):
            _fail(where, "header windows.jam entries must be [start_s, end_s]")


def parse_container(data, where, magic, kind, check_header, expected):
    """(header, {name: float64 ndarray}) from the bytes of a container file: the framing
    every igi binary output shares (a magic line, one JSON header line, little-endian
    binary64 arrays concatenated at the header's offsets).  magic: the first line's bytes;
    kind: what the file should be, for the messages; check_header(h, where) raises
    BlockError for a bad header; expected(h): [(name, shape)] of the arrays it must hold.
    BlockError (naming where) when the bytes are not such a file."""
    if not data.startswith(magic):
        _fail(where, "not %s (first line is not '%s')"
              % (kind, magic.decode("ascii").strip()))
    nl = data.find(b"\n", len(magic))
    if nl < 0:
        _fail(where, "header line is not terminated")
    try:
        h = json.loads(data[len(magic):nl].decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as e:
        _fail(where, "header is not JSON: %s" % e)
    if not isinstance(h, dict):
        _fail(where, "header is not a JSON object")
    check_header(h, where)
    if not isinstance(h.get("arrays"), list):
        _fail(where, "header has no list 'arrays'")
    body = memoryview(data)[nl + 1:]
    listed = {}
    pos = 0
    for i, a in enumerate(h["arrays"]):
        if (not isinstance(a, dict) or not isinstance(a.get("name"), str)
                or not isinstance(a.get("shape"), list) or not isinstance(a.get("offset"), int)):
            _fail(where, "header arrays[%d] is not {name, shape, offset}" % i)
        if a["name"] in listed:
            _fail(where, "array %s listed twice" % a["name"])
        if a["offset"] != pos:
            _fail(where, "array %s at offset %d, expected %d (arrays are concatenated)"
                  % (a["name"], a["offset"], pos))
        count = 1
        for s in a["shape"]:
            if isinstance(s, bool) or not isinstance(s, int) or s < 0:
                _fail(where, "array %s has a bad shape %r" % (a["name"], a["shape"]))
            count *= s
        listed[a["name"]] = (tuple(a["shape"]), pos, count)
        pos += 8 * count
    if pos != len(body):
        _fail(where, "arrays need %d bytes after the header, the file has %d"
              % (pos, len(body)))
    arrays = {}
    for name, shape in expected(h):
        if name not in listed:
            _fail(where, "array %s is missing" % name)
        got, off, count = listed[name]
        if got != shape:
            _fail(where, "array %s has shape %s, expected %s" % (name, list(got), list(shape)))
        arrays[name] = np.frombuffer(body, dtype="<f8", count=count, offset=off).reshape(shape)
    extra = sorted(set(listed) - set(arrays))
    if extra:
        _fail(where, "unknown arrays %s" % ", ".join(extra))
    return h, arrays


def parse_block(data, where="<block>"):
    """A Block from the bytes of a block file; BlockError when they are not one."""
    h, arrays = parse_container(data, where, MAGIC, "a campaign block", _check_header,
                                expected_arrays)
    return Block(h, arrays)


def read_block(path):
    """The Block in the file path (BlockError, naming path, when it is not a valid one)."""
    try:
        with open(path, "rb") as fh:
            data = fh.read()
    except OSError as e:
        raise BlockError("%s: cannot read: %s" % (path, e.strerror)) from e
    return parse_block(data, path)


def write_container(magic, header, arrays, expected):
    """The bytes of a container file (parse_container's inverse): header without "arrays",
    which is filled in here in the order of expected(header) ([(name, shape)]), and arrays
    (name -> array of that shape)."""
    h = dict(header)
    layout = []
    chunks = []
    pos = 0
    for name, shape in expected(h):
        a = np.ascontiguousarray(np.asarray(arrays[name], dtype="<f8"))
        if a.shape != shape:
            raise ValueError("array %s has shape %s, expected %s" % (name, a.shape, shape))
        layout.append({"name": name, "shape": list(shape), "offset": pos})
        chunks.append(a.tobytes())
        pos += a.nbytes
    h["arrays"] = layout
    head = json.dumps(h, separators=(",", ":"), allow_nan=False).encode("utf-8")
    return magic + head + b"\n" + b"".join(chunks)


def write_block(header, arrays):
    """The bytes of a block file: header (without "arrays", which is filled in here in the
    expected_arrays order) and arrays (name -> array of the expected shape)."""
    return write_container(MAGIC, header, arrays, expected_arrays)
