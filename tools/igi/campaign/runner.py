"""A campaign from definition to stats.json: its directory, the pre-check of its points,
running and resuming its blocks, Slurm shares, the reduction and the report.

    DIR/campaign.json   the definition (as given, canonical) and what it resolved to, the
                        worker build (software_version and precision, from the worker's
                        --version when the directory is made), the definition hash, the
                        points' pre-check, the per-run status, the timing (each session
                        of run / resume, and their total)
    DIR/blocks/*.blk    the finished blocks (plan.block_name); *.blk.failed for a block
                        whose worker process failed
    DIR/stats.json      the statistics (stats.py); the same bytes for any worker count,
                        any completion order, and after a resume
    DIR/summary.md, DIR/figures/   report.write_outputs (when the report module is there)

A directory is resumed only by the campaign that made it (same definition hash: the
canonical definition and the scenario file's bytes) and flown only by a worker of the
build that made it (same software_version and precision; a block of another build is
not one of its blocks).  Before any block is dispatched every
point is checked once with `igi-sim --dump-scenario-json - --set ...` (the igi-sim next to
the worker): a point the scenario reader refuses is recorded with its message and its runs
are failed without being flown.
"""

import datetime
import json
import os
import subprocess
import sys
import time

from . import definition as defn
from . import execute, plan, reduce, stats

CAMPAIGN_FORMAT = "igi-campaign"
CAMPAIGN_VERSION = 1
WORKER_NAME = "igi-campaign-block"


class CampaignError(Exception):
    """A campaign that cannot go on (the message says why); the CLI exits 1."""


def default_exe():
    """build/host-double/igi-campaign-block of this repository."""
    from igi.common import ROOT

    return os.path.join(ROOT, "build", "host-double", WORKER_NAME)


def _now():
    return datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


def _write_json(path, obj):
    execute.write_atomic(path, (json.dumps(obj, indent=1, sort_keys=True, allow_nan=False)
                                + "\n").encode("utf-8"))


def _check_exe(exe):
    if not (os.path.isfile(exe) and os.access(exe, os.X_OK)):
        raise defn.DefinitionError("--exe %s: no such executable (build it: cmake --build "
                                   "build/host-double --target %s)" % (exe, WORKER_NAME))


