"""The campaign definition: a YAML file and/or command-line flags, validated into one dict.

A campaign (docs/campaign.md) is a scenario, the designs and linearizations to fly, a seed
range, the runs per work unit (block_size), fixed scenario overrides (set) and an optional
grid of overrides whose cartesian product gives the campaign's points:

    name: text
    scenario: path                 # relative to the campaign file
    designs: [A, B, C, D]           # D: igi's design (docs/design_d.md), not the report's
    linearizations: [legacy, best_estimate]
    seeds: {first: 1, count: 200}
    block_size: 25
    set: {KEY: VALUE, ...}
    grid: {KEY: [v1, v2, ...], ...}
    keep_runs: false

The validated definition is canonical: designs in A, B, C, D order, linearizations in the
order legacy, best_estimate, every override value a string (the text igi-sim's --set gets),
set and grid as lists of [KEY, VALUE] / [KEY, [VALUES]] pairs in the order given (the grid's
order is the points' order: first key slowest).  Its hash (definition_hash) covers the
canonical JSON of the definition and the scenario file's bytes, so a campaign directory
is resumed only by the campaign that made it.

Errors raise DefinitionError, whose message names the file and the key, or the flag; the
CLI turns it into exit status 2.
"""

import hashlib
import json
import os
import re

DESIGNS = ("A", "B", "C", "D")
LINEARIZATIONS = ("legacy", "best_estimate")
MAX_SEED = 2 ** 53
# Seeds per point: the per-run status of campaign.json (~110 bytes a run), the blocks'
# per-run rows (~400 bytes) and the orchestrator's memory at the reduction (~1.2 kB a
# run) grow with the runs (docs/campaign.md, "Limits"); 10^6 keeps a point within ~1.2 GB.
MAX_COUNT = 1000000
MAX_BLOCK = 100000
DEFAULT_BLOCK_SIZE = 25
DEFAULT_SEEDS = {"first": 1, "count": 200}
KEYS = ("name", "scenario", "designs", "linearizations", "seeds", "block_size", "set",
        "grid", "keep_runs")

# A dotted scenario path: mapping keys, each with optional [i] sequence indices.
_PART = r"[A-Za-z_][A-Za-z0-9_]*(\[[0-9]+\])*"
_KEY_RE = re.compile(r"^%s(\.%s)*$" % (_PART, _PART))


class DefinitionError(Exception):
    """A campaign definition that cannot be used; the message names where and what."""


