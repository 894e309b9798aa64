"""scenario.py -- read an igi scenario file (YAML) in Python, as host_sim/scenario.c does.

    import scenario
    sc = scenario.load("tools/scenarios/f4_mission.yaml")   # raises ScenarioError
    sc["sources"]["XAy"]["x0"]          # -30 arc sec, in rad
    sc["maneuvers"][1]["kind"]          # "figure_eight"

Values come back in the report's units (ft, s, rad, rad/s, ft/s^2, ...), with the
same conversions and the same checks, in the same order, as the C parser, so a
bad file gets the same "FILE:LINE: field 'x.y': what is wrong" message (YAML
syntax errors: same file, line and prefix; the wording of the problem is the
YAML library's).  The format is documented in docs/scenario.md.

Command line:
    python3 tools/scenario.py FILE...             check files, print OK or the error
    python3 tools/scenario.py --dump FILE         print the values as scenario_dump does
    python3 tools/scenario.py --compare-c EXE FILE...
                                                  run the C reader EXE (tests/scenario/
                                                  scenario_dump) on each FILE and compare
    python3 tools/scenario.py --epo-table         print the prescribed e_po table of
                                                  f4_mission.yaml (MODEL_NOTES 5.1)
"""
import math
import re
import subprocess
import sys

import yaml

# --- constants (host_sim/sim_types.h) -------------------------------------
FT_PER_NMI = 6076.115
G_FPS2 = 32.174
PI = 3.14159265358979323846
DEG = PI / 180.0
FT_PER_M = 1.0 / 0.3048
WGS84_A_FT = 6378137.0 * FT_PER_M             # as host_sim/sim_types.h
WGS84_GM_FT3S2 = 3.986004418e14 * FT_PER_M ** 3
CONST_NPLANE, CONST_PER_PLANE = 3, 8          # host_sim/constellation.h builds this shape
ARCSEC = DEG / 3600.0
ARCMIN = DEG / 60.0
UG_FPS2 = 1.0e-6 * G_FPS2
DEG_PER_HR = DEG / 3600.0
R_SPHERE_FT = 6378137.0 * (1.0 / 0.3048)

SIM_MAX_MANEUVERS = 128
SIM_MAX_JAM = 8
SIM_MAX_TABLE = 64
MAP_MAX_KEYS = 96
ALT_MIN_FT = -1000.0
ALT_MAX_FT = 100000.0
SPEED_MIN_FPS = 100.0
SPEED_MAX_FPS = 3000.0
FPA_MAX_DEG = 60.0
LOAD_MAX_G = 9.0
LOAD_MIN_G = -3.0
INF = float("inf")
DBL_MAX = sys.float_info.max
DBL_MIN = sys.float_info.min                  # the smallest normal double
DRAW_Z_MAX = 64.0                             # SIM_DRAW_Z_MAX (host_sim/scenario.h)
LITERAL_SHOWN = 64                            # longest literal quoted whole in a message

MODEL_NAMES = ["constant", "random_walk", "markov_time", "markov_dist", "dynamic"]
M_CONST, M_RW, M_MT, M_MD, M_DYN = (1 << i for i in range(5))
M_SRC = M_CONST | M_RW | M_MT | M_MD
RULES = ["given", "eq_2_15", "eq_2_16", "eq_2_17", "eq_2_18"]

ANGLE, RATE, GSENS, G2SENS, ACCEL, LENGTH, VEL, NONE, CSP, TIME = range(10)
STORED_UNITS = ["rad", "rad/s", "(rad/s)/(ft/s^2)", "(rad/s)/(ft/s^2)^2", "ft/s^2", "ft", "ft/s",
                "a ratio", "ft/(ft/s)^2", "s"]
DIM_NAMES = ["an angle", "an angular rate", "a g-sensitive drift", "a g^2-sensitive drift",
             "an acceleration", "a length", "a velocity", "a dimensionless value",
             "a static-pressure coefficient", "a time"]

# (name, dimension, allowed models, derivation) in Table 2-1 order
STATES = [
    ("dlon", ANGLE, M_DYN, "eq_2_16"), ("dlat", ANGLE, M_DYN, "eq_2_15"),
    ("dh", LENGTH, M_DYN, "eq_2_17"), ("dve", VEL, M_DYN, None), ("dvn", VEL, M_DYN, None),
    ("dvz", VEL, M_DYN, None), ("eps_e", ANGLE, M_DYN, None), ("eps_n", ANGLE, M_DYN, None),
    ("eps_z", ANGLE, M_DYN, None), ("e_hsf", NONE, M_SRC, None),
    ("da_hat", ACCEL, M_DYN, "eq_2_18"), ("tu", LENGTH, M_RW, None), ("bu", VEL, M_DYN, None),
    ("DXf", RATE, M_SRC, None), ("DYf", RATE, M_SRC, None), ("DZf", RATE, M_SRC, None),
    ("DXx", GSENS, M_SRC, None), ("DXy", GSENS, M_SRC, None), ("DYx", GSENS, M_SRC, None),
    ("DYy", GSENS, M_SRC, None), ("DZy", GSENS, M_SRC, None), ("DZz", GSENS, M_SRC, None),
    ("DXxy", G2SENS, M_SRC, None), ("DYxy", G2SENS, M_SRC, None), ("DZyz", G2SENS, M_SRC, None),
    ("GSFx", NONE, M_SRC, None), ("GSFy", NONE, M_SRC, None), ("GSFz", NONE, M_SRC, None),
    ("XGy", ANGLE, M_SRC, None), ("XGz", ANGLE, M_SRC, None), ("YGx", ANGLE, M_SRC, None),
    ("YGz", ANGLE, M_SRC, None), ("ZGx", ANGLE, M_SRC, None), ("ZGy", ANGLE, M_SRC, None),
    ("ABx", ACCEL, M_SRC, None), ("ABy", ACCEL, M_SRC, None), ("ABz", ACCEL, M_SRC, None),
    ("ASFx", NONE, M_SRC, None), ("ASFy", NONE, M_SRC, None), ("ASFz", NONE, M_SRC, None),
    ("XAy", ANGLE, M_SRC, None), ("XAz", ANGLE, M_SRC, None), ("YAx", ANGLE, M_SRC, None),
    ("YAz", ANGLE, M_SRC, None), ("ZAx", ANGLE, M_SRC, None), ("ZAy", ANGLE, M_SRC, None),
    ("e_po", LENGTH, M_SRC, None), ("dge", ACCEL, M_SRC, None), ("dgn", ACCEL, M_SRC, None),
    ("dgz", ACCEL, M_SRC, None), ("aging", ACCEL, M_SRC, None), ("tru", VEL, M_SRC, None),
    ("c_sp", CSP, M_SRC, None), ("tau_b", TIME, M_SRC, None),
]
STATE_NAMES = [s[0] for s in STATES]

UNITS = [
    (ANGLE, "rad", 1.0), (ANGLE, "deg", DEG), (ANGLE, "arcmin", ARCMIN), (ANGLE, "arcsec", ARCSEC),
    (RATE, "rad_s", 1.0), (RATE, "deg_hr", DEG_PER_HR),
    (GSENS, "rad_s_per_fps2", 1.0), (GSENS, "deg_hr_g", DEG_PER_HR / G_FPS2),
    (G2SENS, "rad_s_per_fps2_sq", 1.0), (G2SENS, "deg_hr_g2", DEG_PER_HR / (G_FPS2 * G_FPS2)),
    (ACCEL, "fps2", 1.0), (ACCEL, "ug", UG_FPS2),
    (LENGTH, "ft", 1.0), (LENGTH, "nmi", FT_PER_NMI),
    (VEL, "fps", 1.0),
    (NONE, "", 1.0), (NONE, "ppm", 1.0e-6),
    (CSP, "ft_per_fps_sq", 1.0),
    (TIME, "s", 1.0),
]

KINDS = ["straight", "speed_change", "turn", "pull", "climb", "dive", "zigzag", "figure_eight"]
_COMMON = ["type", "duration_s", "until_t_s", "altitude_ft", "max_fpa_deg", "speed_fps",
           "accel_fps2", "n_min", "n_max"]
_K_CLIMB = _COMMON + ["fpa_deg"]
MANEUVER_KEYS = [
    _COMMON, _COMMON,
    _COMMON + ["heading_change_deg", "heading_deg", "direction", "bank_deg", "load_factor"],
    _COMMON + ["load_factor", "fpa_deg"],
    _K_CLIMB, _K_CLIMB,
    _COMMON + ["amplitude_deg", "swings", "bank_deg", "load_factor", "first"],
    _COMMON + ["bank_deg", "load_factor", "first"],
]

_DECIMAL = re.compile(r"[+-]?([0-9]+(\.[0-9]*)?|\.[0-9]+)([eE][+-]?[0-9]+)?\Z")
_INTEGER = re.compile(r"[+-]?[0-9]+\Z")


