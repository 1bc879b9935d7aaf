// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_SCAN_ESTIMATES_H
#define PROMINENT_CORE_SCAN_ESTIMATES_H

// What a scan tells about itself before anything is computed on it: its noise level, measured robustly
// from local fits, and the width of its relief's features, both in units of its median edge length l. The
// enhancement and the coloring derive the scales the user did not set from the noise; the enhancement its
// normal filter's range factor from the feature scale.

#include <prominent/core/array_mesh.h>

#include <cstddef>

namespace prominent {

/// The estimates of `core::estimate_scan`.
struct Scan_estimates {
  double median_edge_length = 0;  ///< l
  /// the standard deviation of the noise along the surface normal, in units of l: `isotropic_noise`,
  /// times `noise_anisotropy` where that is significant (`is_noise_anisotropic`)
  double noise = 0;
  /// the same for the 90th percentile of the fits' residuals, in units of l: well above `noise` where the
  /// relief has many sharp features or the noise is uneven
  double noise_p90 = 0;
  /// the median over the sampled vertices of the residual standard deviation of a quadric height fit to
  /// the vertex's 2-ring, in units of l (the median ignores features and outliers while they are fewer
  /// than half the vertices). Right for noise independent from vertex to vertex; noise correlated along
  /// one direction (scan lines) it reads low, since the quadric absorbs part of it.
  double isotropic_noise = 0;
  std::size_t number_of_samples = 0;  ///< vertices fitted (at most `Scan_estimate_settings::samples`)
  /// how much more the noise varies in the direction in which the scan around a vertex varies most than in
  /// a direction of no preference: the square root of the ratio of the median variances, about the
  /// vertices, of short height profiles in those directions (doc/method.md §13, "Noise correlated along
  /// one direction"). About 1 for noise independent from vertex to vertex (0.99-1.02 on the validation
  /// families and the noisy real scans; relief as fine as the noise can read more); above for noise
  /// correlated along scan lines. 1 where not measured: below `Noise_adapted_scales::quiet_noise`, where
  /// the profiles read the relief more than the noise, or with fewer than 200 usable samples.
  double noise_anisotropy = 1;
  double noise_anisotropy_error = 0;  ///< its standard error (from 10 interleaved groups of the samples)
  /// whether `noise_anisotropy` exceeds 1 by more than 3 standard errors and more than 5 %, and so
  /// multiplies the noise
  bool is_noise_anisotropic = false;
  std::size_t number_of_anisotropy_samples = 0;  ///< vertices whose profiles entered `noise_anisotropy`
  /// the relief's feature scale, in units of l, when `Scan_estimate_settings::is_feature_scale_wanted`:
  /// the distance across the features over which their mean curvature keeps its sign, i.e. the first zero
  /// of the autocorrelation of the jets' mean curvature H along the direction of largest curvature
  /// (sum of H(p) H(p + d t1) over sampled vertices p, over the sum of H(p)^2; doc/method.md §13, "The
  /// feature scale"). A corrugation of wavelength L reads L / 4, a tanh step of half-width w about w.
  /// It cannot read below the jets' own correlation length (about 1.4 l at 2 rings on a clean scan and
  /// at the noise's radius on a noisy one, where a plane of pure noise reads it too), nor above half of
  /// `Scan_estimate_settings::feature_window`. 0: not measured (not asked for, no relief, or no zero
  /// within the window, as where the base surface's curvature outweighs the relief's).
  double feature_scale = 0;
  /// the jets' radius the feature scale was measured with, in l (0: 2 rings); the radius the noise asks
  /// for (`noise_adapted_scales`).
  double feature_jet_radius = 0;
  std::size_t number_of_feature_samples = 0;  ///< vertices whose walks entered the feature scale
};

/// The settings of `core::estimate_scan`.
struct Scan_estimate_settings {
  /// at most this many vertices are fitted, evenly spread over the vertex order (0: all).
  std::size_t samples = 200000;
  /// number of threads; 0 lets TBB choose, 1 runs sequentially. Results do not depend on it.
  int threads = 0;
  /// the vertices `Scan_estimates::noise_anisotropy` is measured at, scattered over the vertex order by the
  /// golden ratio (0: not measured, the noise is `isotropic_noise`); each reads up to 7 3-ring patches.
  std::size_t anisotropy_samples = 2000;
  /// whether to measure `Scan_estimates::feature_scale` as well (jets at about
  /// `feature_samples` x (2 `feature_window` / `feature_step` + 1) vertices).
  bool is_feature_scale_wanted = false;
  /// the feature scale's sampled vertices, evenly spread over the vertex order (0: all).
  std::size_t feature_samples = 3000;
  /// how far the feature scale walks from each sampled vertex to either side, in l.
  double feature_window = 16;
  /// the spacing of the feature scale's lags, in l.
  double feature_step = 0.5;
};

/// The scales the scan's noise asks for (doc/method.md §13: the rule, and the runs that chose it on the
/// validation families' tuning seed; reported on other seeds). Below `quiet_noise` l of noise the defaults
/// stand (2-ring jets, no smoothing); from there to `loud_noise` l they grow linearly to jets of radius
/// `loud_jet_radius` l and a prominent coloring averaged along the field with sigma `loud_smoothing` l.
struct Noise_adapted_scales {
  static constexpr double quiet_noise = 0.05, loud_noise = 0.15;
  static constexpr double quiet_jet_radius = 2.5, loud_jet_radius = 3.0, loud_smoothing = 1.5;
  double jet_radius = 0;       ///< in l; 0: the jets' default rings
  double smoothing_along = 0;  ///< sigma along the feature lines, in l; 0: no smoothing
};

/// returns the scales for noise `noise` (in l, `Scan_estimates::noise`).
Noise_adapted_scales noise_adapted_scales(double noise);

namespace core {

/// estimates the noise of `mesh`, and its feature scale when asked (see `Scan_estimates`); a mesh without
/// usable 2-rings gets noise 0.
Scan_estimates estimate_scan(const Array_mesh& mesh, const Scan_estimate_settings& settings = {});

}  // namespace core

}  // namespace prominent

#endif  // PROMINENT_CORE_SCAN_ESTIMATES_H
