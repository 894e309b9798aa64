"""One work unit as a self-contained function: run igi-campaign-block, return its output.

This module uses the standard library only and imports nothing of igi, so that a Dask
worker that does not have the igi package can run it (the runner ships it by value with
cloudpickle).  On a remote worker the scenario's text travels with the task and is written
into a private temporary directory under the scenario's own file name; the block comes back
as bytes (the worker's --out -) and the client writes it.  The worker names its scenario in
its block header ("scenario", and "FILE:LINE: ..." in run errors) and in its messages: the
temporary path is put back to the campaign's own scenario path there (restore_path), so a
block flown on Dask is the block flown locally.
"""

import json
import os
import shutil
import subprocess
import tempfile

_MAGIC = b"IGICAMP 1\n"


def _replace_in(obj, old, new):
    """obj (parsed JSON) with every string's occurrences of old replaced by new."""
    if isinstance(obj, str):
        return obj.replace(old, new)
    if isinstance(obj, list):
        return [_replace_in(x, old, new) for x in obj]
    if isinstance(obj, dict):
        return {k: _replace_in(v, old, new) for k, v in obj.items()}
    return obj


def restore_path(out, tmp_path, orig_path):
    """The block bytes out with tmp_path replaced by orig_path in the header's strings.

    Only line 2 (the header) is rewritten; the arrays' offsets count from the end of that
    line, so the arrays stay valid.  Bytes that are not a block (a crashed worker's partial
    output) are returned as they are: the client's check refuses them."""
    if not out.startswith(_MAGIC) or tmp_path == orig_path:
        return out
    end = out.find(b"\n", len(_MAGIC))
    if end < 0:
        return out
    try:
        header = json.loads(out[len(_MAGIC):end].decode("utf-8"))
    except ValueError:
        return out
    header = _replace_in(header, tmp_path, orig_path)
    line = json.dumps(header, ensure_ascii=False, separators=(",", ":"),
                      allow_nan=False).encode("utf-8")
    return _MAGIC + line + out[end:]


def run_worker(argv, scenario_arg_index=None, scenario_text=None, scenario_name=None,
               timeout=None):
    """Run argv (igi-campaign-block ... --out -) and return (returncode, stdout bytes,
    stderr text).

    With scenario_text, argv[scenario_arg_index] (the --scenario value) is replaced by a
    temporary file holding that text, named scenario_name; in the block header and in
    stderr that temporary path is then replaced by the original argv's (restore_path).  An
    executable that cannot be started gives returncode 127 and the reason as stderr."""
    tmp = None
    argv = list(argv)
    orig = path = None
    try:
        if scenario_text is not None:
            tmp = tempfile.mkdtemp(prefix="igi-campaign-")
            path = os.path.join(tmp, os.path.basename(scenario_name or "scenario.yaml"))
            with open(path, "w", encoding="utf-8") as fh:
                fh.write(scenario_text)
            orig = argv[scenario_arg_index]
            argv[scenario_arg_index] = path
        try:
            p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               timeout=timeout, check=False)
        except OSError as e:
            return 127, b"", "cannot run %s: %s" % (argv[0], e.strerror or e)
        except subprocess.TimeoutExpired:
            return 124, b"", "%s: no answer within %s s" % (argv[0], timeout)
        out, err = p.stdout, p.stderr.decode("utf-8", "replace")
        if orig is not None:
            out = restore_path(out, path, orig)
            err = err.replace(path, orig)
        return p.returncode, out, err
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)