class ScenarioError(Exception):
    """A scenario file that cannot be used; str() is 'FILE:LINE: field ...: ...'."""


def _g(v):
    """C's %g."""
    return "%g" % v


def _literal(s):
    """A literal as messages quote it: whole up to LITERAL_SHOWN characters, else cut
    (characters, not bytes, as literal() in C)."""
    return s if len(s) <= LITERAL_SHOWN else s[:LITERAL_SHOWN - 3] + "..."


# The most decimal digits an integer in range can have (2^64 - 1 has 20): a longer
# literal is out of range without int(), which refuses strings beyond
# sys.get_int_max_str_digits() (4300 digits by default since Python 3.11).
_UINT64_DIGITS = 20


def _digits(s):
    """The digits of an integer literal without its sign and leading zeros ('0' for 0)."""
    return s.lstrip("+-").lstrip("0") or "0"


def _twice_product(a, b, c, div):
    """2 a b c (div False) or 2 a b / c, as twice_product() in C: mantissas and exponents
    apart, so that no intermediate overflow refuses a representable result."""
    ma, ea = math.frexp(a)
    mb, eb = math.frexp(b)
    mc, ec = math.frexp(c)
    try:
        if div:
            return math.ldexp(2.0 * ma * mb / mc, ea + eb - ec)
        return math.ldexp(2.0 * ma * mb * mc, ea + eb + ec)
    except OverflowError:
        return math.inf


def _mantissa_nonzero(s):
    """A digit before any exponent is not 0."""
    return any(c in "123456789" for c in re.split("[eE]", s, maxsplit=1)[0])


def parse_number(text):
    """The file's number rule (scenario_parse_number in C): (value, None) or (None, why).
    Decimal notation only; the correctly rounded value must be finite and, unless every
    mantissa digit is 0, at least the smallest normal double in magnitude."""
    if not _DECIMAL.match(text):
        return None, "expected a number, got '%s'" % _literal(text)
    v = float(text)
    if not math.isfinite(v):
        return None, "number '%s' is beyond the largest double (%s)" % (_literal(text), _g(DBL_MAX))
    if abs(v) < DBL_MIN and _mantissa_nonzero(text):
        return None, ("number '%s' is below the smallest normal double (%s) but not 0: "
                      "write 0 for zero" % (_literal(text), _g(DBL_MIN)))
    return v, None


class _Map:
    """A mapping node: keys in order, their value nodes and key lines."""

    def __init__(self, p, node, field, allowed):
        self.field = field
        self.node = node
        self.line = _line(node)
        self.keys, self.vals, self.key_lines = [], [], []
        shown = field if field else "(document)"
        if not isinstance(node, yaml.MappingNode):
            p.fail(_line(node), shown, "expected a mapping of keys to values")
        for k, v in node.value:
            if not isinstance(k, yaml.ScalarNode) or not _plain(k):
                p.fail(_line(k), shown, "keys must be plain names")
            ks = k.value
            kf = _join(field, ks)
            if ks in self.keys:
                p.fail(_line(k), kf, "duplicate key (first given at line %d)"
                       % self.key_lines[self.keys.index(ks)])
            if allowed is not None and ks not in allowed:
                p.fail(_line(k), kf, "unknown key (expected one of: %s)" % ", ".join(allowed))
            if len(self.keys) >= MAP_MAX_KEYS:
                p.fail(_line(k), kf, "too many keys in one mapping (max %d)" % MAP_MAX_KEYS)
            self.keys.append(ks)
            self.vals.append(v)
            self.key_lines.append(_line(k))

    def find(self, key):
        return self.vals[self.keys.index(key)] if key in self.keys else None

    def key_line(self, key):
        return self.key_lines[self.keys.index(key)] if key in self.keys else self.line

    def value_line(self, key):
        v = self.find(key)
        return _line(v) if v is not None else _line(self.node)


def _line(node):
    return node.start_mark.line + 1


def _join(prefix, key):
    return "%s.%s" % (prefix, key) if prefix else key


def _plain(n):
    """A plain (unquoted) scalar: PyYAML says None, its libyaml binding ''."""
    return n.style in (None, "")


def _is_null(n):
    return _plain(n) and n.value in ("", "~", "null", "Null", "NULL")


