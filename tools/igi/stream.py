"""The filter input stream (docs/filter_inputs.md) read in Python: the text format that
`igi-sim --dump-inputs` and tools/igi/reference/make_stream.py write.  Standard library only."""

import math

DESIGNS = ("A", "B", "C", "D")
LINEARIZATIONS = ("legacy", "best_estimate")

_FIELDS = {"init": 8, "ins": 12, "tu": 1, "pr": 6, "prr": 9, "baro": 2}


def parse_stream(path):
    """Read a filter input stream; return (hint, records).

    hint: dict with optional 'design' and 'linearization'.
    records: list of (keyword, tuple of floats); sat_id is kept as a float; a baro
    record is (t_s, z_ft), the baro minus the INS altitude (design D's measurement).
    Raises ValueError naming the line on any malformed record.
    """
    hint = {}
    records = []
    seen_version = False
    with open(path, "r", encoding="ascii") as fh:
        for lineno, raw in enumerate(fh, 1):
            line = raw.split("#", 1)[0].split()
            if not line:
                continue
            key, args = line[0], line[1:]
            where = "%s:%d" % (path, lineno)
            if not seen_version:
                if key != "stream" or args != ["1"]:
                    raise ValueError("%s: expected 'stream 1' first" % where)
                seen_version = True
                continue
            if key == "design":
                if (len(args) != 3 or args[0] not in DESIGNS or args[1] != "linearization"
                        or args[2] not in LINEARIZATIONS):
                    raise ValueError("%s: bad design record" % where)
                hint = {"design": args[0], "linearization": args[2]}
                continue
            if key not in _FIELDS:
                raise ValueError("%s: unknown record '%s'" % (where, key))
            if len(args) != _FIELDS[key]:
                raise ValueError("%s: %s needs %d fields" % (where, key, _FIELDS[key]))
            vals = tuple(float(a) for a in args)
            if not all(math.isfinite(v) for v in vals):
                raise ValueError("%s: non-finite field" % where)
            records.append((key, vals))
    if not seen_version:
        raise ValueError("%s: empty stream" % path)
    return hint, records