def worker_build(exe):
    """(software_version, precision) of the worker executable, from its --version line
    "igi-campaign-block VERSION PRECISION" (CampaignError when it gives none)."""
    try:
        p = subprocess.run([exe, "--version"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           check=False, timeout=60)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise CampaignError("%s --version: cannot run it: %s" % (exe, e)) from e
    words = p.stdout.decode("utf-8", "replace").split()
    if p.returncode != 0 or len(words) != 3 or words[0] != WORKER_NAME:
        raise CampaignError("%s --version: not an %s (exit %d, output %r)"
                            % (exe, WORKER_NAME, p.returncode, p.stdout[:200]))
    return words[1], words[2]


def _build_of(camp):
    """The campaign's worker build (software_version, precision), or None (a directory
    made before campaign.json recorded it)."""
    if camp.get("software_version") is None or camp.get("precision") is None:
        return None
    return camp["software_version"], camp["precision"]


def check_build(camp, exe):
    """Refuse a worker executable of another build than the campaign's (CampaignError):
    its blocks would not be one campaign's.  A directory without a recorded build adopts
    this executable's."""
    build = worker_build(exe)
    mine = _build_of(camp)
    if mine is None:
        camp["software_version"], camp["precision"] = build
    elif build != mine:
        raise CampaignError("%s is igi-campaign-block %s %s, but the campaign was made by %s "
                            "%s: use that build (--exe) or another --out"
                            % (exe, build[0], build[1], mine[0], mine[1]))
    return build


def check_scheduler(definition, scheduler):
    """keep_runs needs the worker's --run-dir on the client's filesystem: refused with a
    scheduler (DefinitionError)."""
    if scheduler and definition.get("keep_runs"):
        raise defn.DefinitionError("--scheduler: keep_runs (--keep-runs) is not possible on a "
                                   "Dask cluster (the workers would write the runs' outputs "
                                   "to a path of the client); run it locally, or without "
                                   "keep_runs")


def _ready(camp, exe, scheduler):
    """The checks before a directory's blocks are looked at or flown: the executable, its
    build against the campaign's, keep_runs against a scheduler."""
    exe = os.path.abspath(exe or default_exe())
    _check_exe(exe)
    check_scheduler(_definition_of(camp), scheduler)
    check_build(camp, exe)


def precheck(exe, scenario_path, pts):
    """[{index, sets, check, error}] for each point: check "ok", "refused" (error: igi-sim's
    message) or "skipped" (no igi-sim next to the worker)."""
    sim = os.path.join(os.path.dirname(os.path.abspath(exe)), "igi-sim")
    out = []
    for pt in pts:
        rec = {"index": pt["index"], "sets": pt["sets"], "check": "skipped", "error": None}
        if os.path.isfile(sim) and os.access(sim, os.X_OK):
            argv = [sim, "--scenario", scenario_path]
            for s in pt["sets"]:
                argv += ["--set", s]
            argv += ["--dump-scenario-json", "-"]
            p = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               check=False)
            if p.returncode == 0:
                rec["check"] = "ok"
            else:
                lines = [ln.strip() for ln in p.stderr.decode("utf-8", "replace").splitlines()
                         if ln.strip() and not ln.startswith("usage:")]
                rec["check"] = "refused"
                rec["error"] = lines[0] if lines else "igi-sim exit %d" % p.returncode
        out.append(rec)
    return out


def _blocks_dir(out_dir):
    return os.path.join(out_dir, "blocks")


def load_campaign(out_dir):
    """DIR/campaign.json (CampaignError when there is none or it is not one)."""
    path = os.path.join(out_dir, "campaign.json")
    try:
        with open(path, encoding="utf-8") as fh:
            camp = json.load(fh)
    except OSError as e:
        raise CampaignError("%s: cannot read: %s (not a campaign directory)"
                            % (path, e.strerror)) from e
    except ValueError as e:
        raise CampaignError("%s: not JSON: %s" % (path, e)) from e
    if camp.get("format") != CAMPAIGN_FORMAT or camp.get("version") != CAMPAIGN_VERSION:
        raise CampaignError("%s: not an igi campaign (version %d)" % (path, CAMPAIGN_VERSION))
    return camp


def prepare(definition, scenario_path, out_dir, exe=None):
    """Create (or reopen) the campaign directory; return its campaign.json dict.

    A directory holding another campaign (different definition hash) is refused."""
    exe = exe or default_exe()
    h = defn.definition_hash(definition, scenario_path)
    cpath = os.path.join(out_dir, "campaign.json")
    if os.path.exists(cpath):
        camp = load_campaign(out_dir)
        if camp.get("definition_hash") != h:
            raise CampaignError("%s holds another campaign (its definition or scenario file "
                                "differs); choose another --out or remove it" % out_dir)
        camp["resolved"]["scenario_path"] = scenario_path
        return camp
    _check_exe(exe)
    build = worker_build(exe)
    pts = plan.points(definition)
    checked = precheck(exe, scenario_path, pts)
    if all(c["check"] == "refused" for c in checked):
        raise defn.DefinitionError("the scenario reader refuses every point of the campaign; "
                                   "first: %s" % checked[0]["error"])
    os.makedirs(_blocks_dir(out_dir), exist_ok=True)
    camp = {"format": CAMPAIGN_FORMAT, "version": CAMPAIGN_VERSION,
            "definition": defn.to_public(definition), "definition_hash": h,
            "resolved": {"scenario_path": scenario_path,
                         "n_points": len(pts), "n_blocks": len(plan.blocks(definition, pts)),
                         "n_runs": plan.n_runs(definition)},
            "software_version": build[0], "precision": build[1],
            "points": checked, "runs": [], "sessions": [],
            "status": "incomplete"}
    _write_json(cpath, camp)
    return camp