class _Parser:
    def __init__(self, path):
        self.path = path
        self.x0_line = {}       # line of each source's initial value (Section 2.5 checks)

    def fail(self, line, field, msg):
        raise ScenarioError("%s:%d: field '%s': %s" % (self.path, line, field, msg))

    # --- scalars ---
    def scalar_check(self, n, field, kind):
        if not isinstance(n, yaml.ScalarNode):
            self.fail(_line(n), field, "expected %s, got a %s"
                      % (kind, "mapping" if isinstance(n, yaml.MappingNode) else "sequence"))
        if _is_null(n):
            self.fail(_line(n), field, "no value given (expected %s)" % kind)
        if not _plain(n):
            self.fail(_line(n), field, "expected %s, got the quoted string '%s'" % (kind, n.value))

    def number(self, n, field):
        self.scalar_check(n, field, "a number")
        v, why = parse_number(n.value)
        if why is not None:
            self.fail(_line(n), field, why)
        return v

    def derived(self, line, field, v, nonzero, what):
        """Every value computed from the file's numbers passes here (as derived() in C)."""
        if not math.isfinite(v):
            self.fail(line, field, "%s is beyond the largest double (%s)" % (what, _g(DBL_MAX)))
        if nonzero and abs(v) < DBL_MIN:
            self.fail(line, field, "%s is below the smallest normal double (%s)" % (what, _g(DBL_MIN)))
        return v

    def convert(self, line, field, x, scale, unit_from, unit_to):
        return self.derived(line, field, x * scale, x != 0.0,
                            "%s %s converted to %s" % (_g(x), unit_from, unit_to))

    def convert_key(self, mv, key, x, scale, unit_from, unit_to):
        return self.convert(mv.value_line(key), _join(mv.field, key), x, scale, unit_from, unit_to)

    def uint64(self, n, field):
        self.scalar_check(n, field, "an integer")
        s = n.value
        if not _INTEGER.match(s):
            self.fail(_line(n), field, "expected an integer, got '%s'" % _literal(s))
        if s.startswith("-"):
            self.fail(_line(n), field, "must not be negative (got %s)" % _literal(s))
        d = _digits(s)
        if len(d) > _UINT64_DIGITS or int(d) > 2 ** 64 - 1:
            self.fail(_line(n), field, "integer '%s' is out of range" % _literal(s))
        return int(d)

    def integer(self, n, field, lo, hi):
        self.scalar_check(n, field, "an integer")
        if not _INTEGER.match(n.value):
            self.fail(_line(n), field, "expected an integer, got '%s'" % _literal(n.value))
        d = _digits(n.value)
        # beyond _UINT64_DIGITS digits no bound of an int field is reached
        v = None if len(d) > _UINT64_DIGITS else int(d) * (-1 if n.value.startswith("-") else 1)
        if v is None or v < lo or v > hi:
            self.fail(_line(n), field, "must be an integer in [%d, %d] (got %s)"
                      % (lo, hi, _literal(n.value)))
        return v

    def boolean(self, n, field):
        self.scalar_check(n, field, "true or false")
        if n.value == "true":
            return True
        if n.value == "false":
            return False
        self.fail(_line(n), field, "expected true or false, got '%s'" % n.value)

    def word(self, n, field, words):
        self.scalar_check(n, field, "a name")
        if n.value in words:
            return words.index(n.value)
        self.fail(_line(n), field, "'%s' is not one of: %s" % (n.value, ", ".join(words)))

    def get_num(self, mv, key, required):
        v = mv.find(key)
        f = _join(mv.field, key)
        if v is None:
            if required:
                self.fail(mv.line, f, "required field missing")
            return None
        return self.number(v, f)

    def get_range(self, mv, key, required, lo, lo_open, hi, hi_open):
        v = self.get_num(mv, key, required)
        if v is None:
            return None
        f = _join(mv.field, key)
        bad = (not (v > lo) if lo_open else not (v >= lo)) or \
              (not (v < hi) if hi_open else not (v <= hi))
        if bad:
            if math.isinf(hi):
                self.fail(mv.value_line(key), f, "must be %s %s (got %s)"
                          % (">" if lo_open else ">=", _g(lo), _g(v)))
            if math.isinf(lo):
                self.fail(mv.value_line(key), f, "must be %s %s (got %s)"
                          % ("<" if hi_open else "<=", _g(hi), _g(v)))
            self.fail(mv.value_line(key), f, "must be in %s%s, %s%s (got %s)"
                      % ("(" if lo_open else "[", _g(lo), _g(hi), ")" if hi_open else "]", _g(v)))
        return v

    def get_sub(self, mv, key, required):
        n = mv.find(key)
        if n is None and required:
            self.fail(mv.line, _join(mv.field, key), "required field missing")
        return n

    # --- sections ---
    def start(self, top, sc):
        keys = ["lat_deg", "lon_deg", "alt_ft", "speed_fps", "heading_deg", "gps_epoch_s"]
        n = self.get_sub(top, "start", True)
        sc["line_start"] = _line(n)
        mv = _Map(self, n, "start", keys)
        mv.line = top.key_line("start")
        v = self.get_range(mv, "lat_deg", True, -85.0, 0, 85.0, 0)
        sc["lat0_rad"] = self.convert_key(mv, "lat_deg", v, DEG, "deg", "rad")
        v = self.get_range(mv, "lon_deg", True, -180.0, 0, 360.0, 1)
        sc["lon0_rad"] = self.convert_key(mv, "lon_deg", v, DEG, "deg", "rad")
        v = self.get_num(mv, "alt_ft", True)
        if v < ALT_MIN_FT:
            self.fail(mv.value_line("alt_ft"), "start.alt_ft", "altitude %s ft is below -1000 ft" % _g(v))
        sc["alt0_ft"] = self.get_range(mv, "alt_ft", True, ALT_MIN_FT, 0, ALT_MAX_FT, 0)
        sc["speed0_fps"] = self.get_range(mv, "speed_fps", True, SPEED_MIN_FPS, 0, SPEED_MAX_FPS, 0)
        v = self.get_range(mv, "heading_deg", True, 0.0, 0, 360.0, 1)
        sc["heading0_rad"] = self.convert_key(mv, "heading_deg", v, DEG, "deg", "rad")
        sc["gps_epoch_s"] = self.get_num(mv, "gps_epoch_s", True)
        sc["line_gps_epoch"] = mv.value_line("gps_epoch_s")

    def trajectory(self, top, sc):
        ap = dict(roll_tau_s=0.5, roll_rate_max_rps=90.0 * DEG, load_tau_s=0.25,
                  g_onset_max_gps=4.0, fpa_tau_s=1.5, speed_tau_s=5.0, accel_tau_s=1.0,
                  accel_max_fps2=10.0, max_fpa_rad=10.0 * DEG, n_min=0.0, n_max=4.0,
                  hold_bank_max_rad=30.0 * DEG, heading_tol_rad=1.0 * DEG, alt_tol_ft=20.0,
                  speed_tol_fps=0.5, goal_timeout_s=600.0, substeps=10)
        sc["traj_rate_hz"] = 10.0
        sc["autopilot"] = ap
        n = self.get_sub(top, "trajectory", False)
        if n is None:
            return
        mv = _Map(self, n, "trajectory", ["rate_hz", "autopilot"])
        mv.line = top.key_line("trajectory")
        v = self.get_range(mv, "rate_hz", False, 0.0, 1, 1000.0, 0)
        if v is not None:
            sc["traj_rate_hz"] = v
        apn = self.get_sub(mv, "autopilot", False)
        if apn is None:
            return
        keys = ["roll_tau_s", "roll_rate_max_deg_s", "load_tau_s", "g_onset_max_g_s", "fpa_tau_s",
                "speed_tau_s", "accel_tau_s", "accel_max_fps2", "max_fpa_deg", "n_min", "n_max",
                "hold_bank_max_deg", "heading_tol_deg", "alt_tol_ft", "speed_tol_fps",
                "goal_timeout_s", "substeps"]
        a = _Map(self, apn, "trajectory.autopilot", keys)
        a.line = mv.key_line("autopilot")
        deg = (DEG, "deg", "rad")
        table = [("roll_tau_s", "roll_tau_s", 0.0, 10.0, 0, None),
                 ("roll_rate_max_deg_s", "roll_rate_max_rps", 0.0, 720.0, 0, (DEG, "deg/s", "rad/s")),
                 ("load_tau_s", "load_tau_s", 0.0, 10.0, 0, None),
                 ("g_onset_max_g_s", "g_onset_max_gps", 0.0, 50.0, 0, None),
                 ("fpa_tau_s", "fpa_tau_s", 0.0, 60.0, 0, None),
                 ("speed_tau_s", "speed_tau_s", 0.0, 600.0, 0, None),
                 ("accel_tau_s", "accel_tau_s", 0.0, 60.0, 0, None),
                 ("accel_max_fps2", "accel_max_fps2", 0.0, 200.0, 0, None),
                 ("max_fpa_deg", "max_fpa_rad", 0.0, FPA_MAX_DEG, 0, deg)]
        for key, dst, lo, hi, hi_open, conv in table:
            v = self.get_range(a, key, False, lo, 1, hi, hi_open)
            if v is not None:
                ap[dst] = v if conv is None else self.convert_key(a, key, v, *conv)
        v = self.get_range(a, "n_min", False, LOAD_MIN_G, 0, 1.0, 1)
        if v is not None:
            ap["n_min"] = v
        v = self.get_range(a, "n_max", False, 1.0, 1, LOAD_MAX_G, 0)
        if v is not None:
            ap["n_max"] = v
        for key, dst, lo, hi, hi_open, conv in [
                ("hold_bank_max_deg", "hold_bank_max_rad", 0.0, 90.0, 1, deg),
                ("heading_tol_deg", "heading_tol_rad", 0.0, 45.0, 0, deg),
                ("alt_tol_ft", "alt_tol_ft", 0.0, 10000.0, 0, None),
                ("speed_tol_fps", "speed_tol_fps", 0.0, 100.0, 0, None),
                ("goal_timeout_s", "goal_timeout_s", 0.0, 86400.0, 0, None)]:
            v = self.get_range(a, key, False, lo, 1, hi, hi_open)
            if v is not None:
                ap[dst] = v if conv is None else self.convert_key(a, key, v, *conv)
        n = a.find("substeps")
        if n is not None:
            ap["substeps"] = self.integer(n, "trajectory.autopilot.substeps", 1, 1000)

    def bank(self, mv, m):
        b = self.get_num(mv, "bank_deg", False)
        n = self.get_num(mv, "load_factor", False)
        if b is not None and n is not None:
            self.fail(mv.value_line("load_factor"), _join(mv.field, "load_factor"),
                      "give bank_deg or load_factor, not both")
        if b is None and n is None:
            self.fail(mv.line, _join(mv.field, "bank_deg"), "required field missing (or load_factor)")
        if b is not None:
            f = _join(mv.field, "bank_deg")
            if abs(b) >= 90.0:
                self.fail(mv.value_line("bank_deg"), f, "bank of %s deg: must be less than 90 deg" % _g(b))
            if not b > 0.0:
                self.fail(mv.value_line("bank_deg"), f,
                          "must be > 0 (the direction comes from the heading change)")
            m["bank_rad"] = self.convert_key(mv, "bank_deg", b, DEG, "deg", "rad")
        else:
            f = _join(mv.field, "load_factor")
            if not n > 1.0 or n > LOAD_MAX_G:
                self.fail(mv.value_line("load_factor"), f,
                          "a level turn needs a load factor in (1, %s] g (got %s)" % (_g(LOAD_MAX_G), _g(n)))
            m["bank_rad"] = self.derived(mv.value_line("load_factor"), f, math.acos(1.0 / n), True,
                                         "the bank acos(1 / load_factor)")

    def direction(self, mv, key, allow_shortest, default):
        n = mv.find(key)
        if n is None:
            return default
        words = ["right", "left", "shortest"][:3 if allow_shortest else 2]
        w = self.word(n, _join(mv.field, key), words)
        return 1 if w == 0 else (-1 if w == 1 else 0)

    def maneuver(self, node, idx):
        field = "maneuvers[%d]" % idx
        m = dict(kind=None, line=_line(node), duration_s=0.0, until_t_s=0.0, bank_rad=0.0,
                 has_heading_change=0, heading_change_rad=0.0, has_heading=0, heading_rad=0.0,
                 direction=0, amplitude_rad=0.0, swings=0, has_alt=0, alt_ft=0.0, has_max_fpa=0,
                 max_fpa_rad=0.0, fpa_rad=0.0, load_factor=0.0, has_n_limits=0, n_min=0.0,
                 n_max=0.0, has_speed=0, speed_fps=0.0, has_accel=0, accel_fps2=0.0)
        if not isinstance(node, yaml.MappingNode):
            self.fail(_line(node), field, "expected a mapping with a 'type'")
        mv = _Map(self, node, field, None)
        tn = mv.find("type")
        f = _join(field, "type")
        if tn is None:
            self.fail(_line(node), f, "required field missing")
        kind = self.word(tn, f, KINDS)
        m["kind"] = KINDS[kind]
        mv = _Map(self, node, field, MANEUVER_KEYS[kind])
        d = self.get_range(mv, "duration_s", False, 0.0, 1, 86400.0, 0)
        u = self.get_range(mv, "until_t_s", False, 0.0, 1, 86400.0, 0)
        if d is not None and u is not None:
            self.fail(mv.value_line("until_t_s"), _join(field, "until_t_s"),
                      "give duration_s or until_t_s, not both")
        m["duration_s"] = d or 0.0
        m["until_t_s"] = u or 0.0
        v = self.get_num(mv, "altitude_ft", False)
        if v is not None:
            f = _join(field, "altitude_ft")
            if v < ALT_MIN_FT:
                self.fail(mv.value_line("altitude_ft"), f, "altitude %s ft is below -1000 ft" % _g(v))
            if v > ALT_MAX_FT:
                self.fail(mv.value_line("altitude_ft"), f, "must be <= %s (got %s)" % (_g(ALT_MAX_FT), _g(v)))
            m["has_alt"], m["alt_ft"] = 1, v
        v = self.get_range(mv, "max_fpa_deg", False, 0.0, 1, FPA_MAX_DEG, 0)
        if v is not None:
            m["has_max_fpa"] = 1
            m["max_fpa_rad"] = self.convert_key(mv, "max_fpa_deg", v, DEG, "deg", "rad")
        v = self.get_range(mv, "speed_fps", False, SPEED_MIN_FPS, 0, SPEED_MAX_FPS, 0)
        if v is not None:
            m["has_speed"], m["speed_fps"] = 1, v
        v = self.get_range(mv, "accel_fps2", False, 0.0, 1, 200.0, 0)
        if v is not None:
            m["has_accel"], m["accel_fps2"] = 1, v
        lo = self.get_range(mv, "n_min", False, LOAD_MIN_G, 0, 1.0, 1)
        hi = self.get_range(mv, "n_max", False, 1.0, 1, LOAD_MAX_G, 0)
        m["n_min"] = lo if lo is not None else 0.0
        m["n_max"] = hi if hi is not None else 0.0
        m["has_n_limits"] = (1 if lo is not None else 0) | (2 if hi is not None else 0)
        k = m["kind"]
        if k == "straight":
            if d is None and u is None:
                self.fail(_line(node), _join(field, "duration_s"),
                          "required field missing (a straight leg needs duration_s or until_t_s)")
        elif k == "speed_change":
            if not m["has_speed"]:
                self.fail(_line(node), _join(field, "speed_fps"), "required field missing")
        elif k == "turn":
            v = self.get_range(mv, "heading_change_deg", False, -3600.0, 0, 3600.0, 0)
            if v is not None:
                if v == 0.0:
                    self.fail(mv.value_line("heading_change_deg"), _join(field, "heading_change_deg"),
                              "must not be 0")
                m["has_heading_change"] = 1
                m["heading_change_rad"] = self.convert_key(mv, "heading_change_deg", v, DEG, "deg", "rad")
            v = self.get_range(mv, "heading_deg", False, 0.0, 0, 360.0, 1)
            if v is not None:
                m["has_heading"] = 1
                m["heading_rad"] = self.convert_key(mv, "heading_deg", v, DEG, "deg", "rad")
            if m["has_heading"] and m["has_heading_change"]:
                self.fail(mv.value_line("heading_deg"), _join(field, "heading_deg"),
                          "give heading_change_deg or heading_deg, not both")
            if not m["has_heading"] and not m["has_heading_change"]:
                self.fail(_line(node), _join(field, "heading_change_deg"),
                          "required field missing (or heading_deg)")
            if mv.find("direction") is not None and not m["has_heading"]:
                self.fail(mv.value_line("direction"), _join(field, "direction"),
                          "only with heading_deg (heading_change_deg carries its sign)")
            m["direction"] = self.direction(mv, "direction", True, 0)
            self.bank(mv, m)
        elif k == "pull":
            m["load_factor"] = self.get_range(mv, "load_factor", True, LOAD_MIN_G, 0, LOAD_MAX_G, 0)
            if m["load_factor"] == 1.0:
                self.fail(mv.value_line("load_factor"), _join(field, "load_factor"),
                          "must differ from 1 g (> 1 pull-up, < 1 push-over)")
            v = self.get_range(mv, "fpa_deg", True, -FPA_MAX_DEG, 0, FPA_MAX_DEG, 0)
            m["fpa_rad"] = self.convert_key(mv, "fpa_deg", v, DEG, "deg", "rad")
        elif k in ("climb", "dive"):
            v = self.get_range(mv, "fpa_deg", True, -FPA_MAX_DEG, 0, FPA_MAX_DEG, 0)
            f = _join(field, "fpa_deg")
            if k == "climb" and not v > 0.0:
                self.fail(mv.value_line("fpa_deg"), f, "a climb needs fpa_deg > 0 (got %s)" % _g(v))
            if k == "dive" and not v < 0.0:
                self.fail(mv.value_line("fpa_deg"), f, "a dive needs fpa_deg < 0 (got %s)" % _g(v))
            m["fpa_rad"] = self.convert_key(mv, "fpa_deg", v, DEG, "deg", "rad")
            if not m["has_alt"]:
                self.fail(_line(node), _join(field, "altitude_ft"), "required field missing")
            if m["has_max_fpa"]:
                self.fail(mv.value_line("max_fpa_deg"), _join(field, "max_fpa_deg"),
                          "not with climb/dive (fpa_deg is the limit)")
        elif k == "zigzag":
            v = self.get_range(mv, "amplitude_deg", True, 0.0, 1, 180.0, 1)
            m["amplitude_rad"] = self.convert_key(mv, "amplitude_deg", v, DEG, "deg", "rad")
            f = _join(field, "swings")
            sn = mv.find("swings")
            if sn is None:
                self.fail(_line(node), f, "required field missing")
            m["swings"] = self.integer(sn, f, 1, 1000)
            m["direction"] = self.direction(mv, "first", False, 1)
            self.bank(mv, m)
        elif k == "figure_eight":
            m["direction"] = self.direction(mv, "first", False, 1)
            self.bank(mv, m)
        return m

    def maneuvers(self, top, sc):
        n = self.get_sub(top, "maneuvers", True)
        sc["line_maneuvers"] = _line(n)
        if not isinstance(n, yaml.SequenceNode):
            self.fail(_line(n), "maneuvers", "expected a list of maneuvers")
        out = []
        for i, mn in enumerate(n.value):
            if i >= SIM_MAX_MANEUVERS:
                self.fail(_line(mn), "maneuvers", "more than %d maneuvers" % SIM_MAX_MANEUVERS)
            out.append(self.maneuver(mn, i))
        sc["maneuvers"] = out

    def jamming(self, top, sc):
        sc["jam"] = []
        n = self.get_sub(top, "jamming", False)
        if n is None or (isinstance(n, yaml.ScalarNode) and _is_null(n)):
            return
        if not isinstance(n, yaml.SequenceNode):
            self.fail(_line(n), "jamming", "expected a list of {start_s, end_s} windows")
        dur = sc["duration_s"]
        for i, wn in enumerate(n.value):
            field = "jamming[%d]" % i
            if i >= SIM_MAX_JAM:
                self.fail(_line(wn), "jamming", "more than %d windows" % SIM_MAX_JAM)
            mv = _Map(self, wn, field, ["start_s", "end_s"])
            s0 = self.get_num(mv, "start_s", True)
            s1 = self.get_num(mv, "end_s", True)
            if s0 < 0.0 or s0 >= dur:
                self.fail(mv.value_line("start_s"), _join(field, "start_s"),
                          "window [%s, %s] s lies outside the mission [0, %s] s" % (_g(s0), _g(s1), _g(dur)))
            if s1 > dur:
                self.fail(mv.value_line("end_s"), _join(field, "end_s"),
                          "window [%s, %s] s lies outside the mission [0, %s] s" % (_g(s0), _g(s1), _g(dur)))
            if not s1 > s0:
                self.fail(mv.value_line("end_s"), _join(field, "end_s"),
                          "must be after start_s (got [%s, %s] s)" % (_g(s0), _g(s1)))
            sc["jam"].append(dict(start_s=s0, end_s=s1, line=_line(wn)))

    def vertical(self, top, sc):
        n = self.get_sub(top, "vertical_channel", True)
        mv = _Map(self, n, "vertical_channel", ["k1_per_s", "k2_per_s2", "k3_per_s3"])
        mv.line = top.key_line("vertical_channel")
        sc["k1_ps"] = self.get_range(mv, "k1_per_s", True, 0.0, 0, INF, 0)
        sc["k2_ps2"] = self.get_range(mv, "k2_per_s2", True, 0.0, 0, INF, 0)
        sc["k3_ps3"] = self.get_range(mv, "k3_per_s3", True, 0.0, 0, INF, 0)

    def gps(self, top, sc):
        keys = ["sigma_pr_ft", "sigma_prr_fps", "measurement_interval_s", "reselection_interval_s",
                "elevation_mask_deg", "constellation"]
        ckeys = ["planes", "sats_per_plane", "inclination_deg", "period_s", "plane_spacing_deg",
                 "phase_step_deg", "raan0_deg", "u0_deg"]
        n = self.get_sub(top, "gps", True)
        mv = _Map(self, n, "gps", keys)
        mv.line = top.key_line("gps")
        sc["sigma_pr_ft"] = self.get_range(mv, "sigma_pr_ft", True, 0.0, 1, INF, 0)
        sc["sigma_prr_fps"] = self.get_range(mv, "sigma_prr_fps", True, 0.0, 1, INF, 0)
        sc["meas_interval_s"] = self.get_range(mv, "measurement_interval_s", True, 0.0, 1, INF, 0)
        sc["reselect_interval_s"] = self.get_range(mv, "reselection_interval_s", True, 0.0, 1, INF, 0)
        v = self.get_range(mv, "elevation_mask_deg", True, 0.0, 0, 90.0, 1)
        sc["elev_mask_rad"] = self.convert_key(mv, "elevation_mask_deg", v, DEG, "deg", "rad")
        sc["line_elev_mask"] = mv.value_line("elevation_mask_deg")
        cn = self.get_sub(mv, "constellation", True)
        sc["line_constellation"] = _line(cn)
        cv = _Map(self, cn, "gps.constellation", ckeys)
        cv.line = mv.key_line("constellation")
        c = {}
        shape = {"planes": (CONST_NPLANE, "the simulator's constellation has %d planes "
                                          "(host_sim/constellation.h), got %d"),
                 "sats_per_plane": (CONST_PER_PLANE, "the simulator's constellation has %d "
                                    "satellites per plane (host_sim/constellation.h), got %d")}
        for key in ("planes", "sats_per_plane"):
            if cv.find(key) is None:
                self.fail(cv.line, "gps.constellation." + key, "required field missing")
            c[key] = self.integer(cv.find(key), "gps.constellation." + key, 1, 64)
            want, msg = shape[key]
            if c[key] != want:
                self.fail(cv.value_line(key), "gps.constellation." + key, msg % (want, c[key]))
        v = self.get_range(cv, "inclination_deg", True, 0.0, 0, 180.0, 0)
        c["inclination_rad"] = self.convert_key(cv, "inclination_deg", v, DEG, "deg", "rad")
        c["period_s"] = self.get_range(cv, "period_s", True, 0.0, 1, INF, 0)
        # Kepler's third law: a circular orbit of this period must clear the earth.
        min_period_s = 2.0 * PI * math.sqrt(WGS84_A_FT ** 3 / WGS84_GM_FT3S2)
        if not c["period_s"] > min_period_s:
            self.fail(cv.value_line("period_s"), "gps.constellation.period_s",
                      "an orbit of period %g s lies inside the earth (circular orbits need "
                      "a period > %.0f s)" % (c["period_s"], min_period_s))
        for key in ("plane_spacing_deg", "phase_step_deg", "raan0_deg", "u0_deg"):
            v = self.get_num(cv, key, True)
            c[key[:-len("deg")] + "rad"] = self.convert_key(cv, key, v, DEG, "deg", "rad")
        sc["constellation"] = c

    def filter(self, top, sc):
        sc["gate_enabled"], sc["gate_sigma"], sc["linearization"] = 0, 5.0, "legacy"
        n = self.get_sub(top, "filter", False)
        if n is None:
            return
        mv = _Map(self, n, "filter", ["innovation_gate", "linearization"])
        mv.line = top.key_line("filter")
        g = self.get_sub(mv, "innovation_gate", False)
        if g is not None:
            gv = _Map(self, g, "filter.innovation_gate", ["enabled", "sigma"])
            gv.line = mv.key_line("innovation_gate")
            en = gv.find("enabled")
            if en is None:
                self.fail(gv.line, "filter.innovation_gate.enabled", "required field missing")
            sc["gate_enabled"] = 1 if self.boolean(en, "filter.innovation_gate.enabled") else 0
            v = self.get_range(gv, "sigma", sc["gate_enabled"] == 1, 0.0, 1, INF, 0)
            if v is not None:
                sc["gate_sigma"] = v
        ln = mv.find("linearization")
        if ln is not None:
            sc["linearization"] = ["legacy", "best_estimate"][
                self.word(ln, "filter.linearization", ["legacy", "best_estimate"])]

    def random(self, top, sc):
        n = self.get_sub(top, "random", True)
        mv = _Map(self, n, "random", ["seed"])
        mv.line = top.key_line("random")
        s = mv.find("seed")
        if s is None:
            self.fail(mv.line, "random.seed", "required field missing")
        sc["seed"] = self.uint64(s, "random.seed")

    # --- error sources ---
    @staticmethod
    def _unit(d, suffix):
        """(scale, unit as messages name it) or None."""
        for ud, us, scale in UNITS:
            if ud == d and us == suffix:
                return scale, (us if us else "(no unit)")
        return None

    def _unit_key(self, key, prefix, d):
        """(matched, (scale, unit name) or None)."""
        if not key.startswith(prefix):
            return False, None
        rest = key[len(prefix):]
        if rest == "":
            return True, self._unit(d, "")
        if not rest.startswith("_"):
            return False, None
        return True, self._unit(d, rest[1:])

    def _rw_key(self, key, d):
        """(matched, (scale, unit name) or None, per_s)."""
        if not key.startswith("rw"):
            return False, None, False
        if key.endswith("_per_sqrt_hr"):
            suf, per_s = "_per_sqrt_hr", False
        elif key.endswith("_per_sqrt_s"):
            suf, per_s = "_per_sqrt_s", True
        else:
            return False, None, False
        if len(key) - len(suf) < 2:
            return False, None, False
        mid = key[2:len(key) - len(suf)]
        if mid == "":
            return True, self._unit(d, ""), per_s
        if mid.startswith("_"):
            return True, self._unit(d, mid[1:]), per_s
        return False, None, False

    @staticmethod
    def _unit_list(d, prefix):
        return ", ".join(prefix + ("_" + us if us else "") for ud, us, _ in UNITS if ud == d)

    def table(self, n, field, unit, d, duration_s, src):
        if not isinstance(n, yaml.SequenceNode):
            self.fail(_line(n), field, "expected a list of [t_s, value] pairs")
        ts, vs = [], []
        for i, pn in enumerate(n.value):
            f = "%s[%d]" % (field, i)
            if i >= SIM_MAX_TABLE:
                self.fail(_line(pn), field, "more than %d points" % SIM_MAX_TABLE)
            if not isinstance(pn, yaml.SequenceNode) or len(pn.value) != 2:
                self.fail(_line(pn), f, "expected a pair [t_s, value]")
            t = self.number(pn.value[0], f)
            v = self.number(pn.value[1], f)
            vline = _line(pn.value[1])
            if i == 0 and t != 0.0:
                self.fail(_line(pn), f, "the table must start at t = 0 s (got %s)" % _g(t))
            if i > 0 and not t > ts[-1]:
                self.fail(_line(pn), f, "times must increase (%s after %s)" % (_g(t), _g(ts[-1])))
            ts.append(t)
            vs.append(self.convert(vline, f, v, unit[0], unit[1], STORED_UNITS[d]))
            if i > 0:
                # the interpolation (table_value) takes this step
                self.derived(vline, f, vs[-1] - vs[-2], False,
                             "the step %s - %s from the previous table value"
                             % (_g(vs[-1]), _g(vs[-2])))
        if not ts:
            self.fail(_line(n), field, "empty table")
        if ts[-1] < duration_s:
            self.fail(_line(n), field, "the table ends at %s s, before the end of the mission (%s s)"
                      % (_g(ts[-1]), _g(duration_s)))
        src["table"] = list(zip(ts, vs))

    def source(self, node, key_line, st, duration_s):
        name, d, models, rule_ok = STATES[st]
        field = "error_sources." + name
        src = dict(x0=0.0, model=None, sigma=0.0, beta_ps=0.0, corr_dist_ft=0.0, q_density=0.0,
                   draw_x0=0, sigma0=0.0, table=[], x0_rule="given")
        mv = _Map(self, node, field, None)
        mv.line = key_line
        model = None
        draw = False
        have = dict(x0=0, sigma0=0, sigma=0, table=0, rw=0, corr=0)
        lines = dict(x0=0, draw=0, table=0, model=0, corr=0, rw=0, sigma=0)
        corr_kind, corr_val = 0, 0.0
        # where sigma0, sigma and the correlation were given (field, value line)
        at = dict(sigma0=("", 0), sigma=("", 0), corr=("", 0))
        for i, k in enumerate(mv.keys):
            v = mv.vals[i]
            f = _join(field, k)
            kl = mv.key_lines[i]
            if k == "model":
                model = self.word(v, f, MODEL_NAMES)
                lines["model"] = _line(v)
                continue
            if k == "draw":
                draw = self.boolean(v, f)
                lines["draw"] = _line(v)
                continue
            matched, unit = self._unit_key(k, "x0", d)
            if matched:
                is_eq = (k == "x0" and isinstance(v, yaml.ScalarNode) and _plain(v)
                         and v.value.startswith("eq_2_"))
                if unit is None and not is_eq:
                    self.fail(kl, f, "unknown key: %s is %s; use one of: %s"
                              % (name, DIM_NAMES[d], self._unit_list(d, "x0")))
                if have["x0"]:
                    self.fail(kl, f, "initial value given twice (line %d)" % lines["x0"])
                have["x0"] = 1
                lines["x0"] = _line(v)
                self.x0_line[name] = _line(v)
                if is_eq:
                    eqs = ["eq_2_15", "eq_2_16", "eq_2_17", "eq_2_18"]
                    e = self.word(v, f, eqs)
                    if eqs[e] != rule_ok:
                        self.fail(_line(v), f, "%s does not apply to %s" % (eqs[e], name))
                    src["x0_rule"] = rule_ok
                else:
                    src["x0"] = self.convert(_line(v), f, self.number(v, f), unit[0], unit[1],
                                             STORED_UNITS[d])
                continue
            matched, unit = self._unit_key(k, "sigma0", d)
            if matched:
                if unit is None:
                    self.fail(kl, f, "unknown key: %s is %s; use one of: %s"
                              % (name, DIM_NAMES[d], self._unit_list(d, "sigma0")))
                if have["sigma0"]:
                    self.fail(kl, f, "sigma0 given twice")
                have["sigma0"] = 1
                x = self.number(v, f)
                if x < 0.0:
                    self.fail(_line(v), f, "must be >= 0 (got %s)" % _g(x))
                src["sigma0"] = self.convert(_line(v), f, x, unit[0], unit[1], STORED_UNITS[d])
                at["sigma0"] = (f, _line(v))
                continue
            matched, unit = self._unit_key(k, "sigma", d)
            if matched:
                if unit is None:
                    self.fail(kl, f, "unknown key: %s is %s; use one of: %s"
                              % (name, DIM_NAMES[d], self._unit_list(d, "sigma")))
                if have["sigma"]:
                    self.fail(kl, f, "sigma given twice")
                have["sigma"] = 1
                lines["sigma"] = _line(v)
                x = self.number(v, f)
                if not x > 0.0:
                    self.fail(_line(v), f, "must be > 0 (got %s)" % _g(x))
                src["sigma"] = self.convert(_line(v), f, x, unit[0], unit[1], STORED_UNITS[d])
                at["sigma"] = (f, _line(v))
                continue
            matched, unit = self._unit_key(k, "table", d)
            if matched:
                if unit is None:
                    self.fail(kl, f, "unknown key: %s is %s; use one of: %s"
                              % (name, DIM_NAMES[d], self._unit_list(d, "table")))
                if have["table"]:
                    self.fail(kl, f, "table given twice")
                have["table"] = 1
                lines["table"] = kl
                self.table(v, f, unit, d, duration_s, src)
                continue
            matched, unit, per_s = self._rw_key(k, d)
            if matched:
                if unit is None:
                    self.fail(kl, f, "unknown key: %s is %s; use rw_<unit>_per_sqrt_hr or "
                              "rw_<unit>_per_sqrt_s with <unit> from: %s"
                              % (name, DIM_NAMES[d], self._unit_list(d, "rw")))
                if have["rw"]:
                    self.fail(kl, f, "random-walk density given twice")
                have["rw"] = 1
                lines["rw"] = kl
                x = self.number(v, f)
                if x < 0.0:
                    self.fail(_line(v), f, "must be >= 0 (got %s)" % _g(x))
                x = self.convert(_line(v), f, x, unit[0], unit[1], STORED_UNITS[d])
                src["q_density"] = self.derived(_line(v), f, x * x if per_s else x * x / 3600.0,
                                                x != 0.0, "the random-walk density in (%s)^2/s"
                                                % STORED_UNITS[d])
                continue
            if k in ("corr_dist_nmi", "corr_dist_ft", "corr_time_s", "beta_per_s"):
                if have["corr"]:
                    self.fail(kl, f, "correlation given twice (line %d)" % lines["corr"])
                have["corr"] = 1
                lines["corr"] = kl
                corr_kind = {"corr_dist_nmi": 1, "corr_dist_ft": 2, "corr_time_s": 3,
                             "beta_per_s": 4}[k]
                corr_val = self.number(v, f)
                if not corr_val > 0.0:
                    self.fail(_line(v), f, "must be > 0 (got %s)" % _g(corr_val))
                at["corr"] = (f, _line(v))
                continue
            self.fail(kl, f, "unknown key (expected model, %s, draw, sigma0_<unit>, sigma_<unit>, "
                      "corr_dist_nmi|corr_dist_ft|corr_time_s|beta_per_s, "
                      "rw_<unit>_per_sqrt_hr|_s, table_<unit>)" % self._unit_list(d, "x0"))

        f = _join(field, "model")
        if model is None:
            self.fail(mv.line, f, "required field missing")
        if not (1 << model) & models:
            allowed = ", ".join(MODEL_NAMES[m] for m in range(5) if (1 << m) & models)
            self.fail(lines["model"], f, "%s cannot be '%s' (allowed: %s)" % (name, MODEL_NAMES[model], allowed))
        src["model"] = MODEL_NAMES[model]
        mname = src["model"]
        if mname in ("markov_time", "markov_dist"):
            if not have["sigma"]:
                self.fail(mv.line, _join(field, "sigma"), "required field missing (a Markov process)")
            if not have["corr"]:
                self.fail(mv.line, _join(field, "corr_time_s" if mname == "markov_time" else "corr_dist_nmi"),
                          "required field missing (a Markov process)")
            if mname == "markov_time" and corr_kind <= 2:
                self.fail(lines["corr"], _join(field, "corr_dist"), "markov_time takes corr_time_s or beta_per_s")
            if mname == "markov_dist" and corr_kind >= 3:
                self.fail(lines["corr"], _join(field, "corr_time"), "markov_dist takes corr_dist_nmi or corr_dist_ft")
            (fc, lc), (fs, ls) = at["corr"], at["sigma"]
            if mname == "markov_time":
                src["beta_ps"] = self.derived(lc, fc, 1.0 / corr_val if corr_kind == 3 else corr_val,
                                              True, "beta = 1 / corr_time_s")
                src["q_density"] = self.derived(ls, fs, _twice_product(src["beta_ps"], src["sigma"], src["sigma"], False),
                                                True, "the Markov density 2 beta sigma^2")
            else:
                src["corr_dist_ft"] = self.convert(lc, fc, corr_val,
                                                   FT_PER_NMI if corr_kind == 1 else 1.0,
                                                   "nmi" if corr_kind == 1 else "ft", "ft")
                src["q_density"] = self.derived(ls, fs, _twice_product(src["sigma"], src["sigma"], src["corr_dist_ft"], True),
                                                True, "the Markov density 2 sigma^2 / d")
            if have["rw"]:
                self.fail(lines["rw"], _join(field, "rw"), "a Markov process takes sigma and its "
                          "correlation, not a random-walk density")
        else:
            if have["sigma"]:
                self.fail(lines["sigma"], _join(field, "sigma"), "only Markov processes have sigma "
                          "(use sigma0_<unit> for the spread of a drawn x0)")
            if have["corr"]:
                self.fail(lines["corr"], _join(field, "corr"), "only Markov processes have a correlation")
        if mname == "random_walk" and not have["rw"]:
            self.fail(mv.line, _join(field, "rw"), "required field missing (a random walk's density, "
                      "e.g. %s_per_sqrt_hr)" % self._unit_list(d, "rw"))
        if mname != "random_walk" and have["rw"]:
            self.fail(lines["rw"], _join(field, "rw"), "only a random walk has a random-walk density")
        if mname == "dynamic" and have["table"]:
            self.fail(lines["table"], _join(field, "table"), "a navigation state cannot be prescribed")
        ways = have["x0"] + (1 if draw else 0) + have["table"]
        if ways == 0:
            self.fail(mv.line, _join(field, "x0"), "required field missing (give %s%s, draw: true, or a table)"
                      % (self._unit_list(d, "x0"), " or the equation" if rule_ok else ""))
        if ways > 1:
            self.fail(lines["draw"] if draw else lines["table"], _join(field, "draw" if draw else "table"),
                      "give only one of x0, draw: true and a table")
        if draw:
            if not have["sigma0"]:
                if have["sigma"]:
                    src["sigma0"] = src["sigma"]
                else:
                    self.fail(mv.line, _join(field, "sigma0"), "required field missing (draw: true "
                              "needs the spread sigma0_<unit>)")
            src["draw_x0"] = 1
            # the driver draws sigma0 * N(0,1): bounded by DRAW_Z_MAX sigma0
            fl = at["sigma0"] if have["sigma0"] else at["sigma"]
            self.derived(fl[1], fl[0], DRAW_Z_MAX * src["sigma0"], False,
                         "a draw (at most %s sigma0)" % _g(DRAW_Z_MAX))
        elif have["sigma0"]:
            self.fail(mv.line, _join(field, "sigma0"), "sigma0 is only used with draw: true")
        if have["table"]:
            src["x0"] = src["table"][0][1]
        src["line"] = key_line
        return src

    def sources(self, top, sc):
        n = self.get_sub(top, "error_sources", True)
        mv = _Map(self, n, "error_sources", None)
        out = {}
        for i, k in enumerate(mv.keys):
            if k not in STATE_NAMES:
                self.fail(mv.key_lines[i], _join("error_sources", k),
                          "unknown key (not a state of Table 2-1; names as in docs/scenario.md)")
            out[k] = self.source(mv.vals[i], mv.key_lines[i], STATE_NAMES.index(k), sc["duration_s"])
        for name in STATE_NAMES:
            if name not in out:
                self.fail(top.key_line("error_sources"), _join("error_sources", name),
                          "required field missing (all 54 states of Table 2-1 are listed)")
        sc["sources"] = {name: out[name] for name in STATE_NAMES}
        self.section_2_5(sc)

    @staticmethod
    def _x0_bound(s):
        """Largest magnitude of the initial value: a drawn one DRAW_Z_MAX sigma0."""
        return DRAW_Z_MAX * s["sigma0"] if s["draw_x0"] else abs(s["x0"])

    def section_2_5(self, sc):
        """The worst case of Eqs. 2-16 to 2-18 must stay finite (check_section_2_5 in C)."""
        s, b = sc["sources"], self._x0_bound
        b_dh = b(s["dh"])
        if s["dlon"]["x0_rule"] == "eq_2_16":
            self.derived(self.x0_line["dlon"], "error_sources.dlon.x0",
                         b(s["eps_n"]) / math.cos(sc["lat0_rad"]), False,
                         "the worst case of Eq. 2-16, eps_n / cos L,")
        if s["dh"]["x0_rule"] == "eq_2_17":
            b_dh = self.derived(self.x0_line["dh"], "error_sources.dh.x0",
                                b(s["e_po"]) + b(s["e_hsf"]) * abs(sc["alt0_ft"])
                                + b(s["c_sp"]) * (sc["speed0_fps"] * sc["speed0_fps"]), False,
                                "the worst case of Eq. 2-17, e_po + e_hsf h + c_sp v^2,")
        if s["da_hat"]["x0_rule"] == "eq_2_18":
            self.derived(self.x0_line["da_hat"], "error_sources.da_hat.x0",
                         b(s["ABz"]) + b(s["ASFz"]) * G_FPS2 + b(s["dgz"])
                         + (2.0 * G_FPS2 / R_SPHERE_FT) * b_dh, False,
                         "the worst case of Eq. 2-18, ABz + ASFz g + dgz + (2g/R) dh,")

    def document(self, root):
        sc = {"path": self.path, "name": ""}
        if root is None:
            self.fail(1, "(document)", "empty scenario file")
        top = _Map(self, root, "", ["name", "start", "duration_s", "trajectory", "maneuvers",
                                    "jamming", "vertical_channel", "gps", "filter", "random",
                                    "error_sources"])
        nn = top.find("name")
        if nn is not None:
            if not isinstance(nn, yaml.ScalarNode) or _is_null(nn):
                self.fail(_line(nn), "name", "expected a text")
            sc["name"] = nn.value[:127]
        self.start(top, sc)
        sc["duration_s"] = self.get_num(top, "duration_s", True)
        if not sc["duration_s"] > 0.0:
            self.fail(top.value_line("duration_s"), "duration_s", "must be > 0 (got %s)" % _g(sc["duration_s"]))
        if sc["duration_s"] > 86400.0:
            self.fail(top.value_line("duration_s"), "duration_s", "must be <= 86400 s (got %s)" % _g(sc["duration_s"]))
        self.trajectory(top, sc)
        self.maneuvers(top, sc)
        self.jamming(top, sc)
        self.vertical(top, sc)
        self.gps(top, sc)
        self.filter(top, sc)
        self.random(top, sc)
        self.sources(top, sc)
        return sc


