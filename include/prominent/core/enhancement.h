// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_ENHANCEMENT_H
#define PROMINENT_CORE_ENHANCEMENT_H

// Relief enhancement (Kolomenkin et al., IJCV 2011, §4; doc/method.md §8) over an `Array_mesh`: the prominent
// field computed once on a pre-smoothed copy, a tangential relaxation, step 1 (by default the guided normal
// filter steered by the field; the paper's prominent bilateral filter with its inflating passes, or
// Fleishman's), then, when asked, the inverse-curvature flow with its stopping rule (step 2). One algorithm,
// one entry point: the settings choose the steps (`bilateral_iterations = 0` skips step 1,
// `flow_iterations = 0`, the default, the flow, `filter_kind` the filter, `inflation_factor = 0` the paper's
// prominent filter as published).

#include <prominent/core/array_mesh.h>
#include <prominent/core/field_types.h>
#include <prominent/core/scan_estimates.h>
#include <prominent/length.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace prominent {

/// Which bilateral filter the enhancement runs.
enum class Bilateral_filter_kind {
  prominent,  ///< Eq. 7-8: the range and spatial weights of Fleishman et al. times the field term
  fleishman,  ///< Fleishman, Drori, Cohen-Or 2003: the same filter without the field term
  /// two stages: the face normals filtered by a guided bilateral normal filter (along the prominent field
  /// when `normal_along_factor` > 1), then the vertices moved to fit them (`normal_iterations`,
  /// `vertex_iterations`, `normal_scale`, `normal_range_sigma`)
  normals
};

/// Which vertices the bilateral filter of step 1 averages over.
enum class Filter_neighborhood {
  ball,     ///< those reached through vertices within 2 sigma_c (doc/method.md §8)
  one_ring  ///< the paper's N(p): the vertices sharing an edge with p, whatever sigma_c
};

/// the value of `Enhance_settings::flow_iterations` asking the flow to run until its stopping rule ends it.
constexpr int automatic_iterations = -1;
/// the iteration cap of the flow's automatic mode.
constexpr int automatic_flow_iteration_limit = 200;
/// the bilateral filter's iterations in its automatic mode, on a scan with measurable noise.
constexpr int automatic_bilateral_iterations = 4;
/// the tangential relaxation's iterations in its automatic mode, on a scan with measurable noise.
constexpr int automatic_tangential_iterations = 1;
/// the fraction of the way to its 1-ring's centroid a vertex moves in one tangential iteration.
constexpr double tangential_step = 0.5;
/// the noise (in l) the outlier step measures offsets against on a scan whose estimated noise is below
/// `Noise_adapted_scales::quiet_noise`: a spike on a clean scan lies more than `outlier_threshold` times
/// this off its 2-ring's quadric. On the clean validation families of the tuning seed 0.1 l moved a vertex
/// of a clean relief and 0.15 l none; on the report seed 0.15 l moves none either (0.05 l, the quiet level
/// itself, moved 4), nor any vertex of the clean real scans but 3 of valence 3-4 on the Stanford dragon
/// (benchmark/RESULTS-enhance.md, "Outliers on clean scans").
constexpr double quiet_outlier_noise = 0.15;
/// the flow's iteration limit when it is asked for (`prominent enhance --steps bilateral,flow`).
constexpr int default_flow_iterations = 5;
/// the iteration cap of the normal filter's automatic mode.
constexpr int automatic_normal_iteration_limit = 64;

/// The guided normal filter's range factor the scan's feature scale asks for
/// (`Scan_estimates::feature_scale`; doc/method.md §13, "The range factor"): the narrower the relief's
/// features, the larger the true normal differences between neighbouring faces that the range weight must not
/// average, so the smaller the multiple of their typical difference. From `narrow_feature_scale` l down the
/// factor is `narrow_factor`, from `wide_feature_scale` l up, and where the feature scale is not measured (as
/// on a noisy CAD model, whose base curvature keeps one sign), it is `wide_factor`, the fixed factor of
/// before; linear between. It never widens the range beyond that: the busts gain from 6 (Julius 6.24 to 5.94
/// degrees) but a lightly noisy CAD model, whose large faces read a feature scale of 12 l, loses (Fandisk at
/// 0.2 l: 1.74 to 2.00). Chosen on the validation set's tuning seed 1 and the four real denoising pairs,
/// reported on seed 101 (benchmark/RESULTS-enhance.md, "The range factor from the feature scale").
struct Feature_adapted_range_factor {
  static constexpr double narrow_feature_scale = 1.75, wide_feature_scale = 3;
  static constexpr double narrow_factor = 2, wide_factor = 4;
};

