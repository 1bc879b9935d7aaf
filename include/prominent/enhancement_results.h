// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_ENHANCEMENT_RESULTS_H
#define PROMINENT_ENHANCEMENT_RESULTS_H

// Value types of the enhancement steps (prominent_bilateral_filter.h, inverse_curvature_flow.h), kept
// light so that code which only reports them need not include the algorithms.

#include <cstddef>

namespace prominent {

/// Which bilateral filter `prominent_bilateral_filter` runs.
enum class Bilateral_filter_kind {
  prominent,  ///< Eq. 7-8: the range and spatial weights of Fleishman et al. times the field term
  fleishman   ///< Fleishman, Drori, Cohen-Or 2003: the same filter without the field term
};

/// What `prominent_bilateral_filter` did.
struct Bilateral_filter_result {
  int iterations = 0;  ///< iterations run
  std::size_t number_of_vertices = 0;
  std::size_t number_of_moved = 0;      ///< vertices whose position changed
  std::size_t number_of_held_back = 0;  ///< vertices held back at least once by the safety check
  double largest_move = 0;              ///< largest distance of a vertex from its start, mesh units
  double median_edge_length = 0;        ///< l
  double filter_scale = 0;              ///< resolved sigma_c, mesh units
  double inflation_factor = 0;          ///< mu of the inflating pass after each iteration (0: none)
  double mean_neighbors = 0;            ///< vertices within 2 sigma_c per vertex (last iteration)
};

/// Why the inverse-curvature flow stopped.
enum class Flow_stop_reason {
  not_run,           ///< no iteration was asked for
  all_frozen,        ///< every free vertex reached a bound of its height range
  negligible_steps,  ///< the largest step fell below `internal::negligible_flow_step` times l
  iteration_limit    ///< the user's iteration limit (or the automatic mode's cap) was reached
};

/// What `inverse_curvature_flow` did.
struct Curvature_flow_result {
  int iterations = 0;
  Flow_stop_reason stop_reason = Flow_stop_reason::not_run;
  std::size_t number_of_vertices = 0;
  std::size_t number_of_free = 0;       ///< vertices taking part: not constrained, and features if asked
  std::size_t number_of_frozen = 0;     ///< free vertices frozen at a bound of their height range
  std::size_t number_of_held_back = 0;  ///< vertices held back at least once by the safety check
  double frozen_fraction = 0;           ///< frozen / free
  double largest_step = 0;              ///< largest move of one vertex in one iteration, mesh units
  double largest_move = 0;              ///< largest distance of a vertex from its start, mesh units
  double median_edge_length = 0;        ///< l
  double flow_step = 0;                 ///< resolved tau (mesh units^2)
  double flow_step_cap = 0;             ///< resolved, mesh units
  double height_range_radius = 0;       ///< resolved, mesh units
};

}  // namespace prominent

#endif  // PROMINENT_ENHANCEMENT_RESULTS_H