def _loader():
    return getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load(path):
    """Read and check the scenario at path; returns a dict in the report's units.
    Raises ScenarioError with 'FILE:LINE: field ...: ...' (or OSError wording for IO)."""
    try:
        with open(path, "rb") as fp:
            text = fp.read()
    except OSError as e:
        raise ScenarioError("%s:0: field '(file)': cannot open: %s" % (path, e.strerror))
    p = _Parser(path)
    try:
        nodes = list(yaml.compose_all(text, Loader=_loader()))
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        line = mark.line + 1 if mark is not None else 0
        ctx = " (%s)" % e.context if e.context else ""
        raise ScenarioError("%s:%d: field '(document)': YAML syntax error: %s%s"
                            % (path, line, e.problem, ctx))
    except yaml.YAMLError as e:
        raise ScenarioError("%s:0: field '(document)': YAML syntax error: %s" % (path, e))
    root = nodes[0] if nodes else None
    sc = p.document(root)
    if len(nodes) > 1 and nodes[1] is not None:
        p.fail(_line(nodes[1]), "(document)", "a second YAML document: one scenario per file")
    return sc


def table_value(src, t_s):
    """Prescribed realization at t_s: linear between points, held outside."""
    tab = src["table"]
    if t_s <= tab[0][0]:
        return tab[0][1]
    if t_s >= tab[-1][0]:
        return tab[-1][1]
    for (t0, v0), (t1, v1) in zip(tab, tab[1:]):
        if t0 <= t_s < t1:
            return v0 + (t_s - t0) / (t1 - t0) * (v1 - v0)
    return tab[-1][1]