def _definition_of(camp):
    return defn.from_public(camp["definition"])


def _refused(camp):
    return {p["index"]: "scenario refused: %s" % p["error"]
            for p in camp["points"] if p["check"] == "refused"}


def remove_debris(out_dir):
    """Remove the temporary files a killed orchestrator left in DIR/blocks (run and resume
    only: a Slurm share never does, another share may be writing its own)."""
    bdir = _blocks_dir(out_dir)
    if not os.path.isdir(bdir):
        return
    for name in os.listdir(bdir):
        if name.startswith(".") and ".tmp." in name:
            try:
                os.remove(os.path.join(bdir, name))
            except OSError:
                pass


def block_state(camp, out_dir):
    """(specs, done, pending): every block of the plan; the names of the valid finished
    blocks; the specs still to fly (not refused, no valid .blk).  A .blk that is not the
    plan's block (torn, foreign) is removed so that it is flown again."""
    definition = _definition_of(camp)
    specs = plan.blocks(definition)
    refused = _refused(camp)
    bdir = _blocks_dir(out_dir)
    done, pending = set(), []
    for spec in specs:
        if spec.point in refused:
            continue
        path = os.path.join(bdir, spec.name)
        if os.path.exists(path):
            if execute.valid_block(path, spec, definition["designs"], _build_of(camp)):
                done.add(spec.name)
                continue
            os.remove(path)
        pending.append(spec)
    return specs, done, pending


def fly(camp, out_dir, specs_to_fly, workers=None, scheduler=None, exe=None, progress=True):
    """Fly the given blocks into DIR/blocks; return (runs flown, runs failed)."""
    exe = os.path.abspath(exe or default_exe())
    _check_exe(exe)
    definition = _definition_of(camp)
    check_scheduler(definition, scheduler)
    build = check_build(camp, exe)
    scen = camp["resolved"]["scenario_path"]
    bdir = _blocks_dir(out_dir)
    os.makedirs(bdir, exist_ok=True)
    total = plan.n_runs(definition)
    left = sum(s.seed_count for s in specs_to_fly)
    refused = _refused(camp)
    n_refused = sum(s.seed_count for s in plan.blocks(definition) if s.point in refused)
    bar = execute.Progress(total, done=total - left, failed=n_refused, enabled=progress)
    jobs = []
    for spec in specs_to_fly:
        run_dir = None
        if definition["keep_runs"]:
            run_dir = os.path.join(os.path.abspath(out_dir), "runs",
                                   "p%d_%s" % (spec.point, spec.linearization))
            os.makedirs(run_dir, exist_ok=True)
        jobs.append((spec, execute.worker_argv(exe, scen, spec, definition["designs"],
                                               run_dir)))
    counts = {"flown": 0, "failed": 0}

    def on_done(spec, rc, out, err):
        _, n_failed, _ = execute.accept(bdir, spec, definition["designs"], rc, out, err, build)
        counts["flown"] += spec.seed_count
        counts["failed"] += n_failed
        bar.update(spec.seed_count, n_failed)

    if not jobs:
        return 0, 0
    if scheduler:
        execute.run_dask(jobs, scheduler, scen, on_done)
    else:
        execute.run_local(jobs, workers or os.cpu_count() or 1, on_done)
    return counts["flown"], counts["failed"]


