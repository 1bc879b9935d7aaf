# Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
# `import prominent` against the CLI: the same numbers for the same mesh, the same messages for bad input,
# arrays as trimesh and Open3D give them, the GIL released, and geometric properties of the results.
import os
import threading

import numpy as np
import pytest

import prominent
from conftest import DATA, relief, run_cli


def largest_difference(python, cli):
    """returns the largest |python - cli| over the columns of cli (python rounded to float32, as the PLY)."""
    return max(float(np.max(np.abs(np.asarray(python[name], np.float32) - cli[name]))) for name in cli)


def test_field_equals_cli_bit_for_bit(relief_file, tmp_path):
    path, _, _ = relief_file
    run_cli("field", path, "-o", tmp_path / "field.ply", "--quiet")
    _, _, cli = prominent.read_mesh(str(tmp_path / "field.ply"), properties=True)
    vertices, triangles = prominent.read_mesh(path)
    python = prominent.field(vertices, triangles)
    assert list(python) == list(cli)  # the PLY's properties, in its order
    assert largest_difference(python, cli) == 0.0
    # and with options given both ways
    run_cli("field", path, "-o", tmp_path / "f2.ply", "--quiet", "--base-scale", "6l", "--fit-radius", "0.2",
            "--solver", "direct", "--rings", "3")
    _, _, cli = prominent.read_mesh(str(tmp_path / "f2.ply"), properties=True)
    python = prominent.field(vertices, triangles, base_scale="6l", fit_radius=0.2, solver="direct", rings=3)
    assert largest_difference(python, cli) == 0.0


def test_field_scale_options_equal_the_cli_on_a_noisy_scan(tmp_path):
    # on a noisy scan the noise chooses the jets' radius; rings and scale_agreement act as in the CLI
    noisy, triangles = relief(noise=0.2, seed=3)
    path = str(tmp_path / "noisy.ply")
    prominent.write_mesh(path, noisy, triangles)
    for python_options, cli_options in (({"rings": 2}, ["--rings", "2"]),
                                        ({"scale_agreement": 0}, ["--scale-agreement", "0"]),
                                        ({"scale_agreement": 5}, ["--scale-agreement", "5"])):
        run_cli("field", path, "-o", tmp_path / "f.ply", "--quiet", *cli_options)
        _, _, cli = prominent.read_mesh(str(tmp_path / "f.ply"), properties=True)
        python = prominent.field(noisy, triangles, **python_options)
        assert largest_difference(python, cli) == 0.0, python_options
    # the options matter here: 2 rings, and a test that always falls back, both differ from the defaults
    defaults = prominent.field(noisy, triangles)
    for options in ({"rings": 2}, {"scale_agreement": 5}):
        assert largest_difference(prominent.field(noisy, triangles, **options), defaults) > 0, options
    with pytest.raises(ValueError, match="scale_agreement"):
        prominent.field(noisy, triangles, scale_agreement=-1)


