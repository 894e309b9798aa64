"""The ordered reduction of a campaign's blocks.

For each (point, linearization) the blocks are read one at a time in plan order and their
per-cycle sums added elementwise (numpy float64, always in that order), their per-run rows
appended: the result is the same bytes whatever the number of workers and the order in
which the blocks were finished.  Memory: one block plus one set of sums ([K][n] per design)
at a time; the per-run table (runs x fields) is the only part that grows with the runs.

A block whose process failed (DIR/blocks/<name>.failed) and a point the scenario reader
refused (campaign.json) count their runs failed with the message; they add no sums.
"""

import numpy as np

from . import blockfile


class ReduceError(Exception):
    """Blocks that do not fit together or do not fit the plan; names the block."""


SUM_SUFFIXES = ("sum_err", "sum_err2", "sum_var", "sum_nees1", "sum_nees_group",
                "sum_nis_pr", "n_pr", "sum_nis_prr", "n_prr", "sum_nis_baro", "n_baro")
CYCLE_ARRAYS = ("cycle_t_s", "cycle_jammed", "cycle_ft_per_rad_e", "cycle_ft_per_rad_n")


class Reduced:
    """The sums of one (point, linearization) over its ok runs, and its per-run table.

    .n_ok, .designs, .states {D: [names]}, .groups (the header's), .windows (the header's),
    .cycle {name: [K] array} (empty when no run was ok), .sums {array name: summed array},
    .run_fields, .runs ([n][F] array, NaN rows for failed runs), .statuses
    [(seed, "ok"|"failed", error or None)] in seed order, .software_version, .precision."""

    def __init__(self, designs):
        self.designs = list(designs)
        self.n_ok = 0
        self.states = None
        self.groups = None
        self.windows = None
        self.cycle = {}
        self.sums = {}
        self.run_fields = None
        self.rows = []
        self.statuses = []
        self.software_version = None
        self.precision = None

    @property
    def runs(self):
        """[n][F]: every run's row in seed order (NaN for a run that failed)."""
        f = len(self.run_fields or [])
        parts = [np.full((r, f), np.nan) if isinstance(r, int) else r for r in self.rows]
        return np.concatenate(parts, axis=0) if parts else np.zeros((0, f))

    def add_failed(self, seeds, msg):
        """Runs that did not fly (a refused point, a worker process that failed)."""
        seeds = list(seeds)
        for s in seeds:
            self.statuses.append((s, "failed", msg))
        self.rows.append(len(seeds))

    def add_block(self, blk, where):
        """Add one block (after the ones before it in plan order)."""
        h = blk.header
        if h["designs"] != self.designs:
            raise ReduceError("%s: designs %s, the campaign's are %s"
                              % (where, h["designs"], self.designs))
        for key in ("software_version", "precision"):
            mine = getattr(self, key)
            if mine is None:
                setattr(self, key, h[key])
            elif mine != h[key]:
                raise ReduceError("%s: %s %r differs from the other blocks' %r (blocks from "
                                  "different builds do not mix)" % (where, key, h[key], mine))
        if self.run_fields is None:
            self.run_fields = list(h["run_fields"])
        elif list(h["run_fields"]) != self.run_fields:
            raise ReduceError("%s: run_fields differ from the other blocks'" % where)
        for r in h["runs"]:
            self.statuses.append((r["seed"], r["status"], r["error"]))
        self.rows.append(np.array(blk["runs"], dtype=np.float64))
        if h["n_ok"] == 0:
            return
        if self.n_ok == 0 and not self.cycle:
            self.states = {d: list(h["states"][d]) for d in self.designs}
            self.groups = h["groups"]
            self.windows = h["windows"]
            for name in CYCLE_ARRAYS:
                self.cycle[name] = np.array(blk[name], dtype=np.float64)
            for d in self.designs:
                for suf in SUM_SUFFIXES:
                    name = "%s.%s" % (d, suf)
                    self.sums[name] = np.zeros_like(blk[name], dtype=np.float64)
            for name in ("none.sum_err", "none.sum_err2"):
                self.sums[name] = np.zeros_like(blk[name], dtype=np.float64)
        else:
            if {d: list(h["states"][d]) for d in self.designs} != self.states:
                raise ReduceError("%s: states differ from the other blocks'" % where)
            if h["groups"] != self.groups:
                raise ReduceError("%s: groups differ from the other blocks'" % where)
            for name in CYCLE_ARRAYS:
                if not np.array_equal(blk[name], self.cycle[name]):
                    raise ReduceError("%s: %s differs from the other blocks' (the same point "
                                      "must fly the same trajectory)" % (where, name))
            if h["windows"] != self.windows:
                raise ReduceError("%s: windows differ from the other blocks'" % where)
        for name in self.sums:
            self.sums[name] += blk[name]
        self.n_ok += h["n_ok"]


def reduce_point_lin(specs, designs, block_path, failed_note, refused):
    """The Reduced of one (point, linearization) from its BlockSpecs (in plan order).

    block_path(spec) -> path of its .blk (or None when the block's process failed);
    failed_note(spec) -> the failure message of such a block; refused: the point's
    precheck message (its runs all failed, no blocks read) or None."""
    red = Reduced(designs)
    for spec in specs:
        if refused is not None:
            red.add_failed(spec.seeds, refused)
            continue
        path = block_path(spec)
        if path is None:
            red.add_failed(spec.seeds, failed_note(spec))
            continue
        try:
            blk = blockfile.read_block(path)
        except blockfile.BlockError as e:
            raise ReduceError(str(e)) from None
        h = blk.header
        if (h["linearization"] != spec.linearization or h["seed_first"] != spec.seed_first
                or h["seed_count"] != spec.seed_count or list(h["sets"]) != list(spec.sets)):
            raise ReduceError("%s: the header (linearization %s, seeds %d:%d, sets %s) does "
                              "not match the plan's block" % (path, h["linearization"],
                                                               h["seed_first"], h["seed_count"],
                                                               h["sets"]))
        red.add_block(blk, path)
    return red