def initial_state(sc, drawn=None):
    """The 54 initial values (dict name -> value) as scenario_initial_state() in C."""
    x0 = {}
    for name in STATE_NAMES:
        s = sc["sources"][name]
        if s["draw_x0"]:
            if drawn is None:
                raise ValueError("drawn values needed for %s" % name)
            x0[name] = drawn[name]
        elif s["table"]:
            x0[name] = s["table"][0][1]
        else:
            x0[name] = s["x0"]
    src = sc["sources"]
    if src["dlat"]["x0_rule"] == "eq_2_15":
        x0["dlat"] = -x0["eps_e"]
    if src["dlon"]["x0_rule"] == "eq_2_16":
        x0["dlon"] = x0["eps_n"] / math.cos(sc["lat0_rad"])
    v2 = sc["speed0_fps"] ** 2
    if src["dh"]["x0_rule"] == "eq_2_17":
        x0["dh"] = x0["e_po"] + x0["e_hsf"] * sc["alt0_ft"] + x0["c_sp"] * v2
    if src["da_hat"]["x0_rule"] == "eq_2_18":
        x0["da_hat"] = (x0["ABz"] + x0["ASFz"] * G_FPS2 + x0["dgz"]
                        + (2.0 * G_FPS2 / R_SPHERE_FT) * x0["dh"])
    return x0


