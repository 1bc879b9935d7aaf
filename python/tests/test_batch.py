# Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
# `prominent batch` and its Dask entry point: a folder with corrupt files gives an output per good mesh and an
# error row per bad one with the CLI's message; a re-run does nothing; a changed mesh alone runs again; the
# Dask run writes the same outputs and summary as the serial one.
import csv
import json
import os
import shutil
import subprocess
import sys

import pytest

import prominent
from conftest import CLI, DATA, relief, run_cli

GOOD = 4


def make_collection(folder):
    """writes GOOD small reliefs (PLY, OFF, in a subfolder too) and 2 corrupt meshes into `folder`."""
    os.makedirs(folder / "shelf", exist_ok=True)
    for k in range(GOOD):
        vertices, triangles = relief(n=14, seed=k)
        name = ("shelf/" if k % 2 else "") + f"sherd{k}" + (".off" if k == 3 else ".ply")
        prominent.write_mesh(str(folder / name), vertices, triangles)
    with open(os.path.join(DATA, "octahedron_binary_le.ply"), "rb") as file:
        (folder / "broken.ply").write_bytes(file.read()[:-20])
    (folder / "shelf" / "garbage.obj").write_text("v 0 0 0\nv 1 0 0\nf 1 2 7\n")
    (folder / "notes.txt").write_text("not a mesh, not read from a folder\n")


def summary_rows(directory):
    with open(directory / "summary.csv", newline="", encoding="utf-8") as file:
        return list(csv.DictReader(file))


def without_timings(summary):
    return [{key: value for key, value in row.items() if key != "timings"} for row in summary["rows"]]


def test_batch_records_failures_and_reruns_nothing(tmp_path):
    scans, out = tmp_path / "scans", tmp_path / "out"
    make_collection(scans)
    first = run_cli("batch", scans, "-o", out, "--command", "field --rings 2", "--jobs", "2", check=False)
    assert first.returncode == 1, first.stderr  # documented: 1 when a mesh failed
    rows = summary_rows(out)
    assert len(rows) == GOOD + 2
    errors = {row["mesh"]: row["message"] for row in rows if row["outcome"] == "error"}
    assert sorted(os.path.basename(mesh) for mesh in errors) == ["broken.ply", "garbage.obj"]
    for mesh, message in errors.items():  # the message prominent field gives for that file
        cli = run_cli("field", mesh, "-o", tmp_path / "x.ply", check=False)
        assert cli.stderr.strip().splitlines()[-1] == "prominent: error: " + message
    ok = [row for row in rows if row["outcome"] == "ok"]
    for row in ok:
        assert os.path.exists(out / row["output"]) and row["output"].endswith(".field.ply")
        assert int(row["vertices"]) == 14 * 14 and row["repaired"] == "false"
        assert float(row["noise"]) >= 0 and float(row["seconds"]) > 0
    assert sorted(row["output"] for row in ok) == sorted(
        ["sherd0.field.ply", "sherd2.field.ply", "shelf/sherd1.field.ply", "shelf/sherd3.field.ply"])
    # the batch's output is the command's output
    run_cli("field", scans / "sherd0.ply", "-o", tmp_path / "single.ply", "--quiet")
    assert (tmp_path / "single.ply").read_bytes() == (out / "sherd0.field.ply").read_bytes()

    summary = json.loads((out / "summary.json").read_text())
    assert (summary["meshes"], summary["ok"], summary["failed"]) == (GOOD + 2, GOOD, 2)
    stamps = {path: os.stat(path).st_mtime_ns for path in out.rglob("*.field.ply")}
    again = run_cli("batch", scans, "-o", out, "--command", "field --rings 2", check=False)
    assert again.returncode == 1
    assert "nothing to do: all 6 meshes are up to date" in again.stderr
    assert {path: os.stat(path).st_mtime_ns for path in out.rglob("*.field.ply")} == stamps
    assert without_timings(json.loads((out / "summary.json").read_text())) == without_timings(summary)

    # a changed mesh runs again, alone; another command line runs everything again
    vertices, triangles = relief(n=15, seed=9)
    prominent.write_mesh(str(scans / "sherd2.ply"), vertices, triangles)
    changed = run_cli("batch", scans, "-o", out, "--command", "field --rings 2", check=False)
    assert "6 meshes, 5 up to date, 1 to run" in changed.stderr
    assert [int(r["vertices"]) for r in summary_rows(out) if r["mesh"].endswith("sherd2.ply")] == [225]


