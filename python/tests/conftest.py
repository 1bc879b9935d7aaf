# Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
# Shared pieces of the Python tests: where the CLI and the test data are (set by ctest), and reliefs
# made with numpy.
import os
import subprocess

import numpy as np
import pytest

CLI = os.environ.get("PROMINENT_CLI", "prominent")
DATA = os.environ.get("PROMINENT_TEST_DATA_DIR", os.path.join(os.path.dirname(__file__), "../../test/data"))


def relief(n=40, seed=0, noise=0.0, step_at=0.0):
    """returns (vertices, triangles) of an n x n grid over [-1, 1]^2 with a smoothed step of height 0.15 at
    x = step_at and a bump, jittered in the plane (irregular triangles) and noisy along z if asked."""
    rng = np.random.default_rng(seed)
    h = 2.0 / (n - 1)
    x, y = np.meshgrid(np.linspace(-1, 1, n), np.linspace(-1, 1, n), indexing="xy")
    x = x + rng.uniform(-0.2, 0.2, x.shape) * h
    y = y + rng.uniform(-0.2, 0.2, y.shape) * h
    z = 0.15 / (1 + np.exp(-(x - step_at) / (0.6 * h))) + 0.1 * np.exp(-((x + 0.5) ** 2 + (y - 0.4) ** 2) / 0.05)
    z = z + noise * h * rng.standard_normal(z.shape)
    vertices = np.column_stack([x.ravel(), y.ravel(), z.ravel()])
    i, j = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="xy")
    a = (j * n + i).ravel()
    b, c, d = a + 1, a + n, a + n + 1
    triangles = np.concatenate([np.column_stack([a, b, d]), np.column_stack([a, d, c])])
    return vertices, triangles


def run_cli(*arguments, check=True):
    """runs the prominent executable; returns the completed process (text output)."""
    completed = subprocess.run([CLI, *map(str, arguments)], capture_output=True, text=True)
    if check and completed.returncode != 0:
        raise AssertionError(f"prominent {' '.join(map(str, arguments))} failed:\n{completed.stderr}")
    return completed


@pytest.fixture
def relief_file(tmp_path):
    """a relief written as a PLY file, and its arrays."""
    import prominent

    vertices, triangles = relief()
    path = tmp_path / "relief.ply"
    prominent.write_mesh(str(path), vertices, triangles)
    return str(path), vertices, triangles