def test_enhance_equals_cli_bit_for_bit(relief_file, tmp_path):
    path, _, _ = relief_file
    noisy, triangles = relief(noise=0.2, seed=3)
    noisy_path = str(tmp_path / "noisy.ply")
    prominent.write_mesh(noisy_path, noisy, triangles)
    run_cli("enhance", noisy_path, "-o", tmp_path / "enhanced.ply", "--quiet", "--steps", "bilateral,flow", "--flow-iterations", "3")
    cli_vertices, cli_triangles = prominent.read_mesh(str(tmp_path / "enhanced.ply"))
    vertices, triangles = prominent.read_mesh(noisy_path)
    python = prominent.enhance(vertices, triangles, steps="bilateral,flow", flow_iterations=3)
    np.testing.assert_array_equal(cli_triangles, triangles)
    assert float(np.max(np.abs(python - cli_vertices))) == 0.0
    assert float(np.max(np.abs(python - vertices))) > 0  # it did move the vertices
    # and at the defaults (the normal filter, no flow)
    run_cli("enhance", noisy_path, "-o", tmp_path / "defaults.ply", "--quiet")
    cli_defaults, _ = prominent.read_mesh(str(tmp_path / "defaults.ply"))
    defaults = prominent.enhance(vertices, triangles)
    assert float(np.max(np.abs(defaults - cli_defaults))) == 0.0
    assert float(np.max(np.abs(defaults - python))) > 0  # the flow changed something
    # the range sigma: automatic by default, a fixed one as the CLI's --normal-range
    assert float(np.max(np.abs(prominent.enhance(vertices, triangles, normal_range="auto") - defaults))) == 0.0
    run_cli("enhance", noisy_path, "-o", tmp_path / "fixed.ply", "--quiet", "--normal-range", "0.35")
    cli_fixed, _ = prominent.read_mesh(str(tmp_path / "fixed.ply"))
    fixed = prominent.enhance(vertices, triangles, normal_range=0.35)
    assert float(np.max(np.abs(fixed - cli_fixed))) == 0.0 and float(np.max(np.abs(fixed - defaults))) > 0
    with pytest.raises(ValueError, match="normal_range"):
        prominent.enhance(vertices, triangles, normal_range="wide")
    # its factor: from the feature scale by default, a fixed one as the CLI's --normal-range-factor
    assert float(np.max(np.abs(prominent.enhance(vertices, triangles, normal_range_factor="auto") - defaults))) == 0.0
    run_cli("enhance", noisy_path, "-o", tmp_path / "factor.ply", "--quiet", "--normal-range-factor", "3")
    cli_factor, _ = prominent.read_mesh(str(tmp_path / "factor.ply"))
    factor = prominent.enhance(vertices, triangles, normal_range_factor=3)
    assert float(np.max(np.abs(factor - cli_factor))) == 0.0
    with pytest.raises(ValueError, match="normal_range_factor"):
        prominent.enhance(vertices, triangles, normal_range_factor="wide")


def test_color_equals_cli_bit_for_bit(relief_file, tmp_path):
    path, _, _ = relief_file
    run_cli("color", path, "-o", tmp_path / "color.ply", "--quiet", "--colormap", "uniform", "--smooth-along", "2l")
    _, _, cli = prominent.read_mesh(str(tmp_path / "color.ply"), properties=True)
    vertices, triangles = prominent.read_mesh(path)
    python = prominent.color(vertices, triangles, colormap="uniform", smooth_along="2l")
    np.testing.assert_array_equal(python["colors"], cli.pop("colors"))
    assert largest_difference(python, cli) == 0.0
    # Eq. 9 on the grey map: the lowest curvature is the darkest, the highest the brightest, the 95th
    # percentile of |k| at 5 % and 95 % of the map
    grey = prominent.color(vertices, triangles)
    k, red = grey["prominent_curvature"], grey["red"].astype(int)
    assert red[np.argmin(k)] == red.min() <= 13 and red[np.argmax(k)] == red.max() >= 242


def test_curvature_equals_cli(relief_file, tmp_path):
    path, vertices, triangles = relief_file
    run_cli("curvature", path, "-o", tmp_path / "k.ply", "--quiet", "--degree", "4")
    _, _, cli = prominent.read_mesh(str(tmp_path / "k.ply"), properties=True)
    python = prominent.curvature(*prominent.read_mesh(path), degree=4)
    assert largest_difference(python, cli) == 0.0


def test_field_of_a_step_is_across_it():
    vertices, triangles = relief(n=50)
    result = prominent.field(vertices, triangles)
    s = np.column_stack([result["prominent_x"], result["prominent_y"], result["prominent_z"]])
    n = np.column_stack([result["nx"], result["ny"], result["nz"]])
    np.testing.assert_allclose(np.linalg.norm(s, axis=1), 1, atol=1e-9)  # unit
    assert np.max(np.abs(np.sum(s * n, axis=1))) < 1e-6  # tangent
    on_step = (np.abs(vertices[:, 0]) < 0.03) & (np.abs(vertices[:, 1]) < 0.8)
    # across the step edge x = 0: in the plane xz, perpendicular to the edge's direction y
    assert np.median(np.abs(s[on_step, 1])) < 0.05