/// returns the range factor for feature scale `feature_scale` (in l; 0: not measured).
double feature_adapted_range_factor(double feature_scale);

/// The parameters of the enhancement: the one place of their defaults and meaning. The prominent filter's
/// and the flow's were chosen with the synthetic sweep of benchmark/RESULTS-enhance.md (noise 0.3 l, plain
/// and eroded reliefs); the choice of step 1 and of no flow with the four real denoising pairs and the
/// validation set ("The default first stage").
struct Enhance_settings {
  /// the filter of step 1; `fleishman` needs no field. The guided normal filter steered by the field
  /// (`normals`) is the default: at its defaults it is below both peer denoisers' defaults on the four real
  /// denoising pairs, where the prominent bilateral filter rounds the CAD creases (Fandisk 2.82 against
  /// 9.0 degrees), and it beats every tuned baseline on 34 and 32 of the 44 validation cases of seeds 1 and
  /// 101 (benchmark/RESULTS-enhance.md, "The default first stage").
  Bilateral_filter_kind filter_kind = Bilateral_filter_kind::normals;
  /// sigma_c of the bilateral filter (doc/method.md §8); neighbours within 2 sigma_c by connectivity;
  /// sigma_s = 0.5 sigma_c and sigma_p = 0.4 sigma_c [paper]. With the inflating pass each iteration
  /// removes noise without sinking plateaus, so a wider filter and more iterations pay: 1.75 l and 4
  /// iterations (without it, the paper's filter, the best were 1.25 l and 3).
  Length filter_scale = edge_lengths(1.75);
  /// the vertices the bilateral filter averages over: by default a ball of 2 sigma_c, wider than the
  /// paper's 1-ring at sigma_c = 1.75 l (`one_ring` is the paper's N(p), for comparison: RESULTS-enhance.md).
  Filter_neighborhood filter_neighborhood = Filter_neighborhood::ball;
  /// iterations of the bilateral filter (step 1); 0 skips it. `automatic_iterations`:
  /// `automatic_bilateral_iterations` (4), or none when the scan's estimated noise is below
  /// `Noise_adapted_scales::quiet_noise` (0.05 l): a clean scan is not smoothed, and its relief is left to
  /// the flow (on the validation set's clean cases the filter cost 0.15-4.1 degrees of normal error:
  /// benchmark/RESULTS-enhance.md, "Clean scans"). The prominent and Fleishman filters; the normal filter
  /// has `normal_iterations`.
  int bilateral_iterations = automatic_iterations;
  /// the outlier step before step 1 (doc/method.md §8, "Outliers"): a vertex more than this many
  /// estimated noise deviations (`Scan_estimates::noise`) off the quadric through its 2-ring, itself left
  /// out, where that quadric fits the 2-ring within 2 deviations and no neighbour lies half as far off its
  /// own quadric to the same side, is moved onto the quadric (through the safety check); 0: no outlier
  /// step. It runs with step 1; on a scan without measurable noise the deviations are those of
  /// `quiet_outlier_noise`, so that only spikes move and the relief does not. A crease or a corner is
  /// not an outlier: its vertices lie off their quadrics together. At 6 it moves
  /// none of the four real denoising pairs' vertices and takes the validation set's sparse outliers at
  /// 0.15 l from 3.25 to 2.8 degrees (benchmark/RESULTS-enhance.md, "Outliers").
  double outlier_threshold = 6;
  /// the plane step after the normal filter (doc/method.md §8, "Planar regions"): the regions of the
  /// filtered surface grown over faces within 8 degrees and 3 estimated noise deviations of a plane, 200
  /// faces or more, whose input the quadric fitted to it shows flat (departing from a plane, two standard
  /// errors included, by less than this many estimated noise deviations in height and by less in angle
  /// than the filtered normals stray from the plane), are put onto their plane, and the vertices beside
  /// them take their neighbours' moves, fading over 3 rings; 0: no plane step. With `filter_kind =
  /// normals`, on a scan with measurable noise. On a curved base no region passes. At 1 it lowers the
  /// normal error of the validation set's planar families by 0.5-1.4 degrees at 0.3 l and of Block and
  /// Fandisk by 0.45 and 0.2, and moves 306 of Julius's 36 201 vertices (benchmark/RESULTS-enhance.md,
  /// "Planar regions").
  double plane_flatness = 1;
  /// iterations of a tangential relaxation before step 1: each interior vertex moved half-way to its
  /// 1-ring's centroid in its tangent plane, which unfolds faces folded by noise along the surface without
  /// moving the surface to first order; 0: none. `automatic_iterations`: `automatic_tangential_iterations`
  /// (1) when step 1 runs, none when it is skipped (`bilateral_iterations = 0`) or the scan's estimated
  /// noise is below `Noise_adapted_scales::quiet_noise`, as the filter. One iteration lowered the normal
  /// error of the four real denoising pairs by 0.13-0.27 degrees and won 22 of the 44 validation cases of the
  /// tuning seed against 13 (benchmark/RESULTS-enhance.md, "Tangential relaxation").
  int tangential_iterations = automatic_iterations;
  /// mu of the inflating pass (>= 0): each filter iteration is followed by a pass moving every vertex by
  /// -mu times the filter's displacement (Taubin's lambda|mu with lambda = 1), never farther than its
  /// smoothing move, which undoes the shrinkage of convex and concave parts; 0 is the paper's filter.
  double inflation_factor = 1;
  /// with `filter_kind = normals`: iterations, each filtering the face normals of the current surface once
  /// and fitting the surface to them (`vertex_iterations`); `automatic_iterations`: until the
  /// surface fitted to the filtered normals lies `normal_discrepancy` times the scan's estimated noise
  /// from the input (root mean square along the normals, each offset winsorised at 3 robust deviations:
  /// the discrepancy principle, which outliers of the input would otherwise end early), or stops changing,
  /// at most `automatic_normal_iteration_limit`; none on a scan whose estimated noise is below
  /// `Noise_adapted_scales::quiet_noise`, as `bilateral_iterations`.
  int normal_iterations = automatic_iterations;
  /// with automatic `normal_iterations`: the distance from the input at which the filter stops, in
  /// standard deviations of the estimated noise (`Scan_estimates::noise`).
  double normal_discrepancy = 1;
  /// with `filter_kind = normals`: iterations of the vertex update fitting the faces to the filtered
  /// normals.
  int vertex_iterations = 10;
  /// with `filter_kind = normals`: sigma of the spatial Gaussian over face centroids (the faces sharing a
  /// vertex with a face are its neighbours; adjacent centroids lie about 0.58 l apart).
  Length normal_scale = edge_lengths(0.6);
  /// with `filter_kind = normals`: sigma of the range Gaussian of the difference of unit (guidance)
  /// normals; 0 (the default): automatic, each iteration `normal_range_factor` times how much the guidance
  /// normals of neighbouring faces typically differ (the square root of the median over the faces of the
  /// mean squared difference to the faces around them). That is small on flat parts and creases, larger
  /// on organic detail, and it shrinks as the iterations remove the noise. Against the fixed 0.35 of
  /// before, at a factor of 4, it lowered the normal error on all four real denoising pairs (Julius 6.30
  /// to 6.24 degrees, Nicolò 6.47 to 6.27, Fandisk 2.47 to 2.23, Block 3.32 to 3.19) and won 26 instead of 24
  /// of the 33 noisy validation cases of the tuning seed (benchmark/RESULTS-enhance.md, "The range sigma from
  /// the scan").
  double normal_range_sigma = 0;
  /// with automatic `normal_range_sigma`: the multiple of the typical difference; 0 (the default):
  /// automatic, from the scan's feature scale (`feature_adapted_range_factor`): 2 on narrow ridges, up to
  /// the fixed 4 of before, the largest multiple that bettered every real denoising pair against the fixed
  /// range sigma 0.35 (benchmark/RESULTS-enhance.md, "The range factor from the feature scale").
  double normal_range_factor = 0;
  /// with `filter_kind = normals`: the spatial sigma along the feature curves over the one across them,
  /// where the field's beta says there is a feature (1: isotropic, the field is not needed). 3 lowers the
  /// normal error on the four real denoising pairs by 0.1-0.2 degrees on the busts and raises it by at most
  /// 0.2 on the CAD models against 1 (benchmark/RESULTS-enhance.md, "Guided normal filtering").
  double normal_along_factor = 3;
  /// with `filter_kind = normals`: a face whose most consistent vertex-ring patch strays more than this
  /// many times the median over the faces (as on a ridge narrower than a patch, which no patch has on one
  /// side) compares its own normal in the range weight instead of the patch's mean; 0: every face is
  /// guided. 6 was chosen on the validation set's tuning seed 1 and the four real pairs: every pair
  /// improves (Block 3.57 to 3.37 degrees, Fandisk 2.80 to 2.47), and so do the ridge families
  /// (benchmark/RESULTS-enhance.md, "Faces without a consistent patch").
  double normal_unguided_spread_factor = 6;
  /// iterations of the filter without its field term (and with the inflating pass) on the copy the field
  /// is computed on (doc/method.md §8).
  int pre_smoothing_iterations = 1;
  /// iteration limit of the inverse-curvature flow (step 2); 0 skips it; `automatic_iterations` runs it
  /// until its stopping rule ends it (at most `automatic_flow_iteration_limit`). Off by default: an eroded
  /// step and a step the maker rounded are the same surface, so the scan cannot tell the flow where to act,
  /// and where nothing is eroded it costs fidelity (the four real pairs 0.1-2 degrees, every clean validation
  /// case 0.5-1.1 degrees: benchmark/RESULTS-enhance.md, "The default first stage"). Ask for it, with
  /// `default_flow_iterations`, on a relief known to be eroded.
  int flow_iterations = 0;
  /// whether the flow moves only the vertices the field finds on a feature (beta of Eq. 4 above 1/2),
  /// so that flat parts stay as the filter left them; a given `Enhancement_inputs::betas` always does.
  bool is_flow_on_features_only = false;
  /// tau of the flow as a length: a vertex moves tau kappa(s) per iteration, and tau = flow_step * l, so
  /// `edge_lengths(0.08)` is tau = 0.08 l^2. With kappa(s) averaged along the features, 0.08 l^2 over 5
  /// iterations brings eroded reliefs 0.004-0.006 l closer to the sharp original than no flow; 0.2 l^2
  /// sharpens already sharp steps past their true profile (+1.5 degrees of mean normal error).
  Length flow_step = edge_lengths(0.08);
  /// the largest move of one vertex in one flow iteration.
  Length flow_step_cap = edge_lengths(0.1);
  /// the radius of the neighbourhood whose heights over the base bound a vertex in the flow (the
  /// stopping rule, paper Fig. 11).
  Length height_range_radius = edge_lengths(3);
  /// whether moves that would tangle the mesh further (fold faces over or make faces intersect, by CGAL's
  /// exact predicates, more than they unfold and separate) are held back.
  bool do_safety_check = true;
  /// number of threads of every step, the field chain's included (its own `threads` is not used); 0 lets
  /// TBB choose, 1 runs sequentially. Results do not depend on it.
  int threads = 0;
  /// the field chain, run on the pre-smoothed copy (its `threads` and `progress` are not used), at the
  /// fixed 2-ring scale: on the pre-smoothed copy the noise-chosen scale (doc/method.md §13) changed the
  /// four real pairs by -0.01 to +0.15 degrees (benchmark/RESULTS-enhance.md, "Scales from the scan").
  Field_settings field = fixed_scale_field_settings();
};