# --- dump in scenario_dump's format -----------------------------------------

_KIND_INDEX = {k: i for i, k in enumerate(KINDS)}
_MODEL_INDEX = {m: i for i, m in enumerate(MODEL_NAMES)}


def dump_lines(sc):
    out = []

    def num(key, v):
        out.append("%s %.17g" % (key, v))

    for k in ("lat0_rad", "lon0_rad", "alt0_ft", "speed0_fps", "heading0_rad", "gps_epoch_s",
              "duration_s", "traj_rate_hz"):
        num(k, sc[k])
    ap = sc["autopilot"]
    for k in ("roll_tau_s", "roll_rate_max_rps", "load_tau_s", "g_onset_max_gps", "fpa_tau_s",
              "speed_tau_s", "accel_tau_s", "accel_max_fps2", "max_fpa_rad", "n_min", "n_max",
              "hold_bank_max_rad", "heading_tol_rad", "alt_tol_ft", "speed_tol_fps",
              "goal_timeout_s", "substeps"):
        num("autopilot." + k, ap[k])
    num("n_maneuvers", len(sc["maneuvers"]))
    for i, m in enumerate(sc["maneuvers"]):
        for k in ("kind", "line", "duration_s", "until_t_s", "bank_rad", "has_heading_change",
                  "heading_change_rad", "has_heading", "heading_rad", "direction", "amplitude_rad",
                  "swings", "has_alt", "alt_ft", "has_max_fpa", "max_fpa_rad", "fpa_rad",
                  "load_factor", "has_n_limits", "n_min", "n_max", "has_speed", "speed_fps",
                  "has_accel", "accel_fps2"):
            v = _KIND_INDEX[m[k]] if k == "kind" else m[k]
            num("maneuvers[%d].%s" % (i, k), v)
    for name in STATE_NAMES:
        s = sc["sources"][name]
        pre = "sources.%s." % name
        num(pre + "x0", s["x0"])
        num(pre + "model", _MODEL_INDEX[s["model"]])
        for k in ("sigma", "beta_ps", "corr_dist_ft", "q_density", "draw_x0", "sigma0"):
            num(pre + k, s[k])
        num(pre + "x0_rule", RULES.index(s["x0_rule"]))
        num(pre + "line", s["line"])
        num(pre + "table_len", len(s["table"]))
        for i, (t, v) in enumerate(s["table"]):
            out.append("%stable[%d] %.17g %.17g" % (pre, i, t, v))
    for k in ("k1_ps", "k2_ps2", "k3_ps3", "sigma_pr_ft", "sigma_prr_fps", "meas_interval_s",
              "reselect_interval_s", "elev_mask_rad"):
        num(k, sc[k])
    c = sc["constellation"]
    for k in ("planes", "sats_per_plane", "inclination_rad", "period_s", "plane_spacing_rad",
              "phase_step_rad", "raan0_rad", "u0_rad"):
        num("constellation." + k, c[k])
    num("n_jam", len(sc["jam"]))
    for i, w in enumerate(sc["jam"]):
        num("jam[%d].start_s" % i, w["start_s"])
        num("jam[%d].end_s" % i, w["end_s"])
        num("jam[%d].line" % i, w["line"])
    num("gate_enabled", sc["gate_enabled"])
    num("gate_sigma", sc["gate_sigma"])
    num("linearization", ["legacy", "best_estimate"].index(sc["linearization"]))
    out.append("seed %d" % sc["seed"])
    for k in ("line_start", "line_gps_epoch", "line_constellation", "line_elev_mask", "line_maneuvers"):
        num(k, sc[k])
    out.append("name %s" % sc["name"])
    return out