def _scalar_text(value, where):
    """The --set text of a YAML scalar (strings as written, numbers in Python's shortest
    round-trip form, booleans as true/false)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if value != value or value in (float("inf"), float("-inf")):
            raise DefinitionError("%s: must be a finite number or a word, got %r" % (where, value))
        return repr(value)
    if isinstance(value, str):
        if value == "" or "\n" in value or "\r" in value:
            raise DefinitionError("%s: must be a non-empty one-line scalar, got %r"
                                  % (where, value))
        return value
    raise DefinitionError("%s: must be a scalar (number or word), got %s"
                          % (where, type(value).__name__ if value is not None else "nothing"))


def _check_key(key, where):
    if not isinstance(key, str) or not _KEY_RE.match(key):
        raise DefinitionError("%s: %r is not a scenario field's dotted name "
                              "(e.g. jamming[0].start_s, error_sources.e_po.sigma_ft)"
                              % (where, key))
    return key


def _int(value, where, lo, hi):
    if isinstance(value, bool) or not isinstance(value, int):
        raise DefinitionError("%s: must be an integer, got %r" % (where, value))
    if not lo <= value <= hi:
        raise DefinitionError("%s: must be in %d..%d, got %d" % (where, lo, hi, value))
    return value


def _name_list(value, allowed, where):
    if isinstance(value, str):
        value = [v.strip() for v in value.split(",")]
    if not isinstance(value, list) or not value:
        raise DefinitionError("%s: must be a non-empty list of %s" % (where, ", ".join(allowed)))
    for v in value:
        if v not in allowed:
            raise DefinitionError("%s: %r is not one of %s" % (where, v, ", ".join(allowed)))
    if len(set(value)) != len(value):
        raise DefinitionError("%s: %s listed twice" % (where, ", ".join(
            sorted({v for v in value if value.count(v) > 1}))))
    return [v for v in allowed if v in value]


def validate(raw, base_dir, src):
    """The canonical definition of raw (a dict from YAML and flags) and the resolved
    scenario path.  src names the origin in messages (the file, or 'command line');
    base_dir is where a relative scenario path starts.  Returns (definition, scenario_path).
    """
    if not isinstance(raw, dict):
        raise DefinitionError("%s: a campaign definition is a mapping of %s"
                              % (src, ", ".join(KEYS)))
    for k in raw:
        if k not in KEYS:
            raise DefinitionError("%s: key '%s': unknown (known keys: %s)"
                                  % (src, k, ", ".join(KEYS)))

    def at(key):
        return "%s: key '%s'" % (src, key)

    scen = raw.get("scenario")
    if not isinstance(scen, str) or not scen:
        raise DefinitionError("%s: must be the scenario file's path" % at("scenario"))
    scen_path = os.path.normpath(os.path.join(base_dir, scen))
    if not os.path.isfile(scen_path):
        raise DefinitionError("%s: no such file %s" % (at("scenario"), scen_path))
    name = raw.get("name", os.path.splitext(os.path.basename(scen))[0])
    if not isinstance(name, str) or not name or "\n" in name:
        raise DefinitionError("%s: must be a one-line text" % at("name"))
    designs = _name_list(raw.get("designs", list(DESIGNS)), DESIGNS, at("designs"))
    lins = _name_list(raw.get("linearizations", list(LINEARIZATIONS)), LINEARIZATIONS,
                      at("linearizations"))
    seeds = raw.get("seeds", DEFAULT_SEEDS)
    if not isinstance(seeds, dict) or set(seeds) - {"first", "count"} or "count" not in seeds:
        raise DefinitionError("%s: must be {first: N, count: M}" % at("seeds"))
    first = _int(seeds.get("first", 1), at("seeds.first"), 0, MAX_SEED)
    count = _int(seeds["count"], at("seeds.count"), 1, MAX_COUNT)
    if first + count - 1 > MAX_SEED:
        raise DefinitionError("%s: the last seed %d is beyond 2^53" % (at("seeds"),
                                                                         first + count - 1))
    block = _int(raw.get("block_size", DEFAULT_BLOCK_SIZE), at("block_size"), 1, MAX_BLOCK)
    keep = raw.get("keep_runs", False)
    if not isinstance(keep, bool):
        raise DefinitionError("%s: must be true or false, got %r" % (at("keep_runs"), keep))

    sets = raw.get("set") or {}
    sets = list(sets.items()) if isinstance(sets, dict) else sets
    if not isinstance(sets, list):
        raise DefinitionError("%s: must be a mapping KEY: VALUE" % at("set"))
    fixed = []
    for pair in sets:
        if not (isinstance(pair, (list, tuple)) and len(pair) == 2):
            raise DefinitionError("%s: must be a mapping KEY: VALUE" % at("set"))
        k = _check_key(pair[0], at("set"))
        if k in [x[0] for x in fixed]:
            raise DefinitionError("%s: %s given twice" % (at("set"), k))
        fixed.append([k, _scalar_text(pair[1], at("set.%s" % k))])

    grid = raw.get("grid") or {}
    grid = list(grid.items()) if isinstance(grid, dict) else grid
    if not isinstance(grid, list):
        raise DefinitionError("%s: must be a mapping KEY: [v1, v2, ...]" % at("grid"))
    axes = []
    for pair in grid:
        if not (isinstance(pair, (list, tuple)) and len(pair) == 2):
            raise DefinitionError("%s: must be a mapping KEY: [v1, v2, ...]" % at("grid"))
        k = _check_key(pair[0], at("grid"))
        if k in [x[0] for x in axes]:
            raise DefinitionError("%s: %s given twice" % (at("grid"), k))
        if k in [x[0] for x in fixed]:
            raise DefinitionError("%s: %s is also in set (a key is fixed or swept, not both)"
                                  % (at("grid"), k))
        vals = pair[1]
        if not isinstance(vals, list) or not vals:
            raise DefinitionError("%s: must be a non-empty list of values" % at("grid.%s" % k))
        texts = [_scalar_text(v, at("grid.%s" % k)) for v in vals]
        if len(set(texts)) != len(texts):
            raise DefinitionError("%s: a value is listed twice" % at("grid.%s" % k))
        axes.append([k, texts])

    definition = {"name": name, "scenario": scen, "designs": designs, "linearizations": lins,
                  "seeds": {"first": first, "count": count}, "block_size": block,
                  "set": fixed, "grid": axes, "keep_runs": keep}
    return definition, os.path.abspath(scen_path)


def to_public(definition):
    """The definition as campaign.json and stats.json show it: set and grid as mappings (as
    in the campaign file) and "grid_keys", the grid's order (first key slowest)."""
    out = dict(definition)
    out["set"] = {k: v for k, v in definition["set"]}
    out["grid"] = {k: list(v) for k, v in definition["grid"]}
    out["grid_keys"] = [k for k, _ in definition["grid"]]
    out["set_keys"] = [k for k, _ in definition["set"]]
    return out


def from_public(public):
    """The canonical definition back from to_public's form."""
    out = {k: v for k, v in public.items() if k not in ("grid_keys", "set_keys", "hash")}
    out["set"] = [[k, public["set"][k]] for k in public["set_keys"]]
    out["grid"] = [[k, list(public["grid"][k])] for k in public["grid_keys"]]
    return out


