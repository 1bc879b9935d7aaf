# Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
"""Whole collections: ``prominent batch`` on this machine, or its per-mesh jobs on a Dask cluster.

On one machine this runs ``prominent batch`` (``--jobs N`` meshes at a time). With a Dask scheduler, the
batch's plan (``prominent batch ... --plan``: one ``prominent batch --job`` command line per mesh that is
not up to date) is mapped over the cluster's workers, each job writing its output, its log and its
record into the output tree, and ``prominent batch ... --collate`` then writes the summary from the
records: the outputs and the summary are those of the serial run (but for the timings). The workers need
the ``prominent`` executable at the same path and the inputs and the output directory on a shared file
system (as a lab's cluster has them: Dask's SSH, SLURM or Kubernetes deployments).

Command line::

    python3 -m prominent.batch INPUT... -o DIRECTORY [--command "field --base-scale 6l"]
                               [--scheduler ADDRESS | --local-workers N] [--jobs N] [--threads T]
                               [--format EXT] [--force] [--quiet]

Exit status as ``prominent batch``: 0 when every mesh succeeded, 1 when a mesh failed (its row in the
summary says why), 2 for bad arguments.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
from typing import Any, Optional, Sequence

__all__ = ["cli_path", "run_batch", "run_job", "main"]


def cli_path() -> str:
    """Returns the path of the ``prominent`` executable: $PROMINENT_CLI, the one installed or built beside
    this package (PREFIX/bin, or build/bin of a build tree), or the one on $PATH."""
    if os.environ.get("PROMINENT_CLI"):
        return os.environ["PROMINENT_CLI"]
    here = os.path.dirname(os.path.abspath(__file__))
    # build tree: build/python/prominent -> build/bin; install: PREFIX/lib/python3/dist-packages/prominent
    for relative in ("../../bin/prominent", "../../../../bin/prominent"):
        candidate = os.path.normpath(os.path.join(here, relative))
        if os.access(candidate, os.X_OK):
            return candidate
    found = shutil.which("prominent")
    if found:
        return found
    raise FileNotFoundError("prominent: the executable was found neither beside the package nor on PATH; "
                            "set PROMINENT_CLI")


def _batch_arguments(inputs: Sequence[str], output: str, command: str, threads: int, format: Optional[str],
                     force: bool) -> list:
    arguments = [cli_path(), "batch", *inputs, "-o", output, "--command", command, "--threads", str(threads)]
    if format:
        arguments += ["--format", format]
    if force:
        arguments.append("--force")
    return arguments


def run_job(arguments: Sequence[str]) -> int:
    """Runs one per-mesh job (a ``prominent batch --job`` command line of the plan) and returns its exit
    status; the job writes the mesh's output, log and record itself, also when the mesh fails. This is the
    function mapped over the Dask workers."""
    return subprocess.run(list(arguments), stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL).returncode


def _read_summary(output: str) -> dict:
    with open(os.path.join(output, "summary.json"), encoding="utf-8") as file:
        return json.load(file)


def run_batch(inputs: Sequence[str], output: str, command: str = "field", *, scheduler: Any = None,
              jobs: int = 1, threads: int = 0, format: Optional[str] = None, force: bool = False,
              quiet: bool = False) -> dict:
    """Runs ``command`` (a ``prominent`` subcommand and its options, e.g. ``"color --method mean"``) on every
    mesh of ``inputs`` (folders, glob patterns, manifests with one mesh per line, meshes) into the
    directory ``output``, and returns the summary (the content of ``output/summary.json``).

    ``scheduler``: None runs ``prominent batch --jobs jobs`` here; otherwise the address of a Dask scheduler
    (``"tcp://host:8786"``), a ``distributed.Client`` or a cluster object (``LocalCluster``,
    ``SSHCluster``, dask-jobqueue's ``SLURMCluster``, ...): the per-mesh jobs are mapped over its workers.
    ``threads``: per mesh (0: the cores shared between the jobs; on Dask 0 means 1). Meshes whose content,
    command and version are those of their record are skipped unless ``force``. A failed mesh is a row
    whose ``outcome`` is ``"error"`` with the command line's message; it does not raise."""
    inputs = [os.fspath(path) for path in inputs]
    output = os.fspath(output)
    if scheduler is None:
        arguments = _batch_arguments(inputs, output, command, threads, format, force) + ["--jobs", str(jobs)]
        if quiet:
            arguments.append("--quiet")
        status = subprocess.run(arguments, stdin=subprocess.DEVNULL).returncode
        if status not in (0, 1):
            raise ValueError(f"prominent batch failed with exit status {status} (see its message above)")
        return _read_summary(output)

    from distributed import Client, as_completed  # Debian: python3-distributed

    base = _batch_arguments(inputs, output, command, threads or 1, format, force)
    planned = subprocess.run(base + ["--plan"], stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, text=True)
    if planned.returncode != 0:
        raise ValueError(f"prominent batch --plan failed with exit status {planned.returncode}")
    plan = json.loads(planned.stdout)
    todo = [job for job in plan["jobs"] if not job["up_to_date"]]
    say = (lambda line: None) if quiet else (lambda line: print(line, file=sys.stderr, flush=True))
    say(f"batch (dask): {len(plan['jobs'])} meshes, {len(plan['jobs']) - len(todo)} up to date, "
        f"{len(todo)} to run")
    if isinstance(scheduler, Client):
        client, is_own = scheduler, False
    else:
        client, is_own = Client(scheduler), True
    try:
        futures = client.map(run_job, [job["arguments"] for job in todo], pure=False)
        job_of = {future.key: job for future, job in zip(futures, todo)}
        for done, future in enumerate(as_completed(futures), 1):
            job = job_of[future.key]
            status = future.result()
            try:
                with open(job["record"], encoding="utf-8") as file:
                    record = json.load(file)
                state = "ok" if record.get("outcome") == "ok" else "error: " + record.get("message", "")
            except (OSError, ValueError):
                state = f"no record (job exit status {status})"
            say(f"[{done}/{len(todo)}] {job['relative']}: {state}")
    finally:
        if is_own:
            client.close()
    collated = subprocess.run(base + ["--collate"] + (["--quiet"] if quiet else []), stdin=subprocess.DEVNULL)
    if collated.returncode not in (0, 1):
        raise ValueError(f"prominent batch --collate failed with exit status {collated.returncode}")
    return _read_summary(output)


def main(argv: Optional[Sequence[str]] = None) -> int:
    """``python3 -m prominent.batch``: see the module's documentation."""
    parser = argparse.ArgumentParser(prog="python3 -m prominent.batch",
                                     description="prominent batch, on this machine or a Dask cluster")
    parser.add_argument("inputs", nargs="+", help="folders, glob patterns, manifests or meshes")
    parser.add_argument("-o", "--output", required=True, help="output directory")
    parser.add_argument("--command", default="field", help='the command and its options, e.g. "field --rings 3"')
    parser.add_argument("--scheduler", help="address of a Dask scheduler, e.g. tcp://host:8786")
    parser.add_argument("--local-workers", type=int, default=0,
                        help="start a Dask LocalCluster of this many worker processes instead")
    parser.add_argument("--jobs", "-j", type=int, default=1, help="without Dask: meshes at the same time")
    parser.add_argument("--threads", type=int, default=0, help="threads per mesh")
    parser.add_argument("--format", help="output extension instead of the command's")
    parser.add_argument("--force", action="store_true", help="run every mesh, even those up to date")
    parser.add_argument("--quiet", "-q", action="store_true", help="no progress on stderr")
    options = parser.parse_args(argv)
    scheduler: Any = options.scheduler
    cluster = None
    if options.local_workers > 0:
        from distributed import LocalCluster

        cluster = LocalCluster(n_workers=options.local_workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        scheduler = cluster
    try:
        summary = run_batch(options.inputs, options.output, options.command, scheduler=scheduler,
                            jobs=options.jobs, threads=options.threads, format=options.format,
                            force=options.force, quiet=options.quiet)
    except (ValueError, OSError) as error:
        print(f"prominent.batch: error: {error}", file=sys.stderr)
        return 2
    finally:
        if cluster is not None:
            cluster.close()
    return 0 if summary["failed"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
