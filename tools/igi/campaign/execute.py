"""Running a campaign's blocks: local worker processes or a Dask distributed cluster.

Each block is one igi-campaign-block process (`--out -`): its block comes back as bytes,
is checked against the plan (blockfile.parse_block, then the header's linearization, seeds,
sets and designs) and only then written, atomically (a temporary file in DIR/blocks, fsync,
rename), as DIR/blocks/<name>.blk.  A process that fails (crash, exit status 1, a block that
does not parse) leaves DIR/blocks/<name>.failed (JSON: exit status, stderr) instead: its
runs count as failed and the campaign goes on; a later resume tries it again.

Locally, `workers` threads each wait on one worker process (the processes do the work);
with a scheduler address the blocks are Dask tasks (task.run_worker, shipped by value, with
the scenario file's text), run wherever the cluster puts them; the client writes the blocks.
Either way at most 2 x workers blocks are in flight or waiting to be written, and a block
of another worker build than the campaign's (software_version, precision) is refused.
Completion order does not matter: the reduction reads the blocks in plan order.
"""

import concurrent.futures
import json
import os
import sys
import time

from . import blockfile, task

FAILED_SUFFIX = ".failed"


def worker_argv(exe, scenario_path, spec, designs, run_dir=None):
    """The igi-campaign-block command line of one block (scenario at index 2)."""
    argv = [exe, "--scenario", scenario_path]
    for s in spec.sets:
        argv += ["--set", s]
    argv += ["--linearization", spec.linearization, "--designs", ",".join(designs),
             "--seeds", "%d:%d" % (spec.seed_first, spec.seed_count), "--out", "-", "--quiet"]
    if run_dir is not None:
        argv += ["--run-dir", run_dir]
    return argv


