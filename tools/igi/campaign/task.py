"""One work unit as a self-contained function: run igi-campaign-block, return its output.

This module uses the standard library only and imports nothing of igi, so that a Dask
worker that does not have the igi package can run it (the runner ships it by value with
cloudpickle).  On a remote worker the scenario's text travels with the task and is written
into a private temporary directory under the scenario's own file name; the block comes back
as bytes (the worker's --out -) and the client writes it.
"""

import os
import shutil
import subprocess
import tempfile


def run_worker(argv, scenario_arg_index=None, scenario_text=None, scenario_name=None,
               timeout=None):
    """Run argv (igi-campaign-block ... --out -) and return (returncode, stdout bytes,
    stderr text).

    With scenario_text, argv[scenario_arg_index] (the --scenario value) is replaced by a
    temporary file holding that text, named scenario_name.  An executable that cannot be
    started gives returncode 127 and the reason as stderr."""
    tmp = None
    argv = list(argv)
    try:
        if scenario_text is not None:
            tmp = tempfile.mkdtemp(prefix="igi-campaign-")
            path = os.path.join(tmp, os.path.basename(scenario_name or "scenario.yaml"))
            with open(path, "w", encoding="utf-8") as fh:
                fh.write(scenario_text)
            argv[scenario_arg_index] = path
        try:
            p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               timeout=timeout, check=False)
        except OSError as e:
            return 127, b"", "cannot run %s: %s" % (argv[0], e.strerror or e)
        except subprocess.TimeoutExpired:
            return 124, b"", "%s: no answer within %s s" % (argv[0], timeout)
        return p.returncode, p.stdout, p.stderr.decode("utf-8", "replace")
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)
