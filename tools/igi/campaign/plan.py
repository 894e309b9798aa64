"""The campaign's plan: its points and its blocks, in the one fixed order of the reduction.

A point is one combination of the grid's values (the cartesian product, first key slowest;
point 0 alone when there is no grid); its overrides are the definition's fixed set followed
by the point's grid values.  A block is the work unit and the resume unit: one point, one
linearization and a chunk of block_size consecutive seeds (the last chunk may be shorter),
flown by one igi-campaign-block process into DIR/blocks/p<point>_<lin>_s<first>.blk.
The plan order (point, then linearization in the definition's order, then seed) is the
order in which the reduction adds the blocks' sums: the statistics do not depend on which
worker flew a block or when.
"""

import itertools


class BlockSpec:
    """One work unit of the plan."""

    __slots__ = ("index", "point", "linearization", "seed_first", "seed_count", "sets")

    def __init__(self, index, point, linearization, seed_first, seed_count, sets):
        self.index = index
        self.point = point
        self.linearization = linearization
        self.seed_first = seed_first
        self.seed_count = seed_count
        self.sets = sets

    @property
    def name(self):
        """The block's file name in DIR/blocks."""
        return block_name(self.point, self.linearization, self.seed_first)

    @property
    def seeds(self):
        return range(self.seed_first, self.seed_first + self.seed_count)


def block_name(point, linearization, seed_first):
    return "p%d_%s_s%d.blk" % (point, linearization, seed_first)


def points(definition):
    """[{"index": p, "grid": {KEY: VALUE}, "sets": ["KEY=VALUE", ...]}] in point order.

    "grid" is the point's grid values; "sets" every override of the point in the order
    igi-sim applies them (fixed set first, then the grid's)."""
    fixed = ["%s=%s" % (k, v) for k, v in definition["set"]]
    axes = definition["grid"]
    keys = [k for k, _ in axes]
    out = []
    for p, combo in enumerate(itertools.product(*[vals for _, vals in axes])):
        grid = dict(zip(keys, combo, strict=True))
        out.append({"index": p, "grid": grid,
                    "sets": fixed + ["%s=%s" % (k, v) for k, v in zip(keys, combo, strict=True)]})
    return out


def blocks(definition, pts=None):
    """Every BlockSpec of the campaign, in plan order."""
    pts = points(definition) if pts is None else pts
    first = definition["seeds"]["first"]
    count = definition["seeds"]["count"]
    size = definition["block_size"]
    out = []
    for pt in pts:
        for lin in definition["linearizations"]:
            for s in range(first, first + count, size):
                n = min(size, first + count - s)
                out.append(BlockSpec(len(out), pt["index"], lin, s, n, pt["sets"]))
    return out


def n_runs(definition):
    """Runs in the campaign: points x linearizations x seeds."""
    n_points = 1
    for _, vals in definition["grid"]:
        n_points *= len(vals)
    return n_points * len(definition["linearizations"]) * definition["seeds"]["count"]
