# Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
# Type stubs of `import prominent` (the extension prominent._prominent re-exported).
from typing import Any, Literal, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

Vertices = npt.ArrayLike  # (n, 3) float
Triangles = npt.ArrayLike  # (m, 3) int
Length = Union[float, str]  # mesh units, or "2.5l": a multiple of the median edge length
Columns = dict[str, npt.NDArray[np.float64]]

@overload
def read_mesh(path: str, properties: Literal[False] = ...) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int64]]: ...
@overload
def read_mesh(
    path: str, properties: Literal[True]
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int64], dict[str, npt.NDArray[Any]]]: ...
def write_mesh(
    path: str, vertices: Vertices, triangles: Triangles, properties: Optional[dict[str, npt.ArrayLike]] = ...
) -> None: ...
def repair_mesh(
    vertices: Vertices, triangles: Triangles
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int64], list[str]]: ...
def info(path: str) -> dict[str, Any]: ...
def curvature(
    vertices: Vertices,
    triangles: Triangles,
    *,
    rings: int = ...,
    radius: Optional[Length] = ...,
    degree: int = ...,
    cgal_svd: bool = ...,
    threads: int = ...,
) -> Columns: ...
def field(
    vertices: Vertices,
    triangles: Triangles,
    *,
    threads: int = ...,
    rings: Optional[int] = ...,
    scale_agreement: float = ...,
    degree: int = ...,
    base_scale: Length = ...,
    fit_radius: Length = ...,
    curvature_threshold: float = ...,
    residual_threshold: float = ...,
    strength_threshold: Length = ...,
    strength_noise_factor: float = ...,
    bend_threshold: Length = ...,
    bend_noise_factor: float = ...,
    literal_edge_threshold: float = ...,
    constraint_weight: float = ...,
    representation: Literal["line", "vector"] = ...,
    solver: Literal["cg", "direct"] = ...,
) -> Columns: ...
def enhance(
    vertices: Vertices,
    triangles: Triangles,
    *,
    threads: int = ...,
    sigma_c: Length = ...,
    bilateral_iterations: Union[int, Literal["auto"]] = ...,
    tangential_iterations: Union[int, Literal["auto"]] = ...,
    inflation: float = ...,
    flow_iterations: Union[int, Literal["auto"]] = ...,
    steps: str = ...,
    filter: Literal["prominent", "fleishman", "normals"] = ...,
    normal_iterations: Union[int, Literal["auto"]] = ...,
    normal_discrepancy: float = ...,
    normal_scale: Length = ...,
    normal_range: Union[float, Literal["auto"]] = ...,
    normal_range_factor: Union[float, Literal["auto"]] = ...,
    normal_along: float = ...,
    vertex_iterations: int = ...,
    outlier_threshold: float = ...,
    flow_on_features: bool = ...,
    pre_smoothing: int = ...,
    flow_step: Length = ...,
    flow_cap: Length = ...,
    height_radius: Length = ...,
    **field_options: Any,
) -> npt.NDArray[np.float64]: ...
def color(
    vertices: Vertices,
    triangles: Triangles,
    *,
    method: Literal["prominent", "mean", "max", "max-signed"] = ...,
    lambda_: float = ...,
    transfer: Literal["arctan", "linear"] = ...,
    colormap: Literal["grey", "inverted-grey", "uniform"] = ...,
    smooth_along: Optional[Length] = ...,
    smooth_across: Optional[Length] = ...,
    threads: int = ...,
    **field_options: Any,
) -> dict[str, Any]: ...
def render(
    vertices: Vertices,
    triangles: Triangles,
    *,
    color_by: Literal["none", "prominent", "mean", "max", "max-signed"] = ...,
    colors: Optional[npt.ArrayLike] = ...,
    lambda_: float = ...,
    transfer: Literal["arctan", "linear"] = ...,
    colormap: Literal["grey", "inverted-grey", "uniform"] = ...,
    view: Literal["auto", "front", "back", "left", "right", "top", "bottom"] = ...,
    azimuth: Optional[float] = ...,
    elevation: Optional[float] = ...,
    roll: float = ...,
    perspective: bool = ...,
    fov: float = ...,
    size: Union[str, Tuple[int, int]] = ...,
    scale: float = ...,
    transparent: bool = ...,
    lighting: Literal["raking", "headlight", "lambert", "none"] = ...,
    supersample: int = ...,
    threads: int = ...,
    **field_options: Any,
) -> npt.NDArray[np.uint8]: ...
def curves(
    vertices: Vertices,
    triangles: Triangles,
    *,
    type: Literal["relief", "ridge", "valley", "demarcating"] = ...,
    threshold: float = ...,
    min_segments: int = ...,
    threads: int = ...,
    **field_options: Any,
) -> list[dict[str, Any]]: ...