def test_batch_takes_globs_manifests_and_checks_its_command(tmp_path):
    scans, out = tmp_path / "scans", tmp_path / "out"
    make_collection(scans)
    (tmp_path / "list.txt").write_text("# two meshes\nscans/sherd0.ply\nscans/missing.ply\n")
    run = run_cli("batch", tmp_path / "list.txt", str(scans / "shelf" / "*.ply"), "-o", out, "--command",
                  "color --method mean", check=False)
    rows = summary_rows(out)
    assert [(os.path.basename(r["mesh"]), r["outcome"]) for r in rows] == [
        ("sherd0.ply", "ok"), ("missing.ply", "error"), ("sherd1.ply", "ok")]
    assert run.returncode == 1 and "missing.ply" in rows[1]["message"]
    assert os.path.exists(out / "scans" / "sherd0.color.ply")
    bad = run_cli("batch", scans, "-o", out, "--command", "field --rings 0", check=False)
    assert bad.returncode == 2 and "--rings" in bad.stderr
    bad = run_cli("batch", scans, "-o", out, "--command", "field -o x.ply", check=False)
    assert bad.returncode == 2 and "give no -o" in bad.stderr
    inside = run_cli("batch", scans, "-o", scans / "out", check=False)  # outputs are never read as inputs
    assert inside.returncode == 1 and len(summary_rows(scans / "out")) == GOOD + 2


def test_dask_local_cluster_gives_the_serial_outputs_and_summary(tmp_path, capsys):
    distributed = pytest.importorskip("distributed")
    from prominent.batch import main, run_batch

    scans = tmp_path / "scans"
    make_collection(scans)
    command = "enhance --flow-iterations 2"
    serial = run_batch([str(scans)], str(tmp_path / "serial"), command, quiet=True)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        dask = run_batch([str(scans)], str(tmp_path / "dask"), command, scheduler=cluster, quiet=True)
        # the command line entry, given the scheduler's address: everything is up to date now
        capsys.readouterr()
        status = main([str(scans), "-o", str(tmp_path / "dask"), "--command", command, "--scheduler",
                       cluster.scheduler_address])
        assert status == 1 and "6 up to date, 0 to run" in capsys.readouterr().err
    assert (dask["meshes"], dask["ok"], dask["failed"]) == (GOOD + 2, GOOD, 2)
    assert without_timings(dask) == without_timings(serial)
    for row in serial["rows"]:
        if row["outcome"] == "ok":
            serial_bytes = (tmp_path / "serial" / row["output"]).read_bytes()
            assert (tmp_path / "dask" / row["output"]).read_bytes() == serial_bytes


def test_installed_module_imports_from_a_clean_prefix(tmp_path):
    binary, cmake = os.environ.get("PROMINENT_BINARY_DIR"), os.environ.get("PROMINENT_CMAKE", "cmake")
    if not binary:
        pytest.skip("PROMINENT_BINARY_DIR not set (run through ctest)")
    prefix = tmp_path / "prefix"
    subprocess.run([cmake, "--install", binary, "--prefix", str(prefix)], check=True, capture_output=True)
    environment = {"PATH": "/usr/bin:/bin", "PYTHONPATH": str(prefix / "lib/python3/dist-packages")}
    probe = ("import prominent, prominent.batch; v, t = prominent.read_mesh(%r); "
             "print(prominent.__file__, len(prominent.field(v, t)['beta']), prominent.batch.cli_path())"
             % os.path.join(DATA, "octahedron.off"))
    run = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, cwd=tmp_path, env=environment)
    assert run.returncode == 0, run.stderr
    module, count, cli = run.stdout.split()
    assert module.startswith(str(prefix)) and count == "6" and cli == str(prefix / "bin" / "prominent")
