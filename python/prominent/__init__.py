# Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
"""prominent: the prominent field of relief scans (Kolomenkin, Shimshoni, Tal, IJCV 2011), relief
enhancement and prominent coloring, on numpy arrays.

Meshes are numpy arrays: ``vertices`` of shape (n, 3), float64, and ``triangles`` of shape (m, 3), integer
vertex indices, as trimesh (``mesh.vertices``, ``mesh.faces``) and Open3D (``np.asarray(mesh.vertices)``,
``np.asarray(mesh.triangles)``) hold them. The keyword arguments are the options of the ``prominent``
command line with underscores (``base_scale`` for ``--base-scale``); a length is a number in mesh units
or a string such as ``"2.5l"``, a multiple of the median edge length ``l``.

Arrays go through the checks and the repair the command line applies to a file: a computation on the
arrays read from a file gives the numbers the command line writes for it. Bad input raises ``ValueError``
(``OSError`` for files) with the command line's message; a failed field solve raises ``RuntimeError``.
The computations release the GIL.

Functions: read_mesh, write_mesh, repair_mesh, info, curvature, field, enhance, color, render, curves.
Whole collections: ``prominent.batch`` (``prominent batch`` and its Dask entry point).
"""

from ._prominent import (  # noqa: F401
    color,
    curvature,
    curves,
    enhance,
    field,
    info,
    read_mesh,
    render,
    repair_mesh,
    write_mesh,
)

__version__ = "0.1.0"