def compute_stats(camp, out_dir):
    """The stats.json dict of a campaign whose blocks are all there (ReduceError /
    CampaignError otherwise), and the per-run status list."""
    definition = _definition_of(camp)
    designs = definition["designs"]
    bdir = _blocks_dir(out_dir)
    refused = _refused(camp)
    specs = plan.blocks(definition)
    missing = [s.name for s in specs if s.point not in refused
               and not os.path.exists(os.path.join(bdir, s.name))
               and not os.path.exists(os.path.join(bdir, s.name) + execute.FAILED_SUFFIX)]
    if missing:
        raise CampaignError("%s: %d of %d blocks are not there yet (first: %s); fly them "
                            "(campaign.py resume / worker) before reducing"
                            % (bdir, len(missing), len(specs), missing[0]))

    def block_path(spec):
        p = os.path.join(bdir, spec.name)
        return p if os.path.exists(p) else None

    def failed_note(spec):
        p = os.path.join(bdir, spec.name) + execute.FAILED_SUFFIX
        try:
            with open(p, encoding="utf-8") as fh:
                return json.load(fh)["message"]
        except (OSError, ValueError, KeyError):
            return "igi-campaign-block failed (no readable %s)" % p

    runs_status = []
    points_out = []
    top_axis = None
    software = precision = None
    for pt in plan.points(definition):
        p = pt["index"]
        lin_out = {}
        statuses = []
        axis_pt = None
        for lin in definition["linearizations"]:
            sp = [s for s in specs if s.point == p and s.linearization == lin]
            red = reduce.reduce_point_lin(sp, designs, block_path, failed_note, refused.get(p))
            for key in ("software_version", "precision"):
                v = getattr(red, key)
                mine = software if key == "software_version" else precision
                if v is not None and mine is not None and v != mine:
                    raise reduce.ReduceError("point %d %s: %s %r differs from the other "
                                             "blocks' %r" % (p, lin, key, v, mine))
            software = software or red.software_version
            precision = precision or red.precision
            statuses.append(red.statuses)
            for seed, st, err in red.statuses:
                runs_status.append({"point": p, "linearization": lin, "seed": seed,
                                    "status": st, "error": err})
            if red.n_ok > 0:
                entry, axis = stats.lin_stats(red, designs)
                lin_out[lin] = entry
                axis_pt = axis_pt or axis
        counts = {"requested": sum(len(s) for s in statuses),
                  "ok": sum(1 for s in statuses for _, st, _ in s if st == "ok")}
        counts["failed"] = counts["requested"] - counts["ok"]
        entry = {"index": p, "sets": dict(kv.split("=", 1) for kv in pt["sets"]),
                 "grid": pt["grid"], "runs": counts, "errors": stats.first_errors(statuses),
                 "lin": lin_out}
        if axis_pt is not None:
            entry.update(axis_pt)
            top_axis = top_axis or axis_pt
        points_out.append(entry)
    out = {"format": stats.FORMAT, "version": stats.VERSION, "software_version": software,
           "precision": precision,
           "definition": dict(defn.to_public(definition), hash=camp["definition_hash"]),
           "t_s": None, "jammed": None, "windows": None, "jam_windows_s": None,
           "ft_per_rad_e": None, "ft_per_rad_n": None, "points": points_out}
    if top_axis is not None:
        out.update(top_axis)
    return out, runs_status


def finish(camp, out_dir, report=True):
    """Reduce DIR into stats.json, record the per-run status, write the report."""
    st, runs_status = compute_stats(camp, out_dir)
    execute.write_atomic(os.path.join(out_dir, "stats.json"), stats.dumps(st).encode("ascii"))
    camp["runs"] = runs_status
    if _build_of(camp) is None:   # a directory made before campaign.json recorded it
        camp["software_version"], camp["precision"] = st["software_version"], st["precision"]
    camp["status"] = "complete"
    _write_json(os.path.join(out_dir, "campaign.json"), camp)
    if report:
        write_report(out_dir, st)
    return st


def write_report(out_dir, st):
    """report.write_outputs(DIR, stats) when the report module is there; else a note."""
    try:
        from . import report as rep
    except ImportError as e:
        print("campaign: no report written (igi.campaign.report: %s)" % e, file=sys.stderr)
        return False
    rep.write_outputs(out_dir, st)
    return True