def _py_dump(path):
    try:
        return dump_lines(load(path))
    except ScenarioError as e:
        return ["ERROR %s" % e]


def _same_line(a, b):
    """Numeric fields within 1e-12 relative; everything else exactly."""
    if a == b:
        return True
    ta, tb = a.split(" "), b.split(" ")
    if len(ta) != len(tb) or ta[0] != tb[0]:
        return False
    try:
        for x, y in zip(ta[1:], tb[1:]):
            fx, fy = float(x), float(y)
            if abs(fx - fy) > 1e-12 * max(abs(fx), abs(fy), 1e-300):
                return False
        return True
    except ValueError:
        return False


# Literals of every number class (decimal, signed zero, the limits of the
# double range and the rounding at them, subnormal, underflow to 0, overflow,
# hex, inf/nan, malformed, very long): both readers must take the same
# decision with the same value or message (scenario_dump --numbers).
NUMBER_CASES = [
    "0", "-0", "0.0", "0e-400", "-0.0e999", "0e99999999999999999999", "1", "+1.5", "-2.5e3",
    ".5", "5.", "1E3", "1e308", "1.7976931348623157e308", "1.7976931348623158e308",
    "1.7976931348623159e308", "-1e309", "1e400", "1e99999999999999999999",
    "2.2250738585072014e-308", "-2.2250738585072014e-308", "2.2250738585072012e-308",
    "2.2250738585072011e-308", "2.2250738585072009e-308", "1e-310", "-4.9e-324", "2e-324",
    "1e-400", "1e-99999999999999999999", "0x10", "0X1p3", "0o17", ".inf", "-.inf", ".nan",
    "inf", "nan", "NaN", "Infinity", "1_000", "1,5", "1e", "e5", ".", "+", "-", "", " 1",
    "1e+", "1.5e-3x", "\u0661",
    "0." + "0" * 300 + "1", "0." + "0" * 400 + "1", "1" + "0" * 400, "9" * 64, "9" * 65 + "x",
]