def test_arrays_as_trimesh_and_open3d_hold_them(relief_file):
    _, vertices, triangles = relief_file
    reference = prominent.field(vertices, triangles)
    # Open3D: float64 and int32 arrays; trimesh: int64 faces; both may be non-contiguous views
    as_open3d = prominent.field(np.asarray(vertices, np.float64), triangles.astype(np.int32))
    stacked = np.hstack([vertices, vertices])[:, :3]  # a non-contiguous view
    as_views = prominent.field(stacked, np.asfortranarray(triangles))
    for name in reference:
        np.testing.assert_array_equal(as_open3d[name], reference[name])
        np.testing.assert_array_equal(as_views[name], reference[name])


def test_bad_arrays_raise_value_error_with_the_cli_message(tmp_path):
    vertices, triangles = relief(n=6)
    bad = vertices.copy()
    bad[1, 1] = np.nan
    with pytest.raises(ValueError, match="mesh: vertex 1 has a non-finite y coordinate"):
        prominent.field(bad, triangles)
    with pytest.raises(ValueError, match=f"mesh: face 0 refers to vertex 99 but there are only {len(vertices)}"):
        prominent.field(vertices, np.vstack([[0, 1, 99], triangles]))
    with pytest.raises(ValueError, match="triangles must be an \\(n, 3\\) array"):
        prominent.field(vertices, triangles[:, :2])
    with pytest.raises(ValueError, match="no faces"):
        prominent.field(vertices, np.zeros((0, 3), int))
    with pytest.raises(ValueError, match="base_scale: invalid length 'big'"):
        prominent.field(vertices, triangles, base_scale="big")
    with pytest.raises(ValueError, match="rings: 0 not in"):
        prominent.field(vertices, triangles, rings=0)
    with pytest.raises(ValueError, match="solver: 'fast' not in"):
        prominent.field(vertices, triangles, solver="fast")
    with pytest.raises(TypeError, match="unexpected keyword argument 'base_scal'"):
        prominent.field(vertices, triangles, base_scal="2l")
    flat = vertices.copy()
    flat[:, 1] = flat[:, 2] = flat[:, 0]  # every face collinear
    with pytest.raises(ValueError, match="every face is degenerate"):
        prominent.field(flat, triangles)
    # a duplicated point would be merged by the repair: refused, per-vertex results would not match
    doubled = np.vstack([vertices, vertices[:1]])
    with pytest.raises(ValueError, match="the repair changed the vertices"):
        prominent.field(doubled, np.vstack([triangles, [[len(vertices), 1, 7]]]))


def test_bad_files_raise_os_error_with_the_cli_message(tmp_path):
    truncated = tmp_path / "truncated.ply"
    with open(os.path.join(DATA, "octahedron_binary_le.ply"), "rb") as file:
        truncated.write_bytes(file.read()[:-20])
    for path in [truncated, tmp_path / "missing.off", tmp_path / "mesh.xyz"]:
        if path.suffix == ".xyz":
            path.write_text("1 2 3\n")
        cli = run_cli("info", path, check=False)
        assert cli.returncode == 1
        message = cli.stderr.strip().removeprefix("prominent: error: ")
        with pytest.raises(OSError) as error:
            prominent.read_mesh(str(path))
        assert str(error.value) == message
        with pytest.raises(OSError):
            prominent.info(str(path))