def _session(camp, out_dir, t0, started, flown, failed, workers, scheduler):
    el = time.monotonic() - t0
    camp["sessions"].append({"started_utc": started, "finished_utc": _now(),
                             "elapsed_s": round(el, 3), "runs_flown": flown,
                             "runs_failed": failed,
                             "runs_per_s": round(flown / el, 3) if el > 0 else None,
                             "workers": None if scheduler else (workers or os.cpu_count()),
                             "scheduler": scheduler})
    total_s = sum(x["elapsed_s"] for x in camp["sessions"])
    total_runs = sum(x["runs_flown"] for x in camp["sessions"])
    camp["timing"] = {"sessions": len(camp["sessions"]), "elapsed_s": round(total_s, 3),
                      "runs_flown": total_runs,
                      "runs_per_s": round(total_runs / total_s, 3) if total_s > 0 else None}
    _write_json(os.path.join(out_dir, "campaign.json"), camp)


def run_campaign(definition, out_dir, workers=None, scheduler=None, exe=None, progress=True,
                 scenario_path=None, report=True, base_dir=None):
    """Run (or resume) a campaign into out_dir and return its stats (the stats.json dict).

    definition: a campaign as the YAML file spells it (a dict; set and grid as mappings) or
    the canonical form of definition.validate / from_sources.  Without scenario_path it is
    validated here, its scenario path relative to base_dir (default: the current
    directory); with scenario_path (from validate) it is taken as canonical.  workers:
    local worker processes (default os.cpu_count()); scheduler: a Dask distributed
    scheduler address instead; exe: igi-campaign-block (default build/host-double/)."""
    if scenario_path is None:
        definition, scenario_path = defn.validate(definition, base_dir or os.getcwd(),
                                                  "definition")
    scen = os.path.abspath(scenario_path)
    check_scheduler(definition, scheduler)
    started, t0 = _now(), time.monotonic()
    camp = prepare(definition, scen, out_dir, exe)
    _ready(camp, exe, scheduler)
    remove_debris(out_dir)
    _, _, pending = block_state(camp, out_dir)
    flown, failed = fly(camp, out_dir, pending, workers, scheduler, exe, progress)
    _session(camp, out_dir, t0, started, flown, failed, workers, scheduler)
    return finish(camp, out_dir, report)


def resume(out_dir, workers=None, scheduler=None, exe=None, progress=True, report=True):
    """Fly what a campaign directory still lacks (a killed run, failed blocks) and reduce."""
    camp = load_campaign(out_dir)
    scen = camp["resolved"]["scenario_path"]
    if not os.path.isfile(scen):
        raise CampaignError("%s: the campaign's scenario file is gone" % scen)
    if defn.definition_hash(_definition_of(camp), scen) != camp["definition_hash"]:
        raise CampaignError("%s changed since the campaign was made (definition hash "
                            "differs); its blocks would not be one campaign" % scen)
    _ready(camp, exe, scheduler)
    started, t0 = _now(), time.monotonic()
    remove_debris(out_dir)
    _, _, pending = block_state(camp, out_dir)   # includes the blocks that failed
    flown, failed = fly(camp, out_dir, pending, workers, scheduler, exe, progress)
    _session(camp, out_dir, t0, started, flown, failed, workers, scheduler)
    return finish(camp, out_dir, report)


def worker_share(out_dir, share, n_shares, exe=None, progress=True):
    """Fly the share-th (0-based) of n_shares of the campaign's pending blocks (block i of
    the plan belongs to share i mod n_shares), e.g. one task of a Slurm array job on a
    shared filesystem.  Returns (runs flown, runs failed)."""
    camp = load_campaign(out_dir)
    _ready(camp, exe, None)
    _, _, pending = block_state(camp, out_dir)
    mine = [s for s in pending if s.index % n_shares == share]
    return fly(camp, out_dir, mine, workers=1, exe=exe, progress=progress)