/// Optional inputs of the enhancement, one entry per vertex; an empty vector is an absent input.
struct Enhancement_inputs {
  std::vector<Eigen::Vector3d> prominent_directions;  ///< a line field; else computed
  std::vector<Eigen::Vector3d> base_normals;          ///< oriented like the surface normals; else computed
  std::vector<double> betas;  ///< beta of Eq. 4: when given, the flow moves only where beta > 1/2
  std::vector<std::uint8_t> is_constrained;  ///< 1: the vertex never moves
};

/// What the bilateral filter (step 1) did.
struct Bilateral_filter_result {
  int iterations = 0;  ///< iterations run
  std::size_t number_of_vertices = 0;
  std::size_t number_of_moved = 0;      ///< vertices whose position changed
  std::size_t number_of_held_back = 0;  ///< vertices held back at least once by the safety check
  double largest_move = 0;              ///< largest distance of a vertex from its start, mesh units
  double median_edge_length = 0;        ///< l
  double filter_scale = 0;              ///< resolved sigma_c, mesh units
  double inflation_factor = 0;          ///< mu of the inflating pass after each iteration (0: none)
  double mean_neighbors = 0;            ///< vertices averaged over per vertex (last iteration)
  bool is_one_ring = false;             ///< over the 1-ring (the paper's N(p)), not the 2 sigma_c ball
  /// with the normal filter: the range sigma of its first and its last iteration (equal when fixed)
  double first_range_sigma = 0, last_range_sigma = 0;
  /// with the normal filter's automatic range sigma: the multiple of the typical difference it used (the
  /// given one, or the feature scale's)
  double range_factor = 0;
};

