// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SURFACE_MESH_ENHANCE_H
#define PROMINENT_SURFACE_MESH_ENHANCE_H

// The enhancement of the compiled core for `CGAL::Surface_mesh<Epick::Point_3>` (compiled in
// src/surface_mesh/) so that the CLI compiles no algorithm.

#include <prominent/core/enhancement.h>
#include <prominent/surface_mesh/compute_field.h>

#include <cstdint>
#include <vector>

namespace prominent::surface_mesh {

/// enhances the relief of `mesh` in place (METHOD.md §6), keeping its vertices and faces; the field, when
/// a step needs it, with `field` (its `threads` and `progress` are not used); `is_constrained[i]` = 1: vertex
/// i never moves (empty: none).
/// \pre `mesh` has no garbage (its vertex indices are 0 to n-1), `is_constrained` is empty or has one entry
///      per vertex, and the resolved lengths are positive
Enhancement_result enhance(Mesh& mesh, const Enhance_settings& settings, const Field_settings& field,
                           const std::vector<std::uint8_t>& is_constrained = {});

}  // namespace prominent::surface_mesh

#endif  // PROMINENT_SURFACE_MESH_ENHANCE_H