def _fsync_dir(d):
    try:
        fd = os.open(d, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def write_atomic(path, data):
    """Write bytes data to path: a temporary file next to it, fsync, rename."""
    d = os.path.dirname(path) or "."
    tmp = os.path.join(d, ".%s.tmp.%d" % (os.path.basename(path), os.getpid()))
    with open(tmp, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)
    _fsync_dir(d)


def header_matches(h, spec, designs, build=None):
    """Whether a block header is the plan's block spec (None) or what differs (text).

    build: (software_version, precision) of the campaign's worker; a block of another
    worker build does not belong to the campaign."""
    if build is not None and (h["software_version"], h["precision"]) != tuple(build):
        return ("worker build %s %s, expected %s %s"
                % (h["software_version"], h["precision"], build[0], build[1]))
    if h["linearization"] != spec.linearization:
        return "linearization %s, expected %s" % (h["linearization"], spec.linearization)
    if h["seed_first"] != spec.seed_first or h["seed_count"] != spec.seed_count:
        return "seeds %d:%d, expected %d:%d" % (h["seed_first"], h["seed_count"],
                                                spec.seed_first, spec.seed_count)
    if list(h["sets"]) != list(spec.sets):
        return "sets %s, expected %s" % (h["sets"], spec.sets)
    if list(h["designs"]) != list(designs):
        return "designs %s, expected %s" % (h["designs"], designs)
    return None


def valid_block(path, spec, designs, build=None):
    """Whether path holds the finished block of spec (of the worker build, when given):
    the resume check."""
    try:
        blk = blockfile.read_block(path)
    except blockfile.BlockError:
        return False
    return header_matches(blk.header, spec, designs, build) is None


def failure_message(rc, stderr):
    """One line for the runs of a block whose process failed."""
    lines = [ln.strip() for ln in (stderr or "").splitlines() if ln.strip()]
    last = lines[-1] if lines else "no message"
    if rc < 0:
        return "igi-campaign-block killed by signal %d: %s" % (-rc, last)
    return "igi-campaign-block exit %d: %s" % (rc, last)


def accept(blocks_dir, spec, designs, rc, out, err, build=None):
    """Write the result of one block's process; return (ok, n_failed_runs, message).
    A block of another worker build than build (software_version, precision) is refused
    like a block of another spec."""
    final = os.path.join(blocks_dir, spec.name)
    failed = final + FAILED_SUFFIX
    msg = None
    if rc == 0:
        try:
            blk = blockfile.parse_block(out, spec.name)
            why = header_matches(blk.header, spec, designs, build)
            if why is None:
                write_atomic(final, out)
                if os.path.exists(failed):
                    os.remove(failed)
                return True, spec.seed_count - blk.header["n_ok"], None
            msg = "igi-campaign-block wrote another block than asked: %s" % why
        except blockfile.BlockError as e:
            msg = "igi-campaign-block wrote an invalid block: %s" % e
    if msg is None:
        msg = failure_message(rc, err)
    record = {"block": spec.name, "returncode": rc, "message": msg,
              "stderr": (err or "")[-4000:]}
    write_atomic(failed, (json.dumps(record, indent=1, sort_keys=True) + "\n").encode("utf-8"))
    return False, spec.seed_count, msg


def run_local(jobs, workers, on_done):
    """Run jobs [(spec, argv)] with up to workers concurrent processes; on_done(spec, rc,
    stdout, stderr) in this thread as each finishes.  At most 2 x workers blocks are in
    flight or waiting to be written, so memory does not grow with the campaign."""
    workers = max(1, int(workers))
    if workers == 1:
        for spec, argv in jobs:
            rc, out, err = task.run_worker(argv)
            on_done(spec, rc, out, err)
        return
    todo = list(jobs)
    todo.reverse()
    with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:
        running = {}
        while todo or running:
            while todo and len(running) < 2 * workers:
                spec, argv = todo.pop()
                running[pool.submit(task.run_worker, argv)] = spec
            done, _ = concurrent.futures.wait(running,
                                              return_when=concurrent.futures.FIRST_COMPLETED)
            for f in done:
                spec = running.pop(f)
                rc, out, err = f.result()
                on_done(spec, rc, out, err)


def run_dask(jobs, address, scenario_path, on_done):
    """Run jobs [(spec, argv)] as tasks on the Dask distributed scheduler at address; each
    task carries the scenario file's text (the workers need not see this filesystem, only
    the igi-campaign-block executable at argv[0], the same path on every worker).  As
    locally, at most 2 x (the cluster's worker threads) blocks are in flight or waiting to
    be written."""
    try:
        import cloudpickle
        import distributed
    except ImportError as e:
        raise RuntimeError("--scheduler needs the Python package 'distributed' "
                           "(tools/requirements.txt): %s" % e) from e
    cloudpickle.register_pickle_by_value(task)
    with open(scenario_path, encoding="utf-8") as fh:
        text = fh.read()
    name = os.path.basename(scenario_path)
    client = distributed.Client(address, timeout="30s")
    try:
        limit = 2 * max(1, sum(client.nthreads().values()))
        todo = list(jobs)
        todo.reverse()
        futs = {}
        pending = distributed.as_completed()

        def submit_next():
            spec, argv = todo.pop()
            f = client.submit(task.run_worker, argv, 2, text, name, pure=False,
                              key="igi-block-%s-%d" % (spec.name, time.time_ns()))
            futs[f] = spec
            pending.add(f)

        while todo and len(futs) < limit:
            submit_next()
        for f in pending:
            spec = futs.pop(f)
            try:
                rc, out, err = f.result()
            except Exception as e:  # a task that raised: the block failed
                rc, out, err = 1, b"", "Dask task failed: %s: %s" % (type(e).__name__, e)
            f.release()   # the cluster may forget the block's bytes now
            on_done(spec, rc, out, err)
            del out
            while todo and len(futs) < limit:
                submit_next()
    finally:
        client.close()


class Progress:
    """Runs done / total, failed, elapsed, ETA on stderr: one updated line on a terminal,
    plain lines (every 10 % and at the end) otherwise."""

    def __init__(self, total, done=0, failed=0, enabled=True, stream=None):
        self.total = total
        self.start_done = done
        self.done = done
        self.failed = failed
        self.enabled = enabled
        self.stream = stream or sys.stderr
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.t0 = time.monotonic()
        self.last_step = -1

    def _line(self):
        el = time.monotonic() - self.t0
        flown = self.done - self.start_done
        left = self.total - self.done
        eta = "%.0f s" % (el / flown * left) if flown > 0 else "?"
        width = 30
        fill = int(width * self.done / self.total) if self.total else width
        return ("[%s%s] %d/%d runs, %d failed, %.0f s elapsed, ETA %s"
                % ("#" * fill, "-" * (width - fill), self.done, self.total, self.failed,
                   el, eta))

    def update(self, runs, failed):
        self.done += runs
        self.failed += failed
        if not self.enabled:
            return
        if self.tty:
            self.stream.write("\r" + self._line())
            if self.done >= self.total:
                self.stream.write("\n")
        else:
            step = int(10 * self.done / self.total) if self.total else 10
            if step != self.last_step or self.done >= self.total:
                self.last_step = step
                self.stream.write("campaign: " + self._line() + "\n")
        self.stream.flush()