/// Why the inverse-curvature flow stopped.
enum class Flow_stop_reason {
  not_run,           ///< no iteration was asked for
  all_frozen,        ///< every free vertex reached a bound of its height range
  negligible_steps,  ///< the largest step fell below a thousandth of l
  iteration_limit    ///< the user's iteration limit (or the automatic mode's cap) was reached
};

/// What the inverse-curvature flow (step 2) did.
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

/// What the enhancement did.
struct Enhancement_result {
  bool is_field_computed = false;  ///< the field was computed (not given, and a step needed it)
  Prominent_field_result field;    ///< the field chain's result, when computed
  Bilateral_filter_result bilateral;
  Curvature_flow_result flow;
  std::size_t number_of_vertices = 0;
  std::size_t number_of_held_back = 0;  ///< vertices held back by the safety check in either step
  std::size_t number_of_outliers = 0;   ///< vertices the outlier step moved onto their 2-ring's quadric
  double largest_move = 0;              ///< largest distance of a vertex from its input position
  double median_edge_length = 0;        ///< l
  double field_seconds = 0, bilateral_seconds = 0, flow_seconds = 0;  ///< wall time of each stage
  Scan_estimates scan;               ///< the input's noise, when a step derived a parameter from it
  int tangential_iterations = 0;     ///< iterations of the tangential relaxation run
  double normal_discrepancy = 0;     ///< with `filter_kind = normals`: winsorised RMS distance of the result
                                     ///< from the input along the normals, in l
  std::size_t number_of_planes = 0;  ///< regions the plane step put onto their plane
  std::size_t number_of_plane_vertices = 0;  ///< vertices it moved towards a plane
  std::size_t number_of_curved_regions = 0;  ///< regions it grew but the input showed curved
  /// faces of the flat regions facing against their plane (folded over by noise along the surface), which
  /// the step unfolds in the plane, and those it left folded (before the safety check)
  std::size_t number_of_plane_folds = 0, number_of_plane_folds_left = 0;
};

namespace core {

/// enhances the relief of `mesh` (its `points` are updated in place; connectivity never changes): the
/// field on a copy pre-smoothed by `pre_smoothing_iterations` of the filter without its field term, when
/// a step needs it and `inputs` do not give it, then the bilateral filter
/// and the flow as `settings` ask.
/// \pre the resolved `filter_scale` is positive, `inflation_factor` is not negative, and every non-empty
///      vector of `inputs` has one entry per vertex
Enhancement_result enhance_relief(Array_mesh& mesh, const Enhance_settings& settings,
                                  const Enhancement_inputs& inputs = {});

}  // namespace core

}  // namespace prominent

#endif  // PROMINENT_CORE_ENHANCEMENT_H
