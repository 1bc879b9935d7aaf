// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SURFACE_MESH_ENHANCE_H
#define PROMINENT_SURFACE_MESH_ENHANCE_H

// `enhance_relief` instantiated once for `CGAL::Surface_mesh<Epick::Point_3>` (compiled in src/surface_mesh/,
// target prominent::surface_mesh) so that the CLI does not compile the enhancement. The algorithm's header
// is included for its result type and its defaults only; nothing is instantiated here.

#include <prominent/enhance_relief.h>
#include <prominent/length.h>
#include <prominent/surface_mesh/compute_field.h>

#include <cstdint>
#include <vector>

namespace prominent::surface_mesh {

/// Settings of `enhance`, one per named parameter of `enhance_relief`; the defaults are the library's.
struct Enhance_settings {
  Field_settings field;  ///< the field chain's parameters (its `threads` and `progress` are not used)
  Bilateral_filter_kind filter = Bilateral_filter_kind::prominent;
  Length filter_scale = internal::default_filter_scale();          ///< sigma_c
  int bilateral_iterations = internal::default_filter_iterations;  ///< 0 skips the filter
  double inflation_factor = internal::default_inflation_factor;    ///< mu of the inflating passes
  int flow_iterations = internal::default_flow_iterations;         ///< 0 skips the flow; -1 automatic
  int pre_smoothing_iterations = internal::default_pre_smoothing_iterations;
  Length flow_step = internal::default_flow_step();  ///< tau / l
  Length flow_step_cap = internal::default_flow_step_cap();
  Length height_range_radius = internal::default_height_range_radius();
  bool do_safety_check = true;
  std::vector<std::uint8_t> is_constrained;  ///< per vertex, 1: never moves; empty: none
  int threads = 0;                           ///< 0: TBB's choice
};

/// enhances the relief of `mesh` in place (METHOD.md §6), keeping its vertices and faces.
/// \pre `mesh` has no garbage (its vertex indices are 0 to n-1), `is_constrained` is empty or has one entry
///      per vertex, and the resolved lengths are positive
Enhancement_result enhance(Mesh& mesh, const Enhance_settings& settings);

}  // namespace prominent::surface_mesh

#endif  // PROMINENT_SURFACE_MESH_ENHANCE_H
