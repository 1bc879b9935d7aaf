// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/surface_mesh/compute_field.h>

#include <CGAL/property_map.h>

#include <array>
#include <chrono>

namespace prominent::surface_mesh {

namespace {

/// Turns the chain's progress reports into stage timings and one progress from 0 to 1. The chain reports
/// its first stages (jets, base normals, relief directions) each from 0 to 1 through the one callback,
/// ending each with exactly 1; the feature rule and the solve do not report. If the reports do not show
/// exactly those stages (an empty mesh, a changed chain), no timings are given rather than wrong ones.
class Stage_clock {
 public:
  explicit Stage_clock(std::function<void(double)> progress)
      : progress_(std::move(progress)), lap_start_(std::chrono::steady_clock::now()) {}

  void report(double fraction) {
    if (stage_ < reporting_stages && progress_) progress_((double(stage_) + fraction) / reporting_stages);
    if (fraction >= 1) lap();
  }

  /// returns the seconds of every stage, the last one ending now; empty if the stages were not seen.
  std::vector<std::pair<std::string, double>> finish() {
    lap();
    if (laps_.size() != names_.size()) return {};
    std::vector<std::pair<std::string, double>> stages;
    for (std::size_t k = 0; k < laps_.size(); ++k) stages.emplace_back(names_[k], laps_[k]);
    return stages;
  }

 private:
  static constexpr std::size_t reporting_stages = 3;

  void lap() {
    const auto now = std::chrono::steady_clock::now();
    laps_.push_back(std::chrono::duration<double>(now - lap_start_).count());
    lap_start_ = now;
    ++stage_;
  }

  const std::array<const char*, reporting_stages + 1> names_{"jets", "base normals", "relief directions",
                                                             "features and field solve"};
  std::function<void(double)> progress_;
  std::chrono::steady_clock::time_point lap_start_;
  std::size_t stage_ = 0;
  std::vector<double> laps_;
};

}  // namespace

Field_values compute_field(const Mesh& mesh, const Field_settings& settings) {
  // Vertex indices of a Surface_mesh without garbage are 0..n-1, so the vectors are in vertex order.
  CGAL_precondition(!mesh.has_garbage());
  const std::size_t n = mesh.number_of_vertices();
  Field_values values;
  values.differential_quantities.resize(n);
  values.base_normals.resize(n);
  values.relief_directions.resize(n);
  values.relief_residuals.resize(n);
  values.relief_strengths.resize(n);
  values.relief_curvatures.resize(n);
  values.alphas.resize(n);
  values.betas.resize(n);
  values.prominent_directions.resize(n);
  values.prominent_curvatures.resize(n);

  Stage_clock clock(settings.progress);
  const std::function<void(double)> progress = [&clock](double fraction) { clock.report(fraction); };
  const auto np = parameters::neighborhood_rings(settings.rings)
                      .jet_degree(settings.degree)
                      .base_scale(settings.base_scale)
                      .fit_radius(settings.fit_radius)
                      .curvature_threshold(settings.curvature_threshold)
                      .residual_threshold(settings.residual_threshold)
                      .strength_threshold(settings.strength_threshold)
                      .literal_edge_threshold(settings.literal_edge_threshold)
                      .constraint_weight(settings.constraint_weight)
                      .field_representation(settings.representation)
                      .field_solver(settings.solver)
                      .number_of_threads(settings.threads)
                      .progress_callback(progress)
                      .differential_quantities_map(CGAL::make_property_map(values.differential_quantities))
                      .base_normal_map(CGAL::make_property_map(values.base_normals))
                      .relief_direction_map(CGAL::make_property_map(values.relief_directions))
                      .relief_residual_map(CGAL::make_property_map(values.relief_residuals))
                      .relief_strength_map(CGAL::make_property_map(values.relief_strengths))
                      .relief_curvature_map(CGAL::make_property_map(values.relief_curvatures))
                      .alpha_map(CGAL::make_property_map(values.alphas))
                      .beta_map(CGAL::make_property_map(values.betas))
                      .prominent_curvature_map(CGAL::make_property_map(values.prominent_curvatures));
  values.result = compute_prominent_field(mesh, CGAL::make_property_map(values.prominent_directions), np);
  values.stage_seconds = clock.finish();
  return values;
}

}  // namespace prominent::surface_mesh