def test_read_write_round_trip_keeps_the_mesh_and_is_atomic(tmp_path):
    vertices, triangles = prominent.read_mesh(os.path.join(DATA, "octahedron.off"))
    assert vertices.shape == (6, 3) and triangles.shape == (8, 3)
    values = np.arange(6, dtype=np.float32)
    colors = np.arange(18, dtype=np.uint8).reshape(6, 3)
    out = str(tmp_path / "out.ply")
    prominent.write_mesh(out, vertices, triangles, {"height": values, "colors": colors})
    v2, t2, properties = prominent.read_mesh(out, properties=True)
    np.testing.assert_array_equal(v2, vertices)
    np.testing.assert_array_equal(t2, triangles)
    np.testing.assert_array_equal(properties["height"], values)
    np.testing.assert_array_equal(properties["colors"], colors)
    assert sorted(os.listdir(tmp_path)) == ["out.ply"]  # no temporary file left
    with pytest.raises(OSError):
        prominent.write_mesh(str(tmp_path / "no" / "such" / "dir.ply"), vertices, triangles)
    with pytest.raises(ValueError, match="repair is disabled"):  # written as given, or not at all
        prominent.write_mesh(str(tmp_path / "flipped.off"), vertices, np.vstack([triangles[:1, ::-1], triangles[1:]]))
    assert not os.path.exists(tmp_path / "flipped.off")


def test_repair_mesh_says_what_it_did():
    vertices, triangles = prominent.read_mesh(os.path.join(DATA, "octahedron.off"))
    v, t, repairs = prominent.repair_mesh(vertices, np.vstack([triangles, triangles[:1]]))
    assert len(t) == 8 and repairs == ["1 duplicate polygons removed"]
    assert prominent.repair_mesh(vertices, triangles)[2] == []


def test_info_is_the_cli_json(relief_file):
    import json

    path, vertices, _ = relief_file
    report = prominent.info(path)
    assert report == json.loads(run_cli("info", path, "--json").stdout)
    assert report["mesh"]["vertices"] == len(vertices)
    # the relief's feature scale, with the jets it was measured with (0: 2 rings)
    assert report["mesh"]["feature_scale"] > 0 and report["mesh"]["feature_jet_radius"] >= 0


def test_render_shows_the_mesh_on_white():
    vertices, triangles = relief(n=20)
    image = prominent.render(vertices, triangles, size=(64, 48), view="front")
    assert image.shape == (48, 64, 3) and image.dtype == np.uint8
    assert (image[0, 0] == 255).all() and image[24, 32].max() < 255  # background white, the relief shaded
    colored = prominent.render(vertices, triangles, size="64x48", color_by="prominent", transparent=True)
    assert colored.shape == (48, 64, 4) and colored[0, 0, 3] == 0
    with pytest.raises(ValueError, match="colors must be an \\(n, 3\\) array"):
        prominent.render(vertices, triangles, colors="red")
    with pytest.raises(ValueError, match="size: expected WIDTHxHEIGHT"):
        prominent.render(vertices, triangles, size="big")


def test_relief_curves_follow_the_step():
    vertices, triangles = relief(n=50)
    lines = prominent.curves(vertices, triangles, type="relief")
    points = np.vstack([line["points"] for line in lines])
    assert len(points) > 20
    on_plateaus = np.abs(points[:, 0]) < 0.1  # x = 0 is the step; the bump gives a closed curve elsewhere
    assert on_plateaus.sum() > 20
    assert all(len(line["strengths"]) == len(line["points"]) for line in lines)


def test_computation_releases_the_gil():
    import time

    vertices, triangles = relief(n=90)
    done = threading.Event()
    seconds = []

    def compute():
        start = time.perf_counter()
        prominent.field(vertices, triangles, threads=1)
        seconds.append(time.perf_counter() - start)
        done.set()

    worker = threading.Thread(target=compute)
    worker.start()
    largest_gap, last = 0.0, time.perf_counter()
    while not done.is_set():
        now = time.perf_counter()
        largest_gap, last = max(largest_gap, now - last), now
    worker.join()
    # holding the GIL, the field would stop this loop for its whole duration
    assert largest_gap < seconds[0] / 3, (largest_gap, seconds[0])