def load_yaml(path):
    """The raw mapping of a campaign YAML file (PyYAML safe_load)."""
    import yaml  # here: only a campaign file needs PyYAML

    try:
        with open(path, encoding="utf-8") as fh:
            raw = yaml.safe_load(fh)
    except OSError as e:
        raise DefinitionError("%s: cannot read: %s" % (path, e.strerror)) from e
    except yaml.YAMLError as e:
        raise DefinitionError("%s: not valid YAML: %s" % (path, str(e).replace("\n", " "))) \
            from e
    if raw is None:
        raw = {}
    if not isinstance(raw, dict):
        raise DefinitionError("%s: a campaign file is a mapping of %s" % (path, ", ".join(KEYS)))
    return raw


def _parse_kv(text, flag):
    if "=" not in text:
        raise DefinitionError("%s '%s': needs KEY=VALUE" % (flag, text))
    k, v = text.split("=", 1)
    return _check_key(k, "%s '%s'" % (flag, text)), v


def from_sources(path=None, scenario=None, designs=None, linearizations=None, seeds=None,
                 sets=(), grids=(), block_size=None, keep_runs=False, default_scenario=None):
    """The definition from a campaign file (path, optional) overlaid with the flags.

    Flags replace the file's values; --set K=V replaces or adds one fixed override;
    --grid K=v1,v2 replaces or adds one grid axis.  Without a file and without --scenario
    the default_scenario is used.  Returns (definition, scenario_path)."""
    raw = load_yaml(path) if path else {}
    base = os.path.dirname(os.path.abspath(path)) if path else os.getcwd()
    src = path if path else "command line"
    if scenario is not None:
        raw["scenario"] = os.path.relpath(os.path.abspath(scenario), base)
    elif "scenario" not in raw and default_scenario is not None:
        raw["scenario"] = os.path.relpath(default_scenario, base)
    if designs is not None:
        raw["designs"] = _flag_list(designs, DESIGNS, "--designs")
    if linearizations is not None:
        raw["linearizations"] = _flag_list(linearizations, LINEARIZATIONS, "--linearizations")
    if seeds is not None:
        m = re.match(r"^([0-9]+):([0-9]+)$", seeds)
        if not m:
            raise DefinitionError("--seeds '%s': needs FIRST:COUNT (decimal integers)" % seeds)
        raw["seeds"] = {"first": int(m.group(1)), "count": int(m.group(2))}
        try:
            _int(raw["seeds"]["count"], "--seeds COUNT", 1, MAX_COUNT)
            _int(raw["seeds"]["first"], "--seeds FIRST", 0, MAX_SEED)
        except DefinitionError as e:
            raise DefinitionError("%s (--seeds '%s')" % (e, seeds)) from None
    if block_size is not None:
        if not re.match(r"^[0-9]+$", block_size) or not 1 <= int(block_size) <= MAX_BLOCK:
            raise DefinitionError("--block-size '%s': needs an integer 1..%d"
                                  % (block_size, MAX_BLOCK))
        raw["block_size"] = int(block_size)
    if keep_runs:
        raw["keep_runs"] = True
    if sets:
        fixed = raw.get("set") or {}
        if not isinstance(fixed, dict):
            raise DefinitionError("%s: key 'set': must be a mapping KEY: VALUE" % src)
        fixed = dict(fixed)
        for s in sets:
            k, v = _parse_kv(s, "--set")
            fixed[k] = v
        raw["set"] = fixed
    if grids:
        grid = raw.get("grid") or {}
        if not isinstance(grid, dict):
            raise DefinitionError("%s: key 'grid': must be a mapping KEY: [values]" % src)
        grid = dict(grid)
        for g in grids:
            k, v = _parse_kv(g, "--grid")
            vals = [x for x in v.split(",")]
            if any(x == "" for x in vals):
                raise DefinitionError("--grid '%s': needs KEY=v1,v2,... (no empty value)" % g)
            grid[k] = vals
        raw["grid"] = grid
    if "scenario" not in raw:
        raise DefinitionError("%s: no scenario (key 'scenario' or --scenario FILE)" % src)
    return validate(raw, base, src)


def _flag_list(text, allowed, flag):
    try:
        return _name_list(text, allowed, "%s '%s'" % (flag, text))
    except DefinitionError:
        raise


def canonical_json(obj):
    """The canonical JSON text of obj (sorted keys, no spaces), for hashing."""
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=True,
                      allow_nan=False)


def definition_hash(definition, scenario_path):
    """sha256 of the definition's canonical JSON and the scenario file's bytes (hex)."""
    h = hashlib.sha256()
    h.update(canonical_json(definition).encode("ascii"))
    h.update(b"\0")
    with open(scenario_path, "rb") as fh:
        h.update(fh.read())
    return h.hexdigest()