def _number_line(text):
    v, why = parse_number(text)
    return "ERROR %s" % why if why is not None else "OK %.17g" % v


def compare_numbers(exe):
    """Run scenario_dump --numbers on NUMBER_CASES; 0 if both readers agree on each."""
    c = subprocess.run([exe, "--numbers"] + NUMBER_CASES, capture_output=True, text=True,
                       check=True).stdout.splitlines()
    py = [_number_line(t) for t in NUMBER_CASES]
    diffs = [(t, a, b) for t, a, b in zip(NUMBER_CASES, c, py) if a != b]
    if len(c) != len(py):
        diffs.append(("(count)", "%d lines" % len(c), "%d lines" % len(py)))
    print("%-5s number literals (%d cases)" % ("same" if not diffs else "DIFF", len(NUMBER_CASES)))
    for t, a, b in diffs:
        print("      %r\n      C:  %s\n      py: %s" % (t, a, b))
    return 1 if diffs else 0


def compare_c(exe, paths):
    """Run the C reader on each path and on NUMBER_CASES; 0 if both read everything alike."""
    bad_numbers = compare_numbers(exe)
    bad = 0
    for path in paths:
        c = subprocess.run([exe, path], capture_output=True, text=True, check=True).stdout.splitlines()
        py = _py_dump(path)
        if c and c[0].startswith("ERROR"):
            # C: "ERROR <rc> <message>"; Python: "ERROR <message>"
            cmsg = c[0].split(" ", 2)[2]
            pmsg = py[0][len("ERROR "):] if py[0].startswith("ERROR") else "(no error)"
            if "YAML syntax error" in cmsg:
                # the problem's wording is the YAML library's: compare up to it
                cut = cmsg.index("YAML syntax error")
                ok = pmsg[:cut + 17] == cmsg[:cut + 17]
            else:
                ok = pmsg == cmsg
            print("%-5s %s\n      C:  %s\n      py: %s" % ("same" if ok else "DIFF", path, cmsg, pmsg))
            bad += 0 if ok else 1
            continue
        diffs = [(a, b) for a, b in zip(c, py) if not _same_line(a, b)]
        if len(c) != len(py):
            diffs.append(("(%d lines)" % len(c), "(%d lines)" % len(py)))
        print("%-5s %s (%d values)" % ("same" if not diffs else "DIFF", path, len(c)))
        for a, b in diffs[:10]:
            print("      C:  %s\n      py: %s" % (a, b))
        bad += 1 if diffs else 0
    print("%d of %d files differ%s" % (bad, len(paths),
                                       ", and the number literals" if bad_numbers else ""))
    return 1 if bad or bad_numbers else 0


# --- the report's e_po realization (MODEL_NOTES 5.1) ------------------------

EPO_KNOTS = [(0, 500.0), (685, 770.0), (700, 785.0), (800, 914.0), (900, 1084.0),
             (950, 1150.0), (1000, 1067.0), (1100, 989.0), (1300, 940.0), (1500, 920.0)]
EPO_TIMES = (list(range(0, 651, 50)) + [685] + list(range(700, 851, 25))
             + list(range(860, 1051, 10)) + [1075] + list(range(1100, 1501, 50)))


def pchip(knots, t):
    """Shape-preserving piecewise-cubic Hermite (Fritsch-Carlson) through knots."""
    x = [float(k[0]) for k in knots]
    y = [float(k[1]) for k in knots]
    n = len(x)
    h = [x[i + 1] - x[i] for i in range(n - 1)]
    d = [(y[i + 1] - y[i]) / h[i] for i in range(n - 1)]
    m = [0.0] * n
    for k in range(1, n - 1):
        if d[k - 1] * d[k] > 0.0:
            w1, w2 = 2 * h[k] + h[k - 1], h[k] + 2 * h[k - 1]
            m[k] = (w1 + w2) / (w1 / d[k - 1] + w2 / d[k])

    def end(h0, h1, d0, d1):
        s = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1)
        if s * d0 <= 0.0:
            return 0.0
        if d0 * d1 < 0.0 and abs(s) > abs(3 * d0):
            return 3 * d0
        return s
    m[0] = end(h[0], h[1], d[0], d[1])
    m[-1] = end(h[-1], h[-2], d[-1], d[-2])
    k = 0
    while k < n - 2 and t >= x[k + 1]:
        k += 1
    s = (t - x[k]) / h[k]
    return ((2 * s ** 3 - 3 * s ** 2 + 1) * y[k] + (s ** 3 - 2 * s ** 2 + s) * h[k] * m[k]
            + (-2 * s ** 3 + 3 * s ** 2) * y[k + 1] + (s ** 3 - s ** 2) * h[k] * m[k + 1])


def epo_table():
    return [(t, round(pchip(EPO_KNOTS, t), 1)) for t in EPO_TIMES]


def main(argv):
    if len(argv) >= 2 and argv[1] == "--epo-table":
        print(", ".join("[%d, %.1f]" % tv for tv in epo_table()))
        return 0
    if len(argv) == 3 and argv[1] == "--dump":
        print("\n".join(_py_dump(argv[2])))
        return 0
    if len(argv) >= 4 and argv[1] == "--compare-c":
        return compare_c(argv[2], argv[3:])
    if len(argv) < 2 or argv[1].startswith("-"):
        print(__doc__)
        return 2
    rc = 0
    for path in argv[1:]:
        try:
            load(path)
            print("OK    %s" % path)
        except ScenarioError as e:
            print("ERROR %s" % e)
            rc = 1
    return rc


if __name__ == "__main__":
    sys.exit(main(sys.argv))
